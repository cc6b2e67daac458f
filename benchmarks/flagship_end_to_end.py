"""A task end to end through the CLI (a fresh process each time: start-up included) and through
the HTTP service (one server, started once), parametrised by the task.
Run: `python benchmarks/flagship_end_to_end.py [--repeats R] [--task NAME...]`
(or as the `flagship` suite of run.py).

- CLI: `a2ml-tamp solve DOMAIN PROBLEM [--scene S] --out plan.json --quiet --timeout-s T` as a
  subprocess, wall time from spawn to exit (imports, planner worker, planning, the plan result
  written); the floor of any CLI call is `a2ml-tamp robots` (start-up and one listing).
- HTTP: `a2ml-tamp serve --host 127.0.0.1 --port P` once (its time until /health reports every
  planning worker ready is a row of its own), then `POST /plan` with httpx, wall time of the
  request. Shipped tasks go by name; the benchmark's own task as PDDL text and scene data.

CLI and HTTP repeats are interleaved. Each sample keeps its outcome (exit code, status): a task
that does not solve is timed all the same, and its row says so.
"""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import httpx
import yaml

TASKS_DIR = Path(__file__).resolve().parent / "tasks"
TIMEOUT_S = 120.0
FLAGSHIP_REPEATS = 3  # a flagship run takes tens of seconds: fewer repeats
SERVER_START_TIMEOUT_S = 120.0


@dataclass(frozen=True)
class Task:
    """A task as the CLI takes it: shipped names or files (scene None: the problem's own)."""

    label: str
    domain: str
    problem: str
    scene: Path | None = None
    flagship: bool = False

    def cli_arguments(self) -> list[str]:
        scene = ["--scene", str(self.scene)] if self.scene is not None else []
        return [self.domain, self.problem, *scene]

    def request_body(self) -> dict:  # type: ignore[type-arg]
        """POST /plan's body: names for shipped inputs, text and data for files."""

        def named_or_text(value: str) -> str:
            path = Path(value)
            return path.read_text(encoding="utf-8") if path.is_file() else value

        scene = None if self.scene is None else yaml.safe_load(self.scene.read_text())
        return {
            "domain": named_or_text(self.domain),
            "problem": named_or_text(self.problem),
            "scene": scene,
            "timeout_s": TIMEOUT_S,
        }


TASKS = {
    "lift_and_lower": Task(
        "lift_and_lower (benchmarks/tasks: 2 actions, QP)",
        str(TASKS_DIR / "lift_and_lower.domain.pddl"),
        str(TASKS_DIR / "lift_and_lower.pddl"),
        TASKS_DIR / "lift_and_lower.scene.yaml",
    ),
    "push_box": Task(
        "push_box/paper_task (the flagship, sec. 6.4)",
        "push_box",
        "push_box/paper_task",
        flagship=True,
    ),
}


def cli() -> list[str]:
    """The installed console script beside this interpreter (else the CLI module)."""
    script = Path(sys.executable).with_name("a2ml-tamp")
    if script.is_file():
        return [str(script)]
    return [sys.executable, "-c", "import sys; from a2ml_tamp.cli import main; sys.exit(main())"]


