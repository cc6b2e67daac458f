"""`a2ml-tamp serve`: the service under uvicorn.

One uvicorn process serves HTTP on one event loop; `workers` is the number of planning
processes beneath it (pool.py), which is where the CPU goes (several uvicorn processes would
each hold a pool and jobs of their own). With A2ML_TAMP_BROKER_URL set, the plans run on
Celery workers instead (`a2ml-tamp worker`) and `workers` is unused: the API is stateless,
and as many replicas as needed serve the same jobs.
"""

from __future__ import annotations

import logging
import sys

from a2ml_tamp.api.settings import get_settings

EXIT_OK = 0
EXIT_BAD_INPUT = 2


def run(host: str, port: int, workers: int) -> int:
    """Serve on host:port with `workers` planning processes until stopped; the exit code."""
    import uvicorn

    from a2ml_tamp.api.http_protocol import JsonErrorsH11Protocol
    from a2ml_tamp.api.main import create_app

    if not 0 <= port <= 65535:
        sys.stderr.write(f"a2ml-tamp serve: --port must be 0..65535, got {port}\n")
        return EXIT_BAD_INPUT
    if not 1 <= workers <= 64:
        sys.stderr.write(f"a2ml-tamp serve: --workers must be 1..64, got {workers}\n")
        return EXIT_BAD_INPUT
    try:
        settings = get_settings().model_copy(update={"plan_workers": workers})
        settings.check_engine()
    except ValueError as error:
        sys.stderr.write(f"a2ml-tamp serve: {error}\n")
        return EXIT_BAD_INPUT
    logging.basicConfig(level=logging.INFO, format="%(levelname)s:     %(name)s: %(message)s")
    config = uvicorn.Config(
        create_app(settings),
        host=host,
        port=port,
        http=JsonErrorsH11Protocol,
        timeout_graceful_shutdown=10,
        log_level="info",
    )
    server = uvicorn.Server(config)
    try:
        server.run()
    except SystemExit as stop:  # uvicorn exits when it cannot bind
        return EXIT_OK if stop.code in (None, 0) and server.started else EXIT_BAD_INPUT
    return EXIT_OK if server.started else EXIT_BAD_INPUT
