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
    default_timeout_s: float = Field(30.0, gt=0, description="a plan's budget when not given")
    max_timeout_s: float = Field(300.0, gt=0, description="the largest budget a request may ask")
    kill_grace_s: float = Field(
        1.0,
        gt=0,
        description="how long past its budget a plan may run before its worker is stopped",
    )
    kept_plans: int = Field(32, ge=1, description="results kept in memory for GET /plans/{id}")
    worker_start_timeout_s: float = Field(120.0, gt=0, description="a worker's start-up bound")

    @property
    def concurrent_plans(self) -> int:
        """The cap on plans running or waiting, never below the number of workers."""
        if self.max_concurrent_plans is None:
            return 4 * self.plan_workers
        return max(self.max_concurrent_plans, self.plan_workers)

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
