"""The dependencies routes declare (FastAPI's `Annotated` style): the settings, the planning
pool and the store of recent results. The pool and the store live on `app.state`, made by
the app's lifespan (main.py); the settings come from the cached `get_settings`, which tests
and `a2ml-tamp serve` replace through `app.dependency_overrides`."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, FastAPI, Request

from a2ml_tamp.api.plan_store import PlanStore
from a2ml_tamp.api.pool import PlanningPool
from a2ml_tamp.api.settings import Settings, get_settings


def app_settings(app: FastAPI) -> Settings:
    """The settings `app` runs with (an override of get_settings if one is installed), for
    the code that runs outside a request: the lifespan and the middleware."""
    provider = app.dependency_overrides.get(get_settings, get_settings)
    return provider()


def get_pool(request: Request) -> PlanningPool:
    return request.app.state.pool


def get_plan_store(request: Request) -> PlanStore:
    return request.app.state.plans


SettingsDep = Annotated[Settings, Depends(get_settings)]
PoolDep = Annotated[PlanningPool, Depends(get_pool)]
PlanStoreDep = Annotated[PlanStore, Depends(get_plan_store)]
