"""From a worker's answer to what a job ends with: a plan result, or an error body.

An expired budget becomes a `timeout` result (written by the server, timeout_result.py); a
worker's error becomes the library's exception again (`worker_error`) and then the same
ErrorResponse body the handlers (errors.py) answer an error found in the server with, so a
job's `error` and POST /plan's error answer are one thing.

The server process imports the writer of timeout results (the plan result module and what it
needs: about 1.5 s) off the start-up path: `preload()` runs once the pool is starting.
"""

from __future__ import annotations

import asyncio
import importlib
from typing import Any

from a2ml_tamp.api.inputs import PlanJob
from a2ml_tamp.api.pool import Expired
from a2ml_tamp.errors import A2mlError, InputError, Location, UnknownNameError


class PlanningFailed(Exception):
    """The planner failed in a way no input explains (a bug); the server's log says more."""


class OverMemoryLimit(A2mlError):
    """The plan needed more memory than a planning worker may use (the worker's cap)."""


def worker_error(error: dict[str, Any]) -> Exception:
    """The exception a worker's error answer stands for (worker.py's `_error`)."""
    kind = error.get("type")
    message = str(error.get("message", ""))
    if kind == "input":
        return InputError(message, Location(**(error.get("location") or {})))
    if kind == "unknown_name":
        return UnknownNameError(str(error["kind"]), str(error["name"]), error.get("valid", ()))
    if kind == "rejected":
        return A2mlError(message)
    if kind == "memory":
        return OverMemoryLimit(message)
    return PlanningFailed(message)


_TIMEOUT_RESULT = "a2ml_tamp.api.timeout_result"


def preload() -> None:
    """Import what a timeout result needs (call it in a thread while the workers start)."""
    importlib.import_module(_TIMEOUT_RESULT)


def expired_message(job: PlanJob, outcome: Expired) -> str:
    """Why the budget ran out, as the timeout result says it."""
    if outcome.stopped:
        return (
            f"the time budget of {job.timeout_s:g} s ran out; the planning process was "
            "stopped at the deadline"
        )
    if outcome.waited:
        return (
            f"the time budget of {job.timeout_s:g} s ran out while the plan waited for a "
            "free planning worker"
        )
    return (
        f"the time budget of {job.timeout_s:g} s ran out before the plan could start (a "
        "worker was free): the budget is too small to plan in"
    )


async def stopped_result(job: PlanJob, message: str, elapsed_s: float) -> dict[str, Any]:
    """The `timeout` plan result of `job` (written in a thread: it loads the scene)."""
    timeout_result = importlib.import_module(_TIMEOUT_RESULT).timeout_result
    return await asyncio.to_thread(timeout_result, job, message, elapsed_s)
