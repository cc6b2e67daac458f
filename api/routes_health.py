"""GET /health: up, and whether the engine can take a plan."""

from __future__ import annotations

from fastapi import APIRouter

import a2ml_tamp
from a2ml_tamp.api.deps import EngineDep
from a2ml_tamp.api.schemas import Health, WorkerStatus

router = APIRouter(tags=["service"])


@router.get("/health", response_model=Health, summary="Liveness and the planning engine")
async def health(engine: EngineDep) -> Health:
    """Always 200 while the server runs; `status` is `ok` once a worker can take a plan
    (embedded), or while the queue answers (celery)."""
    state = await engine.status()
    workers = WorkerStatus(**state)
    status = "ok" if workers.ready + workers.busy > 0 else "starting"
    kept = getattr(engine, "kept", None)
    return Health(
        status=status,
        version=a2ml_tamp.__version__,
        workers=workers,
        kept_plans=kept() if callable(kept) else None,
    )
