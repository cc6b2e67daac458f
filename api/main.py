"""The FastAPI app: routers, error handlers, the body cap, the offline docs, and the job
engine's life.

    uvicorn a2ml_tamp.api.main:app          # or: a2ml-tamp serve (server.py)

`create_app(settings)` builds an app; `app` is one with the settings of the environment.
The engine is the embedded pool, or Celery when `broker_url` is set (engine_*.py). /docs and
/redoc load their scripts and styles from the installed fastapi-offline package, never from
a CDN, so they work air-gapped.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI
from fastapi_offline import FastAPIOffline

import a2ml_tamp
from a2ml_tamp.api import routes_domains, routes_health, routes_jobs, routes_plans, routes_robots
from a2ml_tamp.api.body_limit import BodySizeLimit
from a2ml_tamp.api.deps import app_settings
from a2ml_tamp.api.errors import install_error_handlers
from a2ml_tamp.api.jobs import JobEngine
from a2ml_tamp.api.planning import preload
from a2ml_tamp.api.settings import Settings, get_settings

DESCRIPTION = """Task-and-motion planning for 7-DoF anthropomorphic arms with the A²ML motion
language. `POST /plan` takes a PDDL task (a shipped domain and problem by name, or your own
text), a scene as JSON and a robot's name, and returns the self-contained plan result: the
plan, the verified joint trajectory, the replanning iterations and the timings. `POST /jobs`
queues the same request as a job (`GET /jobs/{id}`, its events as server-sent events,
`DELETE` to cancel), run by this server's planning processes or by Celery workers.

Every request is bounded: its body in size and nesting, its scene in bodies, its plan in time
(the planning process is stopped at the deadline and the answer says `timeout`) and memory,
and the number of plans at once (503 with Retry-After beyond it). Errors are JSON that locate
the problem."""


def make_engine(settings: Settings) -> JobEngine:
    """The Celery engine when a broker is set, else the embedded pool."""
    if settings.broker_url:
        from a2ml_tamp.api.engine_celery import CeleryEngine

        return CeleryEngine(settings)
    from a2ml_tamp.api.engine_embedded import EmbeddedEngine

    return EmbeddedEngine(settings)


@asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    engine = make_engine(app_settings(app))
    app.state.engine = engine
    await engine.start()
    preloading = asyncio.create_task(asyncio.to_thread(preload))
    try:
        yield
    finally:
        await engine.close()
        await preloading


def _with_server_bounds(app: FastAPI) -> None:
    """The OpenAPI document states this server's bounds (settings), not the schema's."""
    build = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is not None:
            return app.openapi_schema
        schema = build()
        settings = app_settings(app)
        budget = schema["components"]["schemas"]["PlanRequest"]["properties"]["timeout_s"]
        for option in budget.get("anyOf", [budget]):
            if option.get("type") == "number":
                option["maximum"] = settings.max_timeout_s
        budget["description"] += (
            f" This server: at most {settings.max_timeout_s:g} s, "
            f"{settings.default_timeout_s:g} s when not given."
        )
        app.openapi_schema = schema
        return schema

    app.openapi = openapi  # type: ignore[method-assign]


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service; with `settings`, they replace get_settings() for this app."""
    app = FastAPIOffline(
        title="a2ml-tamp",
        version=a2ml_tamp.__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
    )
    if settings is not None:
        app.dependency_overrides[get_settings] = lambda: settings
    app.add_middleware(
        BodySizeLimit,
        max_bytes=lambda: app_settings(app).max_body_bytes,
        max_wait_s=lambda: app_settings(app).max_timeout_s,
    )
    install_error_handlers(app)
    for routes in (routes_plans, routes_jobs, routes_robots, routes_domains, routes_health):
        app.include_router(routes.router)
    _with_server_bounds(app)
    return app


app = create_app()
