"""The FastAPI app: routers, error handlers, the body cap, and the planning pool's life.

    uvicorn a2ml_tamp.api.main:app          # or: a2ml-tamp serve (server.py)

`create_app(settings)` builds an app; `app` is one with the settings of the environment.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI

import a2ml_tamp
from a2ml_tamp.api import routes_domains, routes_health, routes_plans, routes_robots
from a2ml_tamp.api.body_limit import BodySizeLimit
from a2ml_tamp.api.deps import app_settings
from a2ml_tamp.api.errors import install_error_handlers
from a2ml_tamp.api.plan_store import PlanStore
from a2ml_tamp.api.planning import preload
from a2ml_tamp.api.pool import PlanningPool
from a2ml_tamp.api.settings import Settings, get_settings

DESCRIPTION = """Task-and-motion planning for 7-DoF anthropomorphic arms with the A²ML motion
language. `POST /plan` takes a PDDL task (a shipped domain and problem by name, or your own
text), a scene as JSON and a robot's name, and returns the self-contained plan result: the
plan, the verified joint trajectory, the replanning iterations and the timings.

Every request is bounded: its body in size, its plan in time (the planning process is stopped
at the deadline and the answer says `timeout`), and the number of plans at once (503 with
Retry-After beyond it). Errors are JSON that locate the problem."""


@asynccontextmanager
async def lifespan(app: FastAPI) -> AsyncIterator[None]:
    settings = app_settings(app)
    pool = PlanningPool(
        settings.plan_workers,
        settings.concurrent_plans,
        kill_grace_s=settings.kill_grace_s,
        start_timeout_s=settings.worker_start_timeout_s,
    )
    app.state.pool = pool
    app.state.plans = PlanStore(settings.kept_plans)
    pool.start()
    preloading = asyncio.create_task(asyncio.to_thread(preload))
    try:
        yield
    finally:
        await pool.close()
        await preloading


def create_app(settings: Settings | None = None) -> FastAPI:
    """The service; with `settings`, they replace get_settings() for this app."""
    app = FastAPI(
        title="a2ml-tamp",
        version=a2ml_tamp.__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
    )
    if settings is not None:
        app.dependency_overrides[get_settings] = lambda: settings
    app.add_middleware(BodySizeLimit, max_bytes=lambda: app_settings(app).max_body_bytes)
    install_error_handlers(app)
    for routes in (routes_plans, routes_robots, routes_domains, routes_health):
        app.include_router(routes.router)
    return app


app = create_app()