def run_cli(arguments: list[str], folder: Path) -> tuple[float, int]:
    """(wall time [s], exit code) of one CLI call, run from `folder`; a failure's last line of
    stderr is echoed."""
    began = time.perf_counter()
    completed = subprocess.run(
        [*cli(), *arguments],
        cwd=folder,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        timeout=TIMEOUT_S + 60,
        check=False,
    )
    seconds = time.perf_counter() - began
    if completed.returncode not in (0, 1):
        lines = completed.stderr.decode("utf-8", "replace").strip().splitlines()
        harness.echo(f"  exit {completed.returncode}: {lines[-1] if lines else ''}")
    return seconds, completed.returncode


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Server:
    """`a2ml-tamp serve` on 127.0.0.1 at a free port, for the duration of a `with`."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.process: subprocess.Popen[bytes] | None = None
        self.ready_after_s = 0.0

    def __enter__(self) -> Server:
        log = (self.folder / "server.log").open("wb")
        began = time.perf_counter()
        self.process = subprocess.Popen(
            [*cli(), "serve", "--host", "127.0.0.1", "--port", str(self.port)],
            cwd=self.folder,
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        deadline = began + SERVER_START_TIMEOUT_S
        while time.perf_counter() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the server ended with exit code {self.process.returncode}")
            try:
                workers = httpx.get(f"{self.url}/health", timeout=2.0).json()["workers"]
                if workers["ready"] == workers["size"]:
                    self.ready_after_s = time.perf_counter() - began
                    return self
            except (httpx.HTTPError, ValueError, KeyError):
                pass
            time.sleep(0.05)
        self.__exit__(None, None, None)
        raise RuntimeError(f"the server was not ready within {SERVER_START_TIMEOUT_S:g} s")

    def __exit__(self, *_: object) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()

    def plan(self, body: dict) -> tuple[float, str]:  # type: ignore[type-arg]
        """(wall time [s], the result's status or the HTTP error) of one POST /plan."""
        began = time.perf_counter()
        response = httpx.post(f"{self.url}/plan", json=body, timeout=TIMEOUT_S + 60)
        seconds = time.perf_counter() - began
        if response.status_code != 200:
            return seconds, f"HTTP {response.status_code}"
        return seconds, str(response.json().get("status"))


def _outcomes(values: list) -> str:  # type: ignore[type-arg]
    return ", ".join(f"{values.count(v)}× {v}" for v in sorted(set(values), key=str))


def run(
    quick: bool, repeats: int | None = None, tasks: list[str] | None = None
) -> harness.SuiteResult:
    repeats = repeats or (1 if quick else 5)
    chosen = [TASKS[name] for name in (tasks or (["lift_and_lower"] if quick else list(TASKS)))]
    suite = harness.SuiteResult("flagship", "End to end: the CLI (start-up included) and HTTP")
    table = harness.Table(
        f"Wall time, median (min–max) over {repeats} repeats ({FLAGSHIP_REPEATS} for the "
        "flagship), CLI and HTTP interleaved",
        ("task", "via", "time", "outcomes"),
    )
    with tempfile.TemporaryDirectory(prefix="a2ml-bench-") as scratch:
        folder = Path(scratch)
        floor = harness.interleaved(
            {"robots": lambda _: run_cli(["robots"], folder)[0]}, max(repeats, 3)
        )["robots"]
        suite.rows.append(harness.Row("CLI start-up floor: `a2ml-tamp robots`", floor))
        table.add("—", "CLI `a2ml-tamp robots`", floor, "start-up and one listing")
        with Server(folder) as server:
            started = harness.Timing.of([server.ready_after_s])
            suite.rows.append(harness.Row("HTTP: `a2ml-tamp serve` until ready (once)", started))
            table.add("—", "HTTP server start until /health ready", started, "once")
            for task in chosen:
                outcomes: dict[str, list] = {"CLI": [], "HTTP": []}  # type: ignore[type-arg]

                def by_cli(_: int, task: Task = task, outcomes: dict = outcomes) -> float:  # type: ignore[type-arg]
                    options = [
                        "--out",
                        str(folder / "plan.json"),
                        "--quiet",
                        "--timeout-s",
                        f"{TIMEOUT_S:g}",
                    ]
                    seconds, code = run_cli(["solve", *task.cli_arguments(), *options], folder)
                    outcomes["CLI"].append(f"exit {code}")
                    return seconds

                def by_http(_: int, task: Task = task, outcomes: dict = outcomes) -> float:  # type: ignore[type-arg]
                    seconds, status = server.plan(task.request_body())
                    outcomes["HTTP"].append(status)
                    return seconds

                count = min(repeats, FLAGSHIP_REPEATS) if task.flagship else repeats
                harness.echo(f"  {task.label}: {count} × (CLI, HTTP)")
                timings = harness.interleaved({"CLI": by_cli, "HTTP": by_http}, count)
                solved = (
                    outcomes["CLI"].count("exit 0") == count
                    and outcomes["HTTP"].count("solved") == count
                )
                for via, figure in (("CLI", "via CLI, incl. start-up"), ("HTTP", "via HTTP")):
                    table.add(task.label, via, timings[via], _outcomes(outcomes[via]))
                    label = f"end to end {figure}: {task.label}"
                    if task.flagship and not solved:
                        suite.rows.append(
                            harness.Row(
                                label,
                                None,
                                pending=True,
                                note=f"does not solve yet: {timings[via]}, "
                                f"{_outcomes(outcomes[via])}",
                            )
                        )
                    else:
                        suite.rows.append(
                            harness.Row(label, timings[via], note=_outcomes(outcomes[via]))
                        )
    suite.tables.append(table)
    suite.notes.append(
        "No peer: these are the product's own faces. CLI figures include the interpreter, the "
        "imports, the planner worker's start (overlapping the loading) and writing the plan "
        "result; the HTTP server pays its start-up once, its planning workers stay warm. A "
        "flagship row is pending while the flagship task does not solve (the table shows what "
        "was measured and the outcomes: exit 1 / geometric_failure is a plan that failed)."
    )
    return suite


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--task", nargs="+", choices=sorted(TASKS), default=sorted(TASKS))
    options = parser.parse_args()
    suite = run(False, options.repeats, options.task)
    for table in suite.tables:
        print(harness.markdown_table(table.columns, table.rows))


if __name__ == "__main__":
    main()
