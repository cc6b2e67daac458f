"""The service's settings: bounds and pool sizes, read once from the environment.

Every value has a default that suits one machine; each can be set by an environment variable
named after it (`A2ML_TAMP_PLAN_WORKERS=4`). `get_settings()` is cached: the app reads it
through a dependency (deps.py), so tests and `a2ml-tamp serve` replace it through
`app.dependency_overrides[get_settings]` instead of patching globals.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from functools import lru_cache

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from a2ml_tamp.budget import DEFAULT_TIMEOUT_S

ENV_PREFIX = "A2ML_TAMP_"


class Settings(BaseModel):
    """Bounds of the HTTP service (times in seconds, sizes in bytes)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    plan_workers: int = Field(2, ge=1, le=64, description="planning worker processes")
    max_concurrent_plans: int | None = Field(
        None,
        ge=1,
        le=4096,
        description="plans running or waiting for a worker (beyond: 503); null: 4 per worker",
    )
    max_body_bytes: int = Field(1_000_000, ge=1_024, description="request body cap; beyond: 413")
    default_timeout_s: float = Field(
        DEFAULT_TIMEOUT_S, gt=0, description="a plan's budget when not given"
    )
    max_timeout_s: float = Field(300.0, gt=0, description="the largest budget a request may ask")
    kill_grace_s: float = Field(
        1.0,
        gt=0,
        description="how long past its budget a plan may run before its worker is stopped",
    )
    kept_plans: int = Field(
        256, ge=1, description="jobs and results the embedded engine keeps in memory"
    )
    worker_start_timeout_s: float = Field(120.0, gt=0, description="a worker's start-up bound")
    worker_memory_mb: int = Field(
        4096,
        ge=0,
        description="address space a planning worker may use [MiB] (RLIMIT_AS); 0: no cap",
    )
    max_json_depth: int = Field(
        32, ge=4, le=256, description="how deeply a request's JSON may nest (beyond: 422)"
    )
    max_scene_bodies: int = Field(
        1000, ge=1, description="obstacles + objects a scene may hold (beyond: 422)"
    )
    broker_url: str | None = Field(
        None,
        description="redis://host:port/db: plan jobs go to Celery workers (`a2ml-tamp "
        "worker`), jobs and results live in that Redis; unset: the embedded pool",
    )
    result_ttl_s: int = Field(
        7 * 24 * 3600, ge=60, description="how long Redis keeps a job and its result [s]"
    )
    visibility_timeout_s: float | None = Field(
        None,
        gt=0,
        description="how long a job taken by a worker that vanished stays invisible before "
        "Redis hands it to another [s]; null: the largest budget + 60 s",
    )

    @property
    def concurrent_plans(self) -> int:
        """The cap on plans running or waiting, never below the number of workers."""
        if self.max_concurrent_plans is None:
            return 4 * self.plan_workers
        return max(self.max_concurrent_plans, self.plan_workers)

    @property
    def redelivery_after_s(self) -> float:
        """The broker's visibility timeout: longer than any job may run."""
        if self.visibility_timeout_s is not None:
            return self.visibility_timeout_s
        return self.max_timeout_s + self.kill_grace_s + 60.0

    def check_engine(self) -> None:
        """Raise ValueError when the engine the settings name cannot run here."""
        if not self.broker_url:
            return
        if not self.broker_url.startswith(("redis://", "rediss://", "unix://")):
            raise ValueError(
                f"{ENV_PREFIX}BROKER_URL must be a redis:// URL, got {self.broker_url[:80]!r}"
            )
        try:
            import celery  # noqa: F401
            import redis  # noqa: F401
        except ImportError:
            raise ValueError(
                f"{ENV_PREFIX}BROKER_URL needs the cluster extra: pip install 'a2ml-tamp[cluster]'"
            ) from None

    @classmethod
    def from_env(cls, environ: Mapping[str, str] | None = None) -> Settings:
        """Settings from `A2ML_TAMP_<FIELD>` variables (upper case), defaults for the rest."""
        environ = os.environ if environ is None else environ
        values = {
            name: environ[ENV_PREFIX + name.upper()]
            for name in cls.model_fields
            if ENV_PREFIX + name.upper() in environ
        }
        try:
            return cls.model_validate(values, strict=False)
        except ValidationError as error:
            problems = "; ".join(
                f"{ENV_PREFIX}{str(e['loc'][0]).upper()}: {e['msg']}" for e in error.errors()
            )
            raise ValueError(f"bad service settings: {problems}") from None


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The settings of this process (from the environment, read once)."""
    return Settings.from_env()
