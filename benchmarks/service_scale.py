"""The service at scale: throughput of plan jobs with 1 and 2 workers on both engines (the
embedded pool, Celery workers over Redis), the Celery path's overhead, and the flagship over
HTTP, warm, one client, with where its time goes.
Run: `python benchmarks/service_scale.py [--quick]` (or as the `service` suite of run.py).

- Throughput: a mixed workload of JOBS plan jobs (two symbolic-only tasks of different
  lengths and one motion task: a reach on COMAN) submitted at once with POST /jobs, then
  awaited; plans per minute = JOBS / (submission of the first → end of the last). Embedded:
  `a2ml-tamp serve --workers N`; Celery: `a2ml-tamp serve` over a redis-server and N
  `a2ml-tamp worker --concurrency 1`. Each setting is started afresh and warmed first.
- Overhead: the same request through POST /plan on each engine, one client, warm, repeats
  interleaved; the Celery path's overhead is the difference of the medians.
- Flagship: POST /plan of push_box/paper_task on the embedded engine; its wall time beside
  the plan result's own `timings` (what `solve` spent) and the answer's size.

The machine is shared (other work runs beside the benchmark): each figure says so, and the
ratios (measured side by side) are steadier than the absolute times.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import itertools
import os
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import httpx

START_TIMEOUT_S = 180.0
SHARED = "measured on a machine shared with other work"

CORRIDOR_DOMAIN = """(define (domain corridor) (:requirements :strips)
  (:predicates (at ?room) (door ?from ?to))
  (:action walk :parameters (?from ?to) :precondition (and (at ?from) (door ?from ?to))
    :effect (and (at ?to) (not (at ?from)))))"""
REACH_DOMAIN = """(define (domain reach) (:requirements :strips)
  (:predicates (at-rest) (reached))
  (:action reach-out :parameters ()
    ;; @gc {Pw^g(Pw=target.position)}
    :precondition (at-rest) :effect (and (reached) (not (at-rest)))))"""
REACH_PROBLEM = "(define (problem r) (:domain reach) (:init (at-rest)) (:goal (reached)))"
REACH_SCENE = {
    "frame": "shoulder",
    "named_poses": {"target": {"position": [0.22, -0.05, -0.18], "f": [1, 0, 0], "p": [0, 1, 0]}},
}
FLAGSHIP = {"domain": "push_box", "problem": "push_box/paper_task", "robot": "coman_right_arm"}


def corridor(rooms: int) -> dict[str, Any]:
    names = [f"r{i}" for i in range(rooms)]
    doors = " ".join(f"(door {a} {b})" for a, b in itertools.pairwise(names))
    problem = (
        f"(define (problem w{rooms}) (:domain corridor) (:objects {' '.join(names)}) "
        f"(:init (at r0) {doors}) (:goal (at {names[-1]})))"
    )
    return {"domain": CORRIDOR_DOMAIN, "problem": problem, "robot": "human_right_arm"}


MIXED = [
    corridor(3),
    corridor(8),
    {"domain": REACH_DOMAIN, "problem": REACH_PROBLEM, "scene": REACH_SCENE},
]


def cli() -> list[str]:
    script = Path(sys.executable).with_name("a2ml-tamp")
    return [str(script)] if script.is_file() else [sys.executable, "-m", "a2ml_tamp.cli"]


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Processes:
    """What a setting started, stopped together (each in a session of its own)."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.started: list[subprocess.Popen[bytes]] = []

    def start(self, name: str, command: list[str], **environment: str) -> None:
        log = (self.folder / f"{name}.log").open("wb")
        self.started.append(
            subprocess.Popen(
                command,
                cwd=self.folder,
                env={**os.environ, "PYTHONUNBUFFERED": "1", **environment},
                stdout=log,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                start_new_session=True,
            )
        )

    def stop(self) -> None:
        for process in reversed(self.started):
            with contextlib.suppress(ProcessLookupError):
                os.killpg(process.pid, signal.SIGTERM)
        for process in reversed(self.started):
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()


def _wait_health(url: str, workers: int, processes: Processes, celery: bool) -> None:
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        try:
            state = httpx.get(f"{url}/health", timeout=2).json()["workers"]
            if state["ready"] >= (1 if celery else workers):
                break
        except (httpx.HTTPError, ValueError, KeyError):
            pass
        time.sleep(0.2)
    else:
        raise RuntimeError(f"the service at {url} did not start")
    if celery:  # every worker's log says ready
        deadline = time.monotonic() + START_TIMEOUT_S
        while time.monotonic() < deadline:
            logs = [(processes.folder / f"w{i}.log").read_text(errors="replace")
                    for i in range(workers)]  # fmt: skip
            if all(" ready." in text for text in logs):
                return
            time.sleep(0.2)
        raise RuntimeError("the Celery workers did not start")


