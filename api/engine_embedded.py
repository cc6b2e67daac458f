"""The embedded engine: plan jobs on this server's own planning pool (pool.py), their
records and events in memory. Nothing to install; one machine; a restart forgets the jobs
(the Celery engine keeps them in Redis).

At most `kept_plans` jobs are kept (the oldest finished go first) and at most
`max_concurrent_plans` POST /plan requests run or wait at once (503 beyond); jobs of
POST /jobs queue without that cap, up to `kept_plans` unfinished.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time
from collections import OrderedDict
from collections.abc import AsyncIterator
from dataclasses import dataclass, field
from typing import Any

from a2ml_tamp.api.errors import job_error_body
from a2ml_tamp.api.inputs import PlanJob
from a2ml_tamp.api.jobs import TERMINAL_EVENTS, JobEngine, JobRecord, error_of, job_record
from a2ml_tamp.api.planning import expired_message, stopped_result, worker_error
from a2ml_tamp.api.pool import Expired, PlanningPool, PoolBusy, WorkerCrashed
from a2ml_tamp.api.settings import Settings
from a2ml_tamp.api.worker import MEMORY_ENV

log = logging.getLogger("a2ml_tamp.api")


@dataclass
class _Entry:
    record: JobRecord
    job: PlanJob
    events: list[dict[str, Any]] = field(default_factory=list)
    changed: asyncio.Event = field(default_factory=asyncio.Event)
    task: asyncio.Task[None] | None = None


class EmbeddedEngine(JobEngine):
    """Jobs on the in-process planning pool (module docstring)."""

    name = "embedded"

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.pool = PlanningPool(
            settings.plan_workers,
            settings.concurrent_plans,
            kill_grace_s=settings.kill_grace_s,
            start_timeout_s=settings.worker_start_timeout_s,
            environment={MEMORY_ENV: str(settings.worker_memory_mb)},
        )
        self.capacity = settings.kept_plans
        self._jobs: OrderedDict[str, _Entry] = OrderedDict()
        self._keys: dict[str, str] = {}

    async def start(self) -> None:
        self.pool.start()

    async def close(self) -> None:
        for entry in list(self._jobs.values()):
            if entry.task is not None and not entry.task.done():
                entry.task.cancel()
        await self.pool.close()

    # -- jobs

    async def submit(
        self,
        job: PlanJob,
        *,
        idempotency_key: str | None = None,
        deadline: float | None = None,
    ) -> tuple[JobRecord, bool]:
        if idempotency_key is not None and idempotency_key in self._keys:
            known = self._jobs.get(self._keys[idempotency_key])
            if known is not None:
                return known.record, False
        if deadline is not None and self.pool.full():
            raise PoolBusy(self.pool.retry_after_s(), self.pool.status()["in_flight"])
        unfinished = sum(not e.record.finished for e in self._jobs.values())
        if unfinished >= self.capacity:
            raise PoolBusy(self.pool.retry_after_s(), unfinished)
        entry = _Entry(job_record(job), job)
        self._jobs[entry.record.id] = entry
        if idempotency_key is not None:
            self._keys[idempotency_key] = entry.record.id
        self._emit(entry, {"type": "queued"})
        entry.task = asyncio.get_running_loop().create_task(self._run(entry, deadline))
        self._forget_old()
        return entry.record, True

    async def _run(self, entry: _Entry, deadline: float | None) -> None:
        job = entry.job

        def on_event(event: dict[str, Any]) -> None:
            if event.get("type") == "started":
                entry.record = entry.record.started(f"embedded worker {event.get('worker')}")
            self._emit(entry, event)

        result: dict[str, Any] | None = None
        error: dict[str, Any] | None = None
        try:
            outcome = await self.pool.run(
                job.message,
                job.timeout_s if deadline is None else deadline - time.time(),
                on_event,
                capped=deadline is not None,
                queue_counts=deadline is not None,
            )
            if isinstance(outcome, Expired):
                result = await stopped_result(job, expired_message(job, outcome), outcome.elapsed_s)
            elif outcome.data.get("ok"):
                result = outcome.data["result"]
            else:
                error = job_error_body(worker_error(outcome.data.get("error") or {}))
        except asyncio.CancelledError:
            return  # cancelled: cancel() wrote the record
        except (PoolBusy, WorkerCrashed) as exc:
            error = job_error_body(exc, retry_after_s=exc.retry_after_s)
        except Exception as exc:  # never a job stuck `running`
            log.error("job %s failed: %r", entry.record.id, exc)
            error = job_error_body(exc)
        self._finish(entry, result, error)

    def _finish(
        self, entry: _Entry, result: dict[str, Any] | None, error: dict[str, Any] | None
    ) -> None:
        if entry.record.finished:
            return
        entry.record = entry.record.ended(result, error)
        if error is None:
            status = (result or {}).get("status")
            self._emit(entry, {"type": "done", "status": status})
        else:
            self._emit(entry, {"type": "failed", "error": error.get("error")})

    @staticmethod
    def _emit(entry: _Entry, event: dict[str, Any]) -> None:
        """Add an event (in the order they happen: no await) and wake who waits for one."""
        entry.events.append({"seq": str(len(entry.events) + 1), "at": time.time(), **event})
        entry.changed.set()
        entry.changed = asyncio.Event()

    def _forget_old(self) -> None:
        while len(self._jobs) > self.capacity:
            oldest = next((k for k, e in self._jobs.items() if e.record.finished), None)
            if oldest is None:
                return
            del self._jobs[oldest]
        known = set(self._jobs)
        for key in [k for k, job_id in self._keys.items() if job_id not in known]:
            del self._keys[key]

    async def get(self, job_id: str) -> JobRecord | None:
        entry = self._jobs.get(job_id)
        return entry.record if entry is not None else None

    async def cancel(self, job_id: str) -> JobRecord | None:
        entry = self._jobs.get(job_id)
        if entry is None:
            return None
        if not entry.record.finished:
            error = error_of("cancelled", "the job was cancelled", status=409)
            self._finish(entry, None, error)
            if entry.task is not None:
                entry.task.cancel()  # the pool stops its worker (a fresh one takes its place)
                with contextlib.suppress(asyncio.CancelledError):
                    await entry.task
        return entry.record

    async def events(self, job_id: str, after: str = "0") -> AsyncIterator[dict[str, Any]]:
        entry = self._jobs.get(job_id)
        if entry is None:
            return
        sent = int(after) if after.isdigit() else 0
        while True:
            if len(entry.events) <= sent:
                if entry.record.finished:
                    return
                await entry.changed.wait()
                continue
            fresh = entry.events[sent:]
            sent += len(fresh)
            for event in fresh:
                yield event
            if fresh[-1]["type"] in TERMINAL_EVENTS:
                return

    async def wait(self, job_id: str, timeout_s: float) -> JobRecord:
        entry = self._jobs[job_id]
        if entry.task is not None and not entry.record.finished:
            with contextlib.suppress(TimeoutError, asyncio.CancelledError):
                await asyncio.wait_for(asyncio.shield(entry.task), timeout_s)
        return entry.record

    def kept(self) -> int:
        """How many jobs (and results) are kept."""
        return len(self._jobs)

    async def status(self) -> dict[str, Any]:
        return {"engine": self.name, **self.pool.status()}

    def retry_after_s(self) -> int:
        return self.pool.retry_after_s()
