"""Real processes for the Celery engine's tests: a redis-server on a free 127.0.0.1 port
(append-only, fsync always, in a folder of its own), `a2ml-tamp worker` processes (each in a
session of its own, so that kill -9 of its group is a machine that vanished), and API servers
(`a2ml-tamp serve` with A2ML_TAMP_BROKER_URL), started from folders outside the repository.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
import redis

from a2ml_tamp.api.process_tree import kill_tree
from tests.api.conftest import Service, free_port, start_service
from tests.system_programs import require_program

WORKER_START_S = 120.0
# short enough for a test to see a vanished worker's job handed on; longer than any job here
VISIBILITY_TIMEOUT_S = 8.0


def cli() -> list[str]:
    script = Path(sys.executable).with_name("a2ml-tamp")
    if script.is_file():
        return [str(script)]
    return [sys.executable, "-c", "import sys; from a2ml_tamp.cli import main; sys.exit(main())"]


@dataclass
class RedisServer:
    """redis-server with append-only persistence in `folder`."""

    folder: Path
    port: int
    process: subprocess.Popen[bytes] | None = None

    @property
    def url(self) -> str:
        return f"redis://127.0.0.1:{self.port}/0"

    def start(self) -> None:
        binary = require_program("redis-server")
        self.folder.mkdir(parents=True, exist_ok=True)
        log = (self.folder / "redis.log").open("ab")
        self.process = subprocess.Popen(
            [binary, "--port", str(self.port), "--bind", "127.0.0.1", "--dir", str(self.folder),
             "--appendonly", "yes", "--appendfsync", "always", "--save", "",
             "--protected-mode", "yes"],
            stdout=log,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
        )  # fmt: skip
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline:
            try:
                if redis.Redis(port=self.port, socket_timeout=1).ping():
                    return
            except redis.RedisError:
                time.sleep(0.1)
        pytest.fail("redis-server did not start")

    def stop(self) -> None:
        """A clean shutdown (SIGTERM: redis-server flushes its append-only file)."""
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            self.process.wait(timeout=20)

    def restart(self) -> None:
        self.stop()
        self.start()

    def client(self) -> redis.Redis:
        return redis.Redis(port=self.port)


@dataclass
class Worker:
    """One `a2ml-tamp worker` (one planning process) and its log."""

    name: str
    process: subprocess.Popen[bytes]
    log: Path

    def wait_ready(self, timeout_s: float = WORKER_START_S) -> None:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                pytest.fail(f"worker {self.name} ended:\n{self.log_tail()}")
            text = self.log.read_text(errors="replace")
            if f"{self.name} ready." in text:
                return
            time.sleep(0.2)
        pytest.fail(f"worker {self.name} was not ready in {timeout_s:g} s:\n{self.log_tail()}")

    def log_tail(self, characters: int = 3000) -> str:
        return self.log.read_text(errors="replace")[-characters:]

    def kill9(self) -> None:
        """kill -9 the worker and every process it started: the machine vanished."""
        if self.process.poll() is None:
            kill_tree(self.process.pid)
            self.process.wait(timeout=20)

    def stop(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGTERM)  # Celery's warm shutdown
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.kill9()


def start_worker(folder: Path, broker: str, name: str, **settings: object) -> Worker:
    folder.mkdir(parents=True, exist_ok=True)
    environment = {**os.environ, "PYTHONUNBUFFERED": "1", "A2ML_TAMP_BROKER_URL": broker}
    environment["A2ML_TAMP_VISIBILITY_TIMEOUT_S"] = str(VISIBILITY_TIMEOUT_S)
    environment.update({f"A2ML_TAMP_{k.upper()}": str(v) for k, v in settings.items()})
    log = folder / f"{name}.log"
    with log.open("ab") as sink:
        process = subprocess.Popen(
            [*cli(), "worker", "--concurrency", "1", "--hostname", name],
            cwd=folder,
            env=environment,
            stdout=sink,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            start_new_session=True,
        )
    return Worker(name, process, log)


def start_api(folder: Path, broker: str, **settings: object) -> Service:
    return start_service(
        folder, workers=1, broker_url=broker, visibility_timeout_s=VISIBILITY_TIMEOUT_S, **settings
    )


@dataclass
class Cluster:
    """Redis, two workers and an API over them."""

    root: Path
    redis: RedisServer
    workers: dict[str, Worker]
    api: Service

    def worker(self, name: str) -> Worker:
        return self.workers[name]

    def start_worker(self, name: str) -> Worker:
        worker = start_worker(self.root / "workers", self.redis.url, name)
        self.workers[name] = worker
        return worker

    def restart_api(self) -> Service:
        self.api.stop()
        self.api = start_api(self.root / f"api-{time.monotonic_ns()}", self.redis.url)
        self.api.wait_ready()
        return self.api

    def stop(self) -> None:
        self.api.stop()
        for worker in self.workers.values():
            worker.stop()
        self.redis.stop()


def start_cluster(root: Path) -> Cluster:
    server = RedisServer(root / "redis", free_port())
    server.start()
    workers = {name: start_worker(root / "workers", server.url, name) for name in ("w1", "w2")}
    api = start_api(root / "api", server.url)
    cluster = Cluster(root, server, workers, api)
    for worker in workers.values():
        worker.wait_ready()
    api.wait_ready()
    return cluster
