"""POST /plan (the plan result of DESIGN.md), GET /plans/{plan_id} and its viewer page."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Body, HTTPException
from fastapi.responses import HTMLResponse, JSONResponse

from a2ml_tamp.api.deps import PlanStoreDep, PoolDep, SettingsDep
from a2ml_tamp.api.inputs import plan_job
from a2ml_tamp.api.planning import run_plan
from a2ml_tamp.api.schemas import PLAN_EXAMPLES, ErrorResponse, PlanRequest, PlanResponse

router = APIRouter(tags=["plans"])

_ERRORS: dict[int | str, dict[str, Any]] = {
    404: {"model": ErrorResponse, "description": "An unknown robot, domain or problem"},
    413: {"model": ErrorResponse, "description": "The body is over the server's cap"},
    422: {
        "model": ErrorResponse,
        "description": "Invalid PDDL or annotation (file, line, column), an invalid scene "
        "field, a path where a name belongs, a body that breaks the schema",
    },
    500: {"model": ErrorResponse, "description": "A failure no input explains (logged)"},
    503: {
        "model": ErrorResponse,
        "description": "Too many plans running or waiting; see Retry-After",
        "headers": {"Retry-After": {"description": "Seconds", "schema": {"type": "integer"}}},
    },
}


# the viewer answers HTML, its errors JSON: said explicitly, since FastAPI would document a
# model-based error in the route's own media type (text/html)
_JSON_ERROR = {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorResponse"}}}


def _not_kept(plan_id: str, capacity: int) -> HTTPException:
    return HTTPException(
        404, f"no plan {plan_id[:64]!r} here: this server keeps its last {capacity} results"
    )


@router.post(
    "/plan",
    response_model=PlanResponse,
    summary="Plan a task into a verified joint trajectory",
    responses=_ERRORS,
)
async def post_plan(
    request: Annotated[PlanRequest, Body(openapi_examples=PLAN_EXAMPLES)],
    pool: PoolDep,
    plans: PlanStoreDep,
    settings: SettingsDep,
) -> JSONResponse:
    """The same job as `a2ml-tamp solve`. A planning failure is a 200 whose `status` says
    so (`unsolvable`, `geometric_failure`, `timeout`); a plan over its budget is stopped and
    answered `timeout` within about its budget."""
    job = plan_job(
        **request.model_dump(),
        default_timeout_s=settings.default_timeout_s,
        max_timeout_s=settings.max_timeout_s,
    )
    result = await run_plan(job, pool)
    plan_id = plans.add(result)
    return JSONResponse({"plan_id": plan_id, **result})


@router.get(
    "/plans/{plan_id}",
    response_model=PlanResponse,
    summary="A plan result this server computed",
    responses={404: {"model": ErrorResponse, "description": "Not (or no longer) kept"}},
)
async def get_plan(plan_id: str, plans: PlanStoreDep) -> JSONResponse:
    result = plans.get(plan_id)
    if result is None:
        raise _not_kept(plan_id, plans.capacity)
    return JSONResponse({"plan_id": plan_id, **result})


@router.get(
    "/plans/{plan_id}/view",
    response_class=HTMLResponse,
    summary="The viewer page of a plan result this server computed",
    responses={
        200: {
            "content": {"text/html": {"schema": {"type": "string"}}},
            "description": "A self-contained HTML page",
        },
        404: {"content": _JSON_ERROR, "description": "Not (or no longer) kept"},
        501: {"content": _JSON_ERROR, "description": "This version has no viewer"},
    },
)
def view_plan(plan_id: str, plans: PlanStoreDep) -> HTMLResponse:
    result = plans.get(plan_id)
    if result is None:
        raise _not_kept(plan_id, plans.capacity)
    try:
        from a2ml_tamp.outputs.viewer import viewer_html
    except ImportError:
        raise HTTPException(
            501, "this version has no plan viewer (a2ml_tamp.outputs.viewer.viewer_html)"
        ) from None
    return HTMLResponse(viewer_html(result))
