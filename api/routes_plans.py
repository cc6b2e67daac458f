"""POST /plan (the plan result, docs/ARCHITECTURE.md), GET /plans/{plan_id} and its viewer page.

POST /plan is a job of the engine (jobs.py) that the request waits for: the same machinery
as POST /jobs, so its result is GET /plans/{id} and GET /jobs/{id} alike. Its budget counts
from the moment the request arrived (reading the body, the queue and the plan together); a
client that goes away cancels its job, which frees its slot and stops its plan.
"""

from __future__ import annotations

import asyncio
import time
from typing import Annotated, Any

from fastapi import APIRouter, Body, HTTPException, Request, Response
from fastapi.responses import HTMLResponse, JSONResponse

from a2ml_tamp.api.deps import EngineDep, SettingsDep
from a2ml_tamp.api.inputs import PlanJob, plan_job
from a2ml_tamp.api.jobs import JobEngine, JobFailed
from a2ml_tamp.api.planning import stopped_result
from a2ml_tamp.api.schemas import PLAN_EXAMPLES, ErrorResponse, PlanRequest, PlanResponse
from a2ml_tamp.api.settings import Settings

router = APIRouter(tags=["plans"])

PLAN_ERRORS: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorResponse, "description": "An unknown robot, domain or problem"},
    413: {"model": ErrorResponse, "description": "The body is over the server's cap"},
    422: {
        "model": ErrorResponse,
        "description": "Invalid PDDL or annotation (file, line, column), an invalid scene "
        "field, a scene too large or too deeply nested, a path where a name belongs, a body "
        "that breaks the schema, a plan over a worker's memory cap",
    },
    500: {"model": ErrorResponse, "description": "A failure no input explains (logged)"},
    503: {
        "model": ErrorResponse,
        "description": "Too many plans running or waiting, or the plan's workers were lost "
        "twice; see Retry-After",
        "headers": {"Retry-After": {"description": "Seconds", "schema": {"type": "integer"}}},
    },
}
CLIENT_GONE = 499  # nginx's "client closed request": nobody reads it
_WAIT_MARGIN_S = 30.0


# the viewer answers HTML, its errors JSON: said explicitly, since FastAPI would document a
# model-based error in the route's own media type (text/html)
_JSON_ERROR = {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorResponse"}}}


def checked_job(request: PlanRequest, settings: Settings) -> PlanJob:
    """The request as a checked job, within the server's bounds (inputs.plan_job)."""
    return plan_job(
        **request.model_dump(),
        default_timeout_s=settings.default_timeout_s,
        max_timeout_s=settings.max_timeout_s,
        max_json_depth=settings.max_json_depth,
        max_scene_bodies=settings.max_scene_bodies,
    )


def received_at(request: Request) -> float:
    """When the request arrived (epoch seconds; body_limit.py stamps it)."""
    return float(getattr(request.state, "received_at", time.time()))


async def _client_gone(request: Request) -> None:
    """Return when the client disconnects (the body is read: the next message says so)."""
    while True:
        message = await request.receive()
        if message["type"] == "http.disconnect":
            return


async def _plan(
    engine: JobEngine, job: PlanJob, deadline: float, grace_s: float, request: Request
) -> dict[str, Any] | None:
    """The job's plan result, or None when the client went away (its job is cancelled)."""
    record, _ = await engine.submit(job, deadline=deadline)
    waiting = asyncio.ensure_future(
        engine.wait(record.id, max(0.0, deadline - time.time()) + grace_s + _WAIT_MARGIN_S)
    )
    gone = asyncio.ensure_future(_client_gone(request))
    try:
        await asyncio.wait({waiting, gone}, return_when=asyncio.FIRST_COMPLETED)
    except asyncio.CancelledError:  # the server is stopping: so is the plan
        waiting.cancel()
        await engine.cancel(record.id)
        raise
    finally:
        gone.cancel()
    if not waiting.done():
        waiting.cancel()
        await engine.cancel(record.id)
        return None
    record = waiting.result()
    if not record.finished:  # no worker answered in time (celery: none running)
        await engine.cancel(record.id)
        message = (
            f"the time budget of {job.timeout_s:g} s ran out while the plan waited for a worker"
        )
        return {"plan_id": record.id, **await stopped_result(job, message, job.timeout_s)}
    if record.error is not None:
        error = dict(record.error)
        if error.get("error") == "busy" or error.get("error") == "worker_lost":
            error.setdefault("retry_after_s", engine.retry_after_s())
        raise JobFailed(error)
    return {"plan_id": record.id, **(record.result or {})}


@router.post(
    "/plan",
    response_model=PlanResponse,
    summary="Plan a task into a verified joint trajectory",
    responses=PLAN_ERRORS,
)
async def post_plan(
    body: Annotated[PlanRequest, Body(openapi_examples=PLAN_EXAMPLES)],
    request: Request,
    engine: EngineDep,
    settings: SettingsDep,
) -> Response:
    """The same job as `a2ml-tamp solve`. A planning failure is a 200 whose `status` says
    so (`unsolvable`, `geometric_failure`, `timeout`); a plan over its budget is stopped and
    answered `timeout` within about its budget, which counts from the request's arrival."""
    job = checked_job(body, settings)
    deadline = received_at(request) + job.timeout_s
    result = await _plan(engine, job, deadline, settings.kill_grace_s, request)
    if result is None:
        return Response(status_code=CLIENT_GONE)
    return JSONResponse(result)


def _not_kept(plan_id: str) -> HTTPException:
    return HTTPException(
        404, f"no plan {plan_id[:64]!r} here: never made, not finished, or no longer kept"
    )


async def _result(engine: JobEngine, plan_id: str) -> dict[str, Any]:
    record = await engine.get(plan_id)
    if record is None or record.result is None:
        raise _not_kept(plan_id)
    return record.result


@router.get(
    "/plans/{plan_id}",
    response_model=PlanResponse,
    summary="A plan result this service computed (POST /plan or a job)",
    responses={404: {"model": ErrorResponse, "description": "Not (or no longer) kept"}},
)
async def get_plan(plan_id: str, engine: EngineDep) -> JSONResponse:
    return JSONResponse({"plan_id": plan_id, **await _result(engine, plan_id)})


@router.get(
    "/plans/{plan_id}/view",
    response_class=HTMLResponse,
    summary="The viewer page of a plan result this service computed",
    responses={
        200: {
            "content": {"text/html": {"schema": {"type": "string"}}},
            "description": "A self-contained HTML page",
        },
        404: {"content": _JSON_ERROR, "description": "Not (or no longer) kept"},
        501: {"content": _JSON_ERROR, "description": "This version has no viewer"},
    },
)
async def view_plan(plan_id: str, engine: EngineDep) -> HTMLResponse:
    result = await _result(engine, plan_id)
    try:
        from a2ml_tamp.outputs.viewer import viewer_html
    except ImportError:
        raise HTTPException(
            501, "this version has no plan viewer (a2ml_tamp.outputs.viewer.viewer_html)"
        ) from None
    return HTMLResponse(await asyncio.to_thread(viewer_html, result))
