"""The dependencies routes declare (FastAPI's `Annotated` style): the settings and the job
engine. The engine lives on `app.state`, made by the app's lifespan (main.py); the settings
come from the cached `get_settings`, which tests and `a2ml-tamp serve` replace through
`app.dependency_overrides`."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, FastAPI, Request

from a2ml_tamp.api.jobs import JobEngine
from a2ml_tamp.api.settings import Settings, get_settings


def app_settings(app: FastAPI) -> Settings:
    """The settings `app` runs with (an override of get_settings if one is installed), for
    the code that runs outside a request: the lifespan and the middleware."""
    provider = app.dependency_overrides.get(get_settings, get_settings)
    return provider()


def get_engine(request: Request) -> JobEngine:
    return request.app.state.engine


SettingsDep = Annotated[Settings, Depends(get_settings)]
EngineDep = Annotated[JobEngine, Depends(get_engine)]
