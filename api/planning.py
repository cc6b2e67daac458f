"""A plan request from a checked job to its plan result: the pool runs it; an expired budget
becomes a `timeout` result; a worker's error becomes the library's exception again, so the
same handlers (errors.py) answer it as they answer an error found in the server.

The server process imports the writer of timeout results (the plan result module and what it
needs: about 1.5 s) off the start-up path: `preload()` runs once the pool is starting.
"""

from __future__ import annotations

import asyncio
import importlib
from typing import Any

from a2ml_tamp.api.inputs import PlanJob
from a2ml_tamp.api.pool import Expired, PlanningPool
from a2ml_tamp.errors import A2mlError, InputError, Location, UnknownNameError


class PlanningFailed(Exception):
    """The planner failed in a way no input explains (a bug); the server's log says more."""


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
    return PlanningFailed(message)


_TIMEOUT_RESULT = "a2ml_tamp.api.timeout_result"


def preload() -> None:
    """Import what a timeout result needs (call it in a thread while the workers start)."""
    importlib.import_module(_TIMEOUT_RESULT)


async def run_plan(job: PlanJob, pool: PlanningPool) -> dict[str, Any]:
    """The plan result JSON of `job` (a planning failure is a result, with its status)."""
    outcome = await pool.run(job.message, job.timeout_s)
    if isinstance(outcome, Expired):
        if outcome.stopped:
            message = (
                f"the time budget of {job.timeout_s:g} s ran out; the planning process was "
                "stopped at the deadline"
            )
        else:
            message = (
                f"the time budget of {job.timeout_s:g} s ran out while the plan waited for "
                "a free planning worker"
            )
        timeout_result = importlib.import_module(_TIMEOUT_RESULT).timeout_result
        return await asyncio.to_thread(timeout_result, job, message, outcome.elapsed_s)
    answer = outcome.data
    if answer.get("ok"):
        return answer["result"]
    raise worker_error(answer.get("error") or {})
