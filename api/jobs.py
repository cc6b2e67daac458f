"""Plan jobs: their record, their events, and the interface both engines implement.

A job is one plan request run in the background: `queued`, then `running` on a worker, then
`done` (with its plan result, whatever the plan's own status) or `failed` (an input the
planner refused, a worker lost twice, a cancelled job: `error` says which, as an
ErrorResponse body). Its events (server-sent on GET /jobs/{id}/events) are, in order:
`queued`, `started` (once per attempt), `action` (each refined action), `replan`, and a last
`done` or `failed`; each has a `seq` (the SSE id, for Last-Event-ID).

Engines (`JobEngine`): the embedded one (engine_embedded.py: the in-process planning pool,
records in memory) and Celery's (engine_celery.py: workers anywhere, records in Redis).
POST /plan is a job too: submitted, then awaited (`wait`), and cancelled when its client
goes away.
"""

from __future__ import annotations

import time
import uuid
from abc import ABC, abstractmethod
from collections.abc import AsyncIterator
from dataclasses import asdict, dataclass, field, replace
from typing import Any, Literal

from a2ml_tamp.api.inputs import PlanJob

JobState = Literal["queued", "running", "done", "failed"]
TERMINAL = ("done", "failed")
TERMINAL_EVENTS = ("done", "failed")


def new_job_id() -> str:
    return uuid.uuid4().hex


@dataclass(frozen=True)
class JobRecord:
    """A job as GET /jobs/{id} shows it (times are seconds since the epoch)."""

    id: str
    state: JobState
    created_at: float
    budget_s: float
    started_at: float | None = None
    finished_at: float | None = None
    attempts: int = 0
    worker: str | None = None
    result: dict[str, Any] | None = None
    error: dict[str, Any] | None = None
    request: dict[str, Any] = field(default_factory=dict)

    @property
    def finished(self) -> bool:
        return self.state in TERMINAL

    def to_data(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_data(cls, data: dict[str, Any]) -> JobRecord:
        return cls(**data)

    def started(self, worker: str) -> JobRecord:
        return replace(
            self, state="running", started_at=time.time(), attempts=self.attempts + 1, worker=worker
        )

    def ended(self, result: dict[str, Any] | None, error: dict[str, Any] | None) -> JobRecord:
        return replace(
            self,
            state="done" if error is None else "failed",
            finished_at=time.time(),
            result=result,
            error=error,
        )

    def summary(self) -> dict[str, Any]:
        """The record without its result and request (for listings and events)."""
        return {
            key: value
            for key, value in self.to_data().items()
            if key not in ("result", "request", "error")
        }


def job_record(job: PlanJob, job_id: str | None = None) -> JobRecord:
    return JobRecord(
        id=job_id or new_job_id(),
        state="queued",
        created_at=time.time(),
        budget_s=job.timeout_s,
        request=job.to_data(),
    )


def error_of(kind: str, message: str, **extra: Any) -> dict[str, Any]:
    """An ErrorResponse body for a failed job."""
    return {"error": kind, "message": message, **extra}


class JobNotFound(Exception):
    """No job of that id here (never submitted, or expired)."""

    def __init__(self, job_id: str) -> None:
        self.job_id = job_id
        super().__init__(job_id)


class JobEngine(ABC):
    """Where plan jobs run: see the module docstring."""

    name: str

    @abstractmethod
    async def start(self) -> None: ...

    @abstractmethod
    async def close(self) -> None: ...

    @abstractmethod
    async def submit(
        self,
        job: PlanJob,
        *,
        idempotency_key: str | None = None,
        deadline: float | None = None,
    ) -> tuple[JobRecord, bool]:
        """Queue `job`; (its record, True) — or the record of the job first submitted with
        `idempotency_key` and False. With a `deadline` (epoch seconds; POST /plan, whose
        client waits), the queue and the plan must both end by then; without one, the
        budget starts when a worker takes the job."""

    @abstractmethod
    async def get(self, job_id: str) -> JobRecord | None: ...

    @abstractmethod
    async def cancel(self, job_id: str) -> JobRecord | None:
        """Stop the job (a running plan is stopped); its record, failed `cancelled`."""

    @abstractmethod
    def events(self, job_id: str, after: str = "0") -> AsyncIterator[dict[str, Any]]:
        """The job's events after the one whose `seq` is `after` ("0": all), as they happen,
        up to the last."""

    @abstractmethod
    async def wait(self, job_id: str, timeout_s: float) -> JobRecord:
        """The job's record once it is finished, or as it is after `timeout_s`."""

    @abstractmethod
    async def status(self) -> dict[str, Any]:
        """What GET /health shows of the engine (WorkerStatus fields, and `engine`)."""

    @abstractmethod
    def retry_after_s(self) -> int:
        """Seconds a client told to come back later should wait."""


class JobFailed(Exception):
    """A job ended `failed`: its error body and HTTP status, as POST /plan answers them."""

    def __init__(self, error: dict[str, Any]) -> None:
        body = dict(error)
        self.status = int(body.pop("status", 500))
        self.body = body
        super().__init__(str(body.get("message", "")))
