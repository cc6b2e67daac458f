"""Plan jobs: POST /jobs (202 + Location), GET /jobs/{id}, DELETE /jobs/{id}, and
GET /jobs/{id}/events (server-sent events). The body is POST /plan's; the `Idempotency-Key`
header makes a retried submission the same job."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator
from typing import Annotated, Any

from fastapi import APIRouter, Body, Depends, Header, HTTPException
from fastapi.responses import JSONResponse
from fastapi.sse import EventSourceResponse, ServerSentEvent

from a2ml_tamp.api.deps import EngineDep, SettingsDep
from a2ml_tamp.api.jobs import JobRecord
from a2ml_tamp.api.routes_plans import PLAN_ERRORS, checked_job
from a2ml_tamp.api.schemas import PLAN_EXAMPLES, ErrorResponse, JobResponse, PlanRequest

router = APIRouter(tags=["jobs"])

IDEMPOTENCY_KEY_PATTERN = r"^[\x21-\x7e]{1,200}$"
_NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorResponse, "description": "No such job (or expired)"}
}


def _job_body(record: JobRecord) -> dict[str, Any]:
    data = record.to_data()
    data.pop("request", None)
    return data


def _missing(job_id: str) -> HTTPException:
    return HTTPException(404, f"no job {job_id[:64]!r} here: never submitted, or expired")


async def _existing_job(job_id: str, engine: EngineDep) -> JobRecord:
    """The job `job_id` (a dependency, so that a missing one is a 404 before any event)."""
    record = await engine.get(job_id)
    if record is None:
        raise _missing(job_id)
    return record


@router.post(
    "/jobs",
    status_code=202,
    response_model=JobResponse,
    summary="Queue a plan job (the body of POST /plan)",
    responses={
        **PLAN_ERRORS,
        200: {"model": JobResponse, "description": "The job this Idempotency-Key made before"},
        202: {
            "model": JobResponse,
            "description": "Queued; Location names it",
            "headers": {"Location": {"schema": {"type": "string"}}},
        },
    },
)
async def post_job(
    body: Annotated[PlanRequest, Body(openapi_examples=PLAN_EXAMPLES)],
    engine: EngineDep,
    settings: SettingsDep,
    idempotency_key: Annotated[
        str | None,
        Header(
            pattern=IDEMPOTENCY_KEY_PATTERN,
            description="Any printable key of yours: the same key answers the same job",
        ),
    ] = None,
) -> JSONResponse:
    """Check the request as POST /plan does (its errors at once), queue it and answer 202
    with the job and its Location. The budget starts when a worker takes the job."""
    job = checked_job(body, settings)
    record, created = await engine.submit(job, idempotency_key=idempotency_key)
    return JSONResponse(
        _job_body(record),
        status_code=202 if created else 200,
        headers={"Location": f"/jobs/{record.id}"},
    )


@router.get(
    "/jobs/{job_id}",
    response_model=JobResponse,
    summary="A job: queued, running, done (with its plan result) or failed",
    responses=_NOT_FOUND,
)
async def get_job(record: Annotated[JobRecord, Depends(_existing_job)]) -> JSONResponse:
    return JSONResponse(_job_body(record))


@router.delete(
    "/jobs/{job_id}",
    response_model=JobResponse,
    summary="Cancel a job: a queued one never runs, a running plan is stopped",
    responses=_NOT_FOUND,
)
async def delete_job(job_id: str, engine: EngineDep) -> JSONResponse:
    """The job as it ends: `failed` with error `cancelled`, or as it was if it had ended."""
    record = await engine.cancel(job_id)
    if record is None:
        raise _missing(job_id)
    return JSONResponse(_job_body(record))


@router.get(
    "/jobs/{job_id}/events",
    response_class=EventSourceResponse,
    summary="The job's progress as server-sent events",
    responses={
        404: {
            "content": {
                "application/json": {"schema": {"$ref": "#/components/schemas/ErrorResponse"}}
            },
            "description": "No such job (or expired)",
        }
    },
)
async def job_events(
    record: Annotated[JobRecord, Depends(_existing_job)],
    engine: EngineDep,
    last_event_id: Annotated[str | None, Header(max_length=64)] = None,
) -> AsyncIterator[ServerSentEvent]:
    """`queued`, `started`, `action` (each refined action), `replan`, then `done` or
    `failed`; the stream ends after the last. Each event's id resumes it (Last-Event-ID)."""
    async for event in engine.events(record.id, last_event_id or "0"):
        yield ServerSentEvent(
            event=str(event.get("type", "message")),
            id=str(event["seq"]),
            raw_data=json.dumps(event, allow_nan=False),
        )
