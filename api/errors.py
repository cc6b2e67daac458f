"""How every failure is answered: a JSON body (schemas.ErrorResponse) with a 4xx status that
locates the problem, and a 500 without a traceback for what no input explains.

    InputError (bad PDDL, annotation, scene field, path-like name)  -> 422, file/line/column/field
    UnknownNameError (robot, domain, problem)                        -> 404, the valid names
    another A2mlError (an input the library refuses)                 -> 422
    a body that is not JSON (or not UTF-8) or breaks the schema      -> 422, every field
    PoolBusy                                                         -> 503 + Retry-After
    HTTPException (404 route, 405, 413, 501 ...)                     -> its status
    anything else                                                    -> 500, logged
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from a2ml_tamp.api.planning import PlanningFailed
from a2ml_tamp.api.pool import PoolBusy, WorkerCrashed
from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError

log = logging.getLogger("a2ml_tamp.api")

_HTTP_ERRORS = {
    404: "not_found",
    405: "method_not_allowed",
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


def _field(loc: tuple[Any, ...] | list[Any]) -> str:
    parts = list(loc[1:]) if loc and loc[0] in {"body", "path", "query"} else list(loc)
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "body"


async def _input_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, InputError)
    location = exc.location
    return error_response(
        422,
        "invalid_input",
        str(exc),
        location={
            "source": location.source,
            "line": location.line,
            "column": location.column,
            "field": location.field,
        },
    )


async def _unknown_name(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, UnknownNameError)
    return error_response(
        404, "unknown_name", str(exc), kind=exc.kind, name=exc.name, valid=list(exc.valid)
    )


async def _a2ml_error(request: Request, exc: Exception) -> JSONResponse:
    return error_response(422, "invalid_input", str(exc))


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
    assert isinstance(exc, PoolBusy)
    return error_response(503, "busy", str(exc), headers={"Retry-After": str(exc.retry_after_s)})


async def _http_error(request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    if exc.status_code == 400:  # FastAPI's "error parsing the body": not UTF-8 JSON text
        message = "the body is not valid JSON: it cannot be read as UTF-8 text"
        location = {"source": "<request>", "field": "body"}
        errors = [{"field": "body", "message": message}]
        return error_response(422, "invalid_request", message, location=location, errors=errors)
    error = _HTTP_ERRORS.get(exc.status_code, "error" if exc.status_code < 500 else "internal")
    return error_response(exc.status_code, error, str(exc.detail), headers=exc.headers)


async def _internal(request: Request, exc: Exception) -> JSONResponse:
    log.error("%s %s failed: %r", request.method, request.url.path, exc)
    return error_response(500, "internal", INTERNAL_MESSAGE)


def install_error_handlers(app: FastAPI) -> None:
    """Answer every failure as a JSON ErrorResponse (see the module docstring)."""
    app.add_exception_handler(InputError, _input_error)
    app.add_exception_handler(UnknownNameError, _unknown_name)
    app.add_exception_handler(A2mlError, _a2ml_error)
    app.add_exception_handler(RequestValidationError, _validation_error)
    app.add_exception_handler(PoolBusy, _busy)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    app.add_exception_handler(PlanningFailed, _internal)
    app.add_exception_handler(WorkerCrashed, _internal)
    app.add_exception_handler(Exception, _internal)
