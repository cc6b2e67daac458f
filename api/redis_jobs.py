"""Jobs in Redis, for the Celery engine: the record, the events, the idempotency keys.

    a2ml-tamp:job:<id>          the JobRecord as JSON (result included)   expires after the TTL
    a2ml-tamp:events:<id>       a Redis stream of the job's events          ditto
    a2ml-tamp:done:<id>         set once, by whoever ends the job first     ditto
    a2ml-tamp:idempotency:<key> the id of the job first submitted with it   ditto

A job is ended once: `finish` sets the done marker with SET NX and, only if it set it, writes
the final record and the last event, all in one Lua script (atomic in Redis, and never half
done by a client interrupted mid-call), so a job redelivered after its worker vanished, or run
a second time for any reason, is never answered twice. The queue itself is Celery's
(kombu's Redis transport); nothing here is a queue. `SyncJobs` serves the workers,
`AsyncJobs` the API (redis-py's asyncio client).
"""

from __future__ import annotations

import json
import time
from typing import Any

import redis
import redis.asyncio as aioredis

from a2ml_tamp.api.jobs import TERMINAL_EVENTS, JobRecord

PREFIX = "a2ml-tamp"
QUEUE = "a2ml-tamp"
"""The Celery queue's name (a Redis list of that name holds the waiting jobs)."""
DURATIONS = f"{PREFIX}:durations"
"""The last plans' durations [s] (for Retry-After)."""


def record_key(job_id: str) -> str:
    return f"{PREFIX}:job:{job_id}"


def events_key(job_id: str) -> str:
    return f"{PREFIX}:events:{job_id}"


def done_key(job_id: str) -> str:
    return f"{PREFIX}:done:{job_id}"


def idempotency_key(key: str) -> str:
    return f"{PREFIX}:idempotency:{key}"


_FINISH = """
if redis.call('SET', KEYS[1], '1', 'NX', 'EX', ARGV[1]) then
  redis.call('SET', KEYS[2], ARGV[2], 'EX', ARGV[1])
  redis.call('XADD', KEYS[3], 'MAXLEN', '~', '10000', '*', 'data', ARGV[3])
  redis.call('EXPIRE', KEYS[3], ARGV[1])
  return 1
end
return 0
"""


def _finish_args(record: JobRecord, event: dict[str, Any], ttl_s: int) -> dict[str, Any]:
    return {
        "keys": [done_key(record.id), record_key(record.id), events_key(record.id)],
        "args": [ttl_s, json.dumps(record.to_data()), _event_fields(event)["data"]],
    }


def _record(raw: bytes | str | None) -> JobRecord | None:
    return None if raw is None else JobRecord.from_data(json.loads(raw))


def _event_fields(event: dict[str, Any]) -> dict[Any, Any]:
    return {"data": json.dumps({"at": time.time(), **event}, allow_nan=False)}


def decode_event(stream_id: bytes | str, fields: dict[Any, Any]) -> dict[str, Any]:
    """A stream entry as an event: its data, with the stream id as `seq`."""
    raw: Any = fields.get(b"data", fields.get("data"))
    seq = stream_id.decode() if isinstance(stream_id, bytes) else stream_id
    return {"seq": seq, **json.loads(raw)}


class SyncJobs:
    """The job store as a worker uses it."""

    def __init__(self, url: str, ttl_s: int) -> None:
        self.client = redis.Redis.from_url(url)
        self.ttl_s = ttl_s

    def get(self, job_id: str) -> JobRecord | None:
        return _record(self.client.get(record_key(job_id)))

    def put(self, record: JobRecord) -> None:
        self.client.set(record_key(record.id), json.dumps(record.to_data()), ex=self.ttl_s)

    def emit(self, job_id: str, event: dict[str, Any]) -> None:
        key = events_key(job_id)
        pipe = self.client.pipeline()
        pipe.xadd(key, _event_fields(event), maxlen=10_000, approximate=True)
        pipe.expire(key, self.ttl_s)
        pipe.execute()

    def is_done(self, job_id: str) -> bool:
        return bool(self.client.exists(done_key(job_id)))

    def finish(self, record: JobRecord, event: dict[str, Any], duration_s: float) -> bool:
        """Write the ended `record` and its last event, unless the job ended before."""
        script = self.client.register_script(_FINISH)
        if not script(**_finish_args(record, event, self.ttl_s)):
            return False
        pipe = self.client.pipeline()
        pipe.lpush(DURATIONS, f"{duration_s:.4f}")
        pipe.ltrim(DURATIONS, 0, 31)
        pipe.execute()
        return True


class AsyncJobs:
    """The job store as the API uses it."""

    def __init__(self, url: str, ttl_s: int) -> None:
        self.client = aioredis.Redis.from_url(url)
        self.ttl_s = ttl_s

    async def close(self) -> None:
        await self.client.aclose()

    async def get(self, job_id: str) -> JobRecord | None:
        return _record(await self.client.get(record_key(job_id)))

    async def put(self, record: JobRecord) -> None:
        await self.client.set(record_key(record.id), json.dumps(record.to_data()), ex=self.ttl_s)

    async def emit(self, job_id: str, event: dict[str, Any]) -> None:
        key = events_key(job_id)
        async with self.client.pipeline() as pipe:
            pipe.xadd(key, _event_fields(event), maxlen=10_000, approximate=True)
            pipe.expire(key, self.ttl_s)
            await pipe.execute()

    async def claim_key(self, key: str, job_id: str) -> str | None:
        """Tie `key` to `job_id`; None if it was free, else the job it already names."""
        if await self.client.set(idempotency_key(key), job_id, nx=True, ex=self.ttl_s):
            return None
        known = await self.client.get(idempotency_key(key))
        return known.decode() if isinstance(known, bytes) else known

    async def finish(self, record: JobRecord, event: dict[str, Any]) -> bool:
        """Write the ended `record` and its last event, unless the job ended before."""
        script = self.client.register_script(_FINISH)
        return bool(await script(**_finish_args(record, event, self.ttl_s)))

    async def read_events(self, job_id: str, after: str, block_ms: int) -> list[dict[str, Any]]:
        """The events after stream id `after` ("0" for all), waiting up to `block_ms`."""
        answer: Any = await self.client.xread({events_key(job_id): after}, block=block_ms)
        return [decode_event(sid, fields) for _, entries in answer or () for sid, fields in entries]

    async def durations(self) -> list[float]:
        return [float(x) for x in await self.client.lrange(DURATIONS, 0, -1)]

    async def queued(self) -> int:
        return int(await self.client.llen(QUEUE))


def is_terminal(event: dict[str, Any]) -> bool:
    return event.get("type") in TERMINAL_EVENTS
