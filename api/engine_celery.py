"""The Celery engine: plan jobs queued in Redis for Celery workers (`a2ml-tamp worker`, on
any number of machines; celery_app.py), their records, events and results in Redis
(redis_jobs.py). The API process keeps nothing: any number of API replicas serve the same
jobs, and a restarted one reads every result still within its TTL.

Cancelling revokes the task with `terminate=True` (Celery kills the process running it)
after the record says `cancelled`, so that a redelivery is skipped too.
"""

from __future__ import annotations

import asyncio
import logging
import math
import statistics
import time
from collections.abc import AsyncIterator
from typing import Any

from redis.exceptions import RedisError

from a2ml_tamp.api.celery_app import TASK_NAME, make_celery, time_limits
from a2ml_tamp.api.inputs import PlanJob
from a2ml_tamp.api.jobs import JobEngine, JobRecord, error_of, job_record
from a2ml_tamp.api.pool import PoolBusy
from a2ml_tamp.api.redis_jobs import AsyncJobs, is_terminal
from a2ml_tamp.api.settings import Settings
from a2ml_tamp.status import TaskStatus

log = logging.getLogger("a2ml_tamp.api")
_BLOCK_MS = 1_000


class BrokerUnavailable(PoolBusy):
    """Redis does not answer: a 503 with Retry-After, like a full pool."""

    def __init__(self, error: Exception) -> None:
        super().__init__(5, 0)
        self.args = (f"the job queue (Redis) does not answer ({error}); retry in 5 s",)


class CeleryEngine(JobEngine):
    """Jobs on Celery workers (module docstring)."""

    name = "celery"

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self.celery = make_celery(settings)
        self.jobs = AsyncJobs(str(settings.broker_url), settings.result_ttl_s)
        self._typical_s = 1.0

    async def start(self) -> None:
        return None

    async def close(self) -> None:
        await self.jobs.close()
        await asyncio.to_thread(self.celery.close)

    async def submit(
        self,
        job: PlanJob,
        *,
        idempotency_key: str | None = None,
        deadline: float | None = None,
    ) -> tuple[JobRecord, bool]:
        record = job_record(job)
        try:
            if idempotency_key is not None:
                known = await self.jobs.claim_key(idempotency_key, record.id)
                if known is not None:
                    existing = await self.jobs.get(known)
                    if existing is not None:
                        return existing, False
            await self.jobs.put(record)
            await self.jobs.emit(record.id, {"type": "queued"})
        except RedisError as error:
            raise BrokerUnavailable(error) from None
        soft, hard = time_limits(job.timeout_s, self.settings)
        try:
            await asyncio.to_thread(
                self.celery.send_task,
                TASK_NAME,
                args=(record.id, job.to_data(), deadline),
                task_id=record.id,
                soft_time_limit=soft,
                time_limit=hard,
            )
        except Exception as error:  # kombu's OperationalError once its retries are spent
            failed = error_of("busy", f"the job could not be queued: {error}", status=503)
            await self.jobs.finish(record.ended(None, failed), {"type": "failed", "error": "busy"})
            raise BrokerUnavailable(error) from None
        return record, True

    async def get(self, job_id: str) -> JobRecord | None:
        try:
            record = await self.jobs.get(job_id)
        except RedisError as error:
            raise BrokerUnavailable(error) from None
        if record is not None and record.state == "running" and self._overdue(record):
            record = await self._expire(record)
        return record

    def _overdue(self, record: JobRecord) -> bool:
        """Running past every limit and past a redelivery: its process was killed at the
        hard time limit, which no task code survives to report."""
        _, hard = time_limits(record.budget_s, self.settings)
        started = record.started_at or record.created_at
        return time.time() > started + hard + self.settings.redelivery_after_s + 10.0

    async def _expire(self, record: JobRecord) -> JobRecord:
        from a2ml_tamp.api.planning import stopped_result

        job = PlanJob.from_data(record.request)
        message = (
            f"the time budget of {job.timeout_s:g} s ran out; the planning process was "
            "stopped at its hard time limit"
        )
        result = await stopped_result(job, message, job.timeout_s)
        ended = record.ended(result, None)
        await self.jobs.finish(ended, {"type": "done", "status": TaskStatus.TIMEOUT})
        return await self.jobs.get(record.id) or ended

    async def cancel(self, job_id: str) -> JobRecord | None:
        record = await self.get(job_id)
        if record is None:
            return None
        if not record.finished:
            error = error_of("cancelled", "the job was cancelled", status=409)
            await self.jobs.finish(
                record.ended(None, error), {"type": "failed", "error": "cancelled"}
            )
            # Celery stops the process running it (celery_app.py: it kills what it started)
            await asyncio.to_thread(
                self.celery.control.revoke, job_id, terminate=True, signal="SIGTERM"
            )
        return await self.jobs.get(job_id)

    async def events(self, job_id: str, after: str = "0") -> AsyncIterator[dict[str, Any]]:
        cursor = after or "0"
        while True:
            fresh = await self.jobs.read_events(job_id, cursor, _BLOCK_MS)
            for event in fresh:
                yield event
                if is_terminal(event):
                    return
            if fresh:
                cursor = str(fresh[-1]["seq"])
                continue
            record = await self.get(job_id)
            if record is None:
                return
            if record.finished:  # its last event was read before: nothing more will come
                cursor_events = await self.jobs.read_events(job_id, cursor, 1)
                for event in cursor_events:
                    yield event
                return

    async def wait(self, job_id: str, timeout_s: float) -> JobRecord:
        deadline = time.monotonic() + timeout_s
        cursor = "0"
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            fresh = await self.jobs.read_events(job_id, cursor, max(1, int(min(left, 1.0) * 1000)))
            if any(is_terminal(event) for event in fresh):
                break
            if fresh:
                cursor = str(fresh[-1]["seq"])
            elif (record := await self.get(job_id)) is not None and record.finished:
                return record
        record = await self.get(job_id)
        if record is None:
            raise KeyError(job_id)
        return record

    async def status(self) -> dict[str, Any]:
        try:
            queued = await self.jobs.queued()
            durations = await self.jobs.durations()
        except RedisError:
            return _status(0, 0, 0)
        self._typical_s = statistics.median(durations) if durations else 1.0
        return _status(1, queued, queued)

    def retry_after_s(self) -> int:
        return max(1, min(60, math.ceil(self._typical_s)))


def _status(ready: int, in_flight: int, queued: int) -> dict[str, Any]:
    return {
        "engine": "celery",
        "size": ready,
        "ready": ready,
        "busy": 0,
        "starting": 0,
        "in_flight": in_flight,
        "max_in_flight": 0,
        "restarts": 0,
        "queued": queued,
    }
