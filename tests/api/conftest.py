"""The service under test runs for real: `a2ml-tamp serve` (the installed console script) in a
subprocess on 127.0.0.1 at a free port, started from a folder outside the repository, talked
to over HTTP with httpx.

Two servers start together at the session's first API test: `service` (2 planning workers,
the defaults) for most tests, and `bounded_service` (1 worker, at most 2 plans at once, a
worker stopped 0.25 s past its deadline) for the tests that stop workers and fill the pool.
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

START_TIMEOUT_S = 120.0


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def serve_command(port: int, workers: int) -> list[str]:
    """`a2ml-tamp serve` as installed beside this interpreter (else through the CLI module)."""
    script = Path(sys.executable).with_name("a2ml-tamp")
    launcher = (
        [str(script)]
        if script.is_file()
        else [sys.executable, "-c", "import sys; from a2ml_tamp.cli import main; sys.exit(main())"]
    )
    return [
        *launcher,
        "serve",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--workers",
        str(workers),
    ]


@dataclass
class Service:
    """A running server: its URL, process and log."""

    url: str
    process: subprocess.Popen[bytes]
    log: Path
    workers: int

    def client(self, timeout: float = 120.0) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=timeout)

    def log_tail(self, characters: int = 4000) -> str:
        return self.log.read_text(errors="replace")[-characters:]

    def wait_ready(self, timeout_s: float = START_TIMEOUT_S) -> None:
        """Until every planning worker is ready (health says so)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                pytest.fail(f"the server ended ({self.process.returncode}):\n{self.log_tail()}")
            try:
                workers = httpx.get(f"{self.url}/health", timeout=2.0).json()["workers"]
                if workers["ready"] == workers["size"]:
                    return
            except (httpx.HTTPError, ValueError, KeyError):
                pass
            time.sleep(0.2)
        pytest.fail(f"the server was not ready within {timeout_s:g} s:\n{self.log_tail()}")

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


def start_service(folder: Path, workers: int, **settings: object) -> Service:
    folder.mkdir(parents=True, exist_ok=True)
    port = free_port()
    environment = {**os.environ, "PYTHONUNBUFFERED": "1"}
    environment.update({f"A2ML_TAMP_{k.upper()}": str(v) for k, v in settings.items()})
    log = folder / "server.log"
    with log.open("wb") as sink:
        process = subprocess.Popen(
            serve_command(port, workers),
            cwd=folder,  # outside the repository: the installed package serves
            env=environment,
            stdout=sink,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
        )
    return Service(f"http://127.0.0.1:{port}", process, log, workers)


@pytest.fixture(scope="session")
def _services(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Service]]:
    root = tmp_path_factory.mktemp("api")
    services = {
        "main": start_service(root / "main", workers=2, max_concurrent_plans=12),
        "bounded": start_service(
            root / "bounded", workers=1, max_concurrent_plans=2, kill_grace_s=0.25
        ),
    }
    try:
        yield services
    finally:
        for service in services.values():
            service.stop()


@pytest.fixture(scope="session")
def service(_services: dict[str, Service]) -> Service:
    _services["main"].wait_ready()
    return _services["main"]


@pytest.fixture(scope="session")
def bounded_service(_services: dict[str, Service]) -> Service:
    _services["bounded"].wait_ready()
    return _services["bounded"]


@pytest.fixture
def client(service: Service) -> Iterator[httpx.Client]:
    with service.client() as session:
        yield session


@pytest.fixture(scope="session")
def cluster(tmp_path_factory: pytest.TempPathFactory):
    """Redis, two Celery workers and an API over them (tests/api/cluster.py); skipped
    without redis-server (required when $CI is set)."""
    from tests.api.cluster import start_cluster
    from tests.system_programs import require_program

    require_program("redis-server")
    running = start_cluster(tmp_path_factory.mktemp("cluster"))
    try:
        yield running
    finally:
        running.stop()


@pytest.fixture(params=["embedded", "celery"])
def engine_client(request: pytest.FixtureRequest) -> Iterator[httpx.Client]:
    """A client of each engine in turn: the embedded pool, then Celery workers."""
    if request.param == "embedded":
        target = request.getfixturevalue("service")
    else:
        target = request.getfixturevalue("cluster").api
    with target.client() as session:
        yield session
