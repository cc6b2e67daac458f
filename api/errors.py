"""How every failure is answered: a JSON body (schemas.ErrorResponse) with a 4xx status that
locates the problem, and a 500 without a traceback for what no input explains.

    InputError (bad PDDL, annotation, scene field, path-like name)  -> 422, file/line/column/field
    UnknownNameError (robot, domain, problem)                        -> 404, the valid names
    OverMemoryLimit (a plan over a worker's memory cap)              -> 422 over_memory_limit
    another A2mlError (an input the library refuses)                 -> 422
    a body that is not JSON (or not UTF-8), nests too deeply, or
    breaks the schema                                                -> 422, every field
    PoolBusy, WorkerCrashed (lost twice mid-plan)                    -> 503 + Retry-After
    JobFailed (a job's error, answered by POST /plan)                -> the job's error
    HTTPException (404 route, 405, 413, 501 ...)                     -> its status
    anything else                                                    -> 500, logged

A malformed HTTP request that never reaches the app (a bad Content-Length) is answered by
the server's protocol (http_protocol.py) with the same JSON body.
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from a2ml_tamp.api.jobs import JobFailed
from a2ml_tamp.api.json_depth import text_depth
from a2ml_tamp.api.planning import OverMemoryLimit, PlanningFailed
from a2ml_tamp.api.pool import PoolBusy, WorkerCrashed
from a2ml_tamp.api.settings import get_settings
from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError

log = logging.getLogger("a2ml_tamp.api")

_HTTP_ERRORS = {
    404: "not_found",
    405: "method_not_allowed",
    408: "request_timeout",
    413: "request_too_large",
    501: "not_implemented",
    503: "busy",
}
INTERNAL_MESSAGE = "the server failed unexpectedly; its log has the details"


def error_response(
    status: int, error: str, message: str, headers: dict[str, str] | None = None, **extra: Any
) -> JSONResponse:
    body = {"error": error, "message": message}
    body.update({key: value for key, value in extra.items() if value is not None})
    return JSONResponse(body, status_code=status, headers=headers)


def exception_body(exc: Exception) -> tuple[int, dict[str, Any]]:
    """(status, ErrorResponse body) of an error of the library or of the planning (a job's
    `error` is this body)."""
    if isinstance(exc, InputError):
        location = exc.location
        return 422, {
            "error": "invalid_input",
            "message": str(exc),
            "location": {
                "source": location.source,
                "line": location.line,
                "column": location.column,
                "field": location.field,
            },
        }
    if isinstance(exc, UnknownNameError):
        return 404, {
            "error": "unknown_name",
            "message": str(exc),
            "kind": exc.kind,
            "name": exc.name,
            "valid": list(exc.valid),
        }
    if isinstance(exc, OverMemoryLimit):
        return 422, {"error": "over_memory_limit", "message": str(exc)}
    if isinstance(exc, A2mlError):
        return 422, {"error": "invalid_input", "message": str(exc)}
    if isinstance(exc, WorkerCrashed):
        return 503, {"error": "worker_lost", "message": str(exc)}
    if isinstance(exc, PoolBusy):
        return 503, {"error": "busy", "message": str(exc)}
    log.error("a plan failed: %r", exc)
    return 500, {"error": "internal", "message": INTERNAL_MESSAGE}


def job_error_body(exc: Exception, **extra: Any) -> dict[str, Any]:
    """A failed job's `error`: the ErrorResponse body of `exc` and its HTTP `status`."""
    status, body = exception_body(exc)
    return {**body, "status": status, **{k: v for k, v in extra.items() if v is not None}}


def _field(loc: tuple[Any, ...] | list[Any]) -> str:
    parts = list(loc[1:]) if loc and loc[0] in {"body", "path", "query"} else list(loc)
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "body"


async def _library_error(request: Request, exc: Exception) -> JSONResponse:
    status, body = exception_body(exc)
    return error_response(status, **body)


async def _job_failed(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, JobFailed)
    body = dict(exc.body)
    retry = body.pop("retry_after_s", None)
    headers = {"Retry-After": str(retry)} if retry is not None else None
    return error_response(exc.status, headers=headers, **body)


async def _validation_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    errors = []
    for item in exc.errors():
        message = str(item.get("msg", "invalid"))
        if item.get("type") == "json_invalid":
            reason = (item.get("ctx") or {}).get("error", "")
            position = item["loc"][-1] if item.get("loc") else "?"
            message = f"the body is not valid JSON: {reason} (at character {position})"
            errors.append({"field": "body", "message": message})
            continue
        errors.append({"field": _field(item.get("loc", ())), "message": message})
    first = errors[0] if errors else {"field": "body", "message": "invalid request"}
    return error_response(
        422,
        "invalid_request",
        f"{first['field']}: {first['message']}",
        location={"source": "<request>", "field": first["field"]},
        errors=errors,
    )


async def _busy(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, PoolBusy | WorkerCrashed)
    status, body = exception_body(exc)
    return error_response(status, headers={"Retry-After": str(exc.retry_after_s)}, **body)


async def _body_error_message(request: Request) -> str:
    """Why FastAPI could not parse the body: nested too deeply, or not UTF-8 JSON text."""
    limit = _depth_limit(request)
    try:
        body = await request.body()
    except Exception:  # the body was consumed elsewhere: say what is most likely
        body = b""
    if text_depth(body, limit) > limit:
        return f"the body nests deeper than {limit} levels of arrays and objects"
    return "the body is not valid JSON: it cannot be read as UTF-8 text"


def _depth_limit(request: Request) -> int:
    provider = request.app.dependency_overrides.get(get_settings, get_settings)
    return provider().max_json_depth


async def _http_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    if exc.status_code == 400:  # FastAPI's "error parsing the body": not UTF-8, too deep
        message = await _body_error_message(request)
        location = {"source": "<request>", "field": "body"}
        errors = [{"field": "body", "message": message}]
        return error_response(422, "invalid_request", message, location=location, errors=errors)
    error = _HTTP_ERRORS.get(exc.status_code, "error" if exc.status_code < 500 else "internal")
    headers = dict(exc.headers) if exc.headers else None
    return error_response(exc.status_code, error, str(exc.detail), headers=headers)


async def _internal(request: Request, exc: Exception) -> JSONResponse:
    log.error("%s %s failed: %r", request.method, request.url.path, exc)
    return error_response(500, "internal", INTERNAL_MESSAGE)


def install_error_handlers(app: FastAPI) -> None:
    """Answer every failure as a JSON ErrorResponse (see the module docstring)."""
    app.add_exception_handler(A2mlError, _library_error)
    app.add_exception_handler(RequestValidationError, _validation_error)
    app.add_exception_handler(PoolBusy, _busy)
    app.add_exception_handler(WorkerCrashed, _busy)
    app.add_exception_handler(JobFailed, _job_failed)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    app.add_exception_handler(PlanningFailed, _internal)
    app.add_exception_handler(Exception, _internal)