@contextlib.contextmanager
def service(engine: str, workers: int) -> Iterator[str]:
    """A running service of `engine` with `workers` planning processes; its URL."""
    folder = Path(tempfile.mkdtemp(prefix=f"a2ml-bench-{engine}{workers}-"))
    processes = Processes(folder)
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    environment: dict[str, str] = {}
    try:
        if engine == "celery":
            redis_port = free_port()
            redis = shutil.which("redis-server")
            if redis is None:
                raise RuntimeError(
                    "redis-server is not installed (apt-get install -y redis-server)"
                )
            processes.start(
                "redis",
                [redis, "--port", str(redis_port), "--bind", "127.0.0.1", "--dir", str(folder),
                 "--appendonly", "yes", "--save", ""],
            )  # fmt: skip
            environment["A2ML_TAMP_BROKER_URL"] = f"redis://127.0.0.1:{redis_port}/0"
            time.sleep(0.5)
            for i in range(workers):
                processes.start(f"w{i}", [*cli(), "worker", "--concurrency", "1",
                                          "--hostname", f"w{i}@bench"], **environment)  # fmt: skip
        processes.start(
            "api",
            [*cli(), "serve", "--port", str(port), "--workers", str(workers)],
            A2ML_TAMP_MAX_CONCURRENT_PLANS="64",
            **environment,
        )
        _wait_health(url, workers, processes, engine == "celery")
        yield url
    finally:
        processes.stop()
        shutil.rmtree(folder, ignore_errors=True)


def _wait_ended(client: httpx.Client, job_id: str) -> dict[str, Any]:
    """The job once ended, waited for on its event stream (no polling)."""
    with client.stream("GET", f"/jobs/{job_id}/events") as stream:
        for _ in stream.iter_lines():
            pass
    return client.get(f"/jobs/{job_id}").json()


def _throughput(url: str, jobs: int) -> tuple[float, int]:
    """(plans per minute, how many ended solved) of `jobs` mixed jobs submitted at once."""
    with httpx.Client(base_url=url, timeout=300) as client:
        for body in MIXED:  # warm: each task once
            client.post("/plan", json=body).raise_for_status()
        began = time.time()
        ids = [client.post("/jobs", json=MIXED[i % len(MIXED)]).json()["id"] for i in range(jobs)]
        ended = [_wait_ended(client, job_id) for job_id in ids]
    last = max(job["finished_at"] for job in ended)
    solved = sum(job["state"] == "done" and job["result"]["status"] == "solved" for job in ended)
    return 60.0 * jobs / (last - began), solved


def _post_plan(client: httpx.Client, body: dict[str, Any]) -> tuple[float, dict[str, Any]]:
    began = time.perf_counter()
    response = client.post("/plan", json=body)
    elapsed = time.perf_counter() - began
    response.raise_for_status()
    answer = response.json()
    answer["_bytes"] = len(response.content)
    return elapsed, answer


