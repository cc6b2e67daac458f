"""The app in process (no server): settings are injected through `get_settings`, which a
test replaces with `dependency_overrides`, and a failure no input explains is a 500 JSON body
without a traceback."""

from __future__ import annotations

import warnings

import pytest
from fastapi import APIRouter

with warnings.catch_warnings():  # starlette's notice about its test client's httpx
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from a2ml_tamp.api.main import create_app
from a2ml_tamp.api.settings import Settings, get_settings
from tests.api.tasks import CORRIDOR_DOMAIN, corridor_problem, plan_body


def test_settings_are_replaced_through_dependency_overrides() -> None:
    app = create_app()
    app.dependency_overrides[get_settings] = lambda: Settings(max_body_bytes=2_048)
    with TestClient(app) as client:  # the lifespan starts the pool with these settings
        assert client.get("/health").json()["workers"]["size"] == 2
        body = plan_body(CORRIDOR_DOMAIN, corridor_problem(3) + " " * 3_000)
        response = client.post("/plan", json=body)
        assert response.status_code == 413
        assert "2048 bytes" in response.json()["message"]


def test_settings_come_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("A2ML_TAMP_PLAN_WORKERS", "3")
    monkeypatch.setenv("A2ML_TAMP_KILL_GRACE_S", "0.5")
    settings = Settings.from_env()
    assert settings.plan_workers == 3 and settings.kill_grace_s == 0.5
    assert settings.concurrent_plans == 12
    monkeypatch.setenv("A2ML_TAMP_PLAN_WORKERS", "none")
    with pytest.raises(ValueError, match="A2ML_TAMP_PLAN_WORKERS"):
        Settings.from_env()


def test_an_unexpected_failure_is_a_500_without_a_traceback() -> None:
    app = create_app(Settings(plan_workers=1))
    broken = APIRouter()

    @broken.get("/broken")
    def fail() -> None:
        raise RuntimeError("a secret /server/path in a traceback")

    app.include_router(broken)
    client = TestClient(app, raise_server_exceptions=False)  # no lifespan: no pool needed
    response = client.get("/broken")
    assert response.status_code == 500
    assert response.json()["error"] == "internal"
    assert "secret" not in response.text and "Traceback" not in response.text


def test_a_broker_that_is_not_redis_is_refused_with_its_variable() -> None:
    with pytest.raises(ValueError, match="A2ML_TAMP_BROKER_URL must be a redis:// URL"):
        Settings(broker_url="amqp://queue:5672").check_engine()
    Settings(broker_url="redis://127.0.0.1:6379/0").check_engine()
    Settings().check_engine()  # the embedded engine needs nothing
