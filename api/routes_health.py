"""GET /health: up, and whether a planning worker is ready."""

from __future__ import annotations

from fastapi import APIRouter

import a2ml_tamp
from a2ml_tamp.api.deps import PlanStoreDep, PoolDep
from a2ml_tamp.api.schemas import Health, WorkerStatus

router = APIRouter(tags=["service"])


@router.get("/health", response_model=Health, summary="Liveness and the planning pool")
async def health(pool: PoolDep, plans: PlanStoreDep) -> Health:
    """Always 200 while the server runs; `status` is `ok` once a worker can take a plan."""
    workers = WorkerStatus(**pool.status())
    status = "ok" if workers.ready + workers.busy > 0 else "starting"
    return Health(
        status=status, version=a2ml_tamp.__version__, workers=workers, kept_plans=len(plans)
    )