def _latencies(urls: dict[str, str], repeats: int) -> dict[str, Any]:
    """POST /plan on both engines at once, one request at a time, the engines alternating."""
    clients = {engine: httpx.Client(base_url=url, timeout=300) for engine, url in urls.items()}
    answers: dict[str, dict[str, Any]] = {}
    try:
        found: dict[str, Any] = {}
        for name, body, count in (("symbolic", corridor(3), repeats),
                                  ("flagship", FLAGSHIP, max(3, repeats // 2))):  # fmt: skip
            for client in clients.values():
                _post_plan(client, body)  # warm

            def one(engine: str, body: dict[str, Any] = body) -> float:
                elapsed, answers[engine] = _post_plan(clients[engine], body)
                return elapsed

            runs: dict[str, Callable[[int], float]] = {
                engine: functools.partial(lambda _, e: one(e), e=engine) for engine in clients
            }
            found[name] = harness.interleaved(runs, count)
        found["answer"] = answers["embedded"]
        return found
    finally:
        for client in clients.values():
            client.close()


def measure(quick: bool) -> dict[str, Any]:
    jobs = 24 if quick else 40
    repeats = 5 if quick else 9
    found: dict[str, Any] = {"jobs": jobs, "repeats": repeats, "throughput": {}}
    samples: dict[tuple[str, int], list[tuple[float, int]]] = {}
    order = [1, 2] if quick else [1, 2, 2, 1]  # ABBA: a slow phase of the machine hits both
    for workers in order:
        for engine in ("embedded", "celery"):
            with service(engine, workers) as url:
                harness.echo(f"  throughput: {engine}, {workers} worker(s)")
                samples.setdefault((engine, workers), []).append(_throughput(url, jobs))
    for key, runs in samples.items():
        rates = sorted(rate for rate, _ in runs)
        found["throughput"][key] = (statistics.median(rates), min(s for _, s in runs))
    harness.echo("  POST /plan: both engines side by side")
    with service("embedded", 1) as embedded, service("celery", 1) as celery:
        found["plan"] = _latencies({"embedded": embedded, "celery": celery}, repeats)
    return found


def run(quick: bool) -> harness.SuiteResult:
    found = measure(quick)
    suite = harness.SuiteResult("service", "The service at scale: engines, workers, overhead")
    cores = os.cpu_count()
    table = harness.Table(
        f"Throughput, {found['jobs']} mixed plan jobs at once (plans/min, the median of the "
        f"runs; {cores} cores, {SHARED})",
        ("engine", "1 worker", "2 workers", "2 / 1", "solved"),
    )
    for engine in ("embedded", "celery"):
        one, solved_one = found["throughput"][(engine, 1)]
        two, solved_two = found["throughput"][(engine, 2)]
        table.add(engine, f"{one:.0f}", f"{two:.0f}", f"{two / one:.2f}×",
                  f"{solved_one}, {solved_two} of {found['jobs']}")  # fmt: skip
        suite.rows.append(
            harness.Row(
                f"service throughput, {engine}: 2 workers over 1 (plans/min ratio)",
                None,
                note=f"{two / one:.2f}× ({one:.0f} → {two:.0f} plans/min)",
            )
        )
    suite.tables.append(table)
    latency = harness.Table(
        f"POST /plan, warm, 1 client, both engines up at once and alternating, median "
        f"(min–max) ({SHARED})",
        ("request", "embedded", "celery", "celery − embedded (medians)"),
    )
    symbolic = found["plan"]["symbolic"]
    flagship = found["plan"]["flagship"]
    for name, timings in (("symbolic corridor (3 rooms)", symbolic),
                          ("flagship push_box/paper_task", flagship)):  # fmt: skip
        gap = timings["celery"].median - timings["embedded"].median
        latency.add(name, str(timings["embedded"]), str(timings["celery"]),
                    harness.format_seconds(gap))  # fmt: skip
    suite.tables.append(latency)
    suite.rows.append(
        harness.Row(
            "Celery overhead over embedded, POST /plan (symbolic)",
            symbolic["celery"],
            symbolic["embedded"],
            "embedded",
        )
    )
    suite.rows.append(
        harness.Row(
            "flagship over HTTP, warm, 1 client (embedded)",
            flagship["embedded"],
            note="target ≤ 1.0 s",
        )
    )
    answer = found["plan"]["answer"]
    timings = answer.get("timings", {})
    wall = flagship["embedded"].median
    where = harness.Table(
        "Where the flagship's HTTP time goes (embedded, the last repeat's own timings)",
        ("part", "time"),
    )
    where.add("HTTP wall time (median)", harness.format_seconds(wall))
    where.add("solve: symbolic planning", harness.format_seconds(timings.get("symbolic_s", 0)))
    where.add("solve: geometric refinement", harness.format_seconds(timings.get("geometric_s", 0)))
    where.add("solve: total", harness.format_seconds(timings.get("total_s", 0)))
    where.add("service (load, result JSON, transfer)",
              harness.format_seconds(wall - timings.get("total_s", 0)))  # fmt: skip
    where.add("answer size", f"{answer.get('_bytes', 0) / 1e6:.2f} MB")
    suite.tables.append(where)
    suite.notes.append(
        f"All figures {SHARED}: other processes used the same {cores} cores while they were "
        "taken, so absolute times vary between runs; each pair was measured side by side."
    )
    return suite


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    suite = run(args.quick)
    for table in suite.tables:
        print(f"\n{table.title}")
        print(" | ".join(table.columns))
        for row in table.rows:
            print(" | ".join(str(c) for c in row))


if __name__ == "__main__":
    main()
