"""`a2ml-tamp batch`: many problems planned in parallel, on this machine or on the cluster.

    a2ml-tamp batch push_box/paper_task push_box/easy --robot coman_right_arm --out results/
    a2ml-tamp batch problems/*.pddl --domain domain.pddl --out results/ --workers 4
    a2ml-tamp batch ... --broker redis://queue:6379/0      # on the Celery workers

Each problem becomes a PlanJob (a shipped 'domain/name', or a problem file with the domain
file beside it or given by --domain, and its scene file if one is beside it) and runs as the
service runs it: locally in a pool of N processes (concurrent.futures) running the workers'
`run_job`, or as jobs of the Celery engine. One plan result file each (`<domain>__<name>.json`
in --out), a progress bar, and a summary table (status, time, replans). A result file that
exists and reads as a plan result is not planned again, so an interrupted batch resumes.
"""

from __future__ import annotations

import asyncio
import json
import os
import sys
import time
from collections.abc import Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from a2ml_tamp.api.inputs import PlanJob, plan_job
from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, checked_timeout_s
from a2ml_tamp.errors import A2mlError, InputError, Location

EXIT_OK = 0
EXIT_SOME_UNSOLVED = 1
EXIT_BAD_INPUT = 2


@dataclass(frozen=True)
class BatchItem:
    """One problem of a batch: its job and its result file."""

    label: str
    job: PlanJob
    out: Path


@dataclass(frozen=True)
class Outcome:
    """How one problem ended: a plan status, `failed` (with the error) or `skipped`."""

    label: str
    status: str
    seconds: float
    replans: int
    message: str = ""


def _file_job(problem: Path, domain: Path | None, **options: Any) -> tuple[str, PlanJob]:
    from a2ml_tamp.facade import resolve_scene

    if not problem.is_file():
        raise InputError("file not found", Location(str(problem)))
    domain = domain or next(
        (p for p in (problem.parent / "domain.pddl", problem.parent.parent / "domain.pddl")
         if p.is_file()),
        None,
    )  # fmt: skip
    if domain is None:
        raise InputError(
            "no domain.pddl beside the problem or one folder up; give it with --domain",
            Location(str(problem)),
        )
    scene = resolve_scene(None, problem).to_data()
    job = plan_job(
        domain=domain.read_text(encoding="utf-8"),
        problem=problem.read_text(encoding="utf-8"),
        scene=scene or None,
        **options,
    )
    return f"{domain.parent.name}__{problem.stem}", job


def batch_items(
    problems: Sequence[str], out: Path, domain: str | None, **options: Any
) -> list[BatchItem]:
    """The batch's problems as jobs (a shipped 'domain/name' or a problem file)."""
    items: list[BatchItem] = []
    seen: set[str] = set()
    for problem in problems:
        if "/" in problem and not Path(problem).exists() and problem.count("/") == 1:
            owner, name = problem.split("/")
            job = plan_job(domain=owner, problem=problem, scene=None, **options)
            label = f"{owner}__{name}"
        else:
            label, job = _file_job(Path(problem), Path(domain) if domain else None, **options)
        if label in seen:
            continue
        seen.add(label)
        items.append(BatchItem(label, job, out / f"{label}.json"))
    return items


def finished(path: Path) -> dict[str, Any] | None:
    """The plan result in `path` if it holds one (a batch that ran before)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) and "status" in data else None


def _outcome(item: BatchItem, answer: dict[str, Any], seconds: float) -> Outcome:
    if answer.get("ok"):
        result = answer["result"]
        _write(item.out, result)
        return Outcome(
            label=item.label,
            status=result["status"],
            seconds=seconds,
            replans=len(result.get("replans", ())),
            message=result.get("message", ""),
        )
    error = answer.get("error") or {}
    message = str(error.get("message", error))
    return Outcome(label=item.label, status="failed", seconds=seconds, replans=0, message=message)


def _write(path: Path, result: dict[str, Any]) -> None:
    partial = path.with_suffix(".json.partial")
    partial.write_text(json.dumps(result, allow_nan=False), encoding="utf-8")
    partial.replace(path)  # a file that exists is complete


def _solve_one(message: dict[str, Any]) -> tuple[dict[str, Any], float]:
    from a2ml_tamp.api.worker import run_job

    started = time.perf_counter()
    answer = run_job(message)
    return answer, time.perf_counter() - started


def run_local(items: Sequence[BatchItem], workers: int) -> Iterator[Outcome]:
    """Plan `items` in `workers` processes; outcomes as they end."""
    if not items:
        return
    with ProcessPoolExecutor(max_workers=min(workers, len(items))) as pool:
        running: dict[Future[tuple[dict[str, Any], float]], BatchItem] = {
            pool.submit(_solve_one, item.job.message(item.job.timeout_s)): item for item in items
        }
        while running:
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in done:
                item = running.pop(future)
                try:
                    answer, seconds = future.result()
                except Exception as error:  # a process that died (memory, a crash)
                    message = f"the process ended: {error}"
                    yield Outcome(
                        label=item.label, status="failed", seconds=0.0, replans=0, message=message
                    )
                    continue
                yield _outcome(item, answer, seconds)


def run_cluster(items: Sequence[BatchItem], broker: str) -> Iterator[Outcome]:
    """Plan `items` as jobs on the Celery workers behind `broker`; outcomes as they end."""
    from a2ml_tamp.api.engine_celery import CeleryEngine
    from a2ml_tamp.api.settings import get_settings

    settings = get_settings().model_copy(update={"broker_url": broker})
    outcomes: list[Outcome] = []

    async def everything() -> None:
        engine = CeleryEngine(settings)
        try:
            ids = {}
            for item in items:
                record, _ = await engine.submit(item.job)
                ids[record.id] = item
            for job_id, item in ids.items():
                record = await engine.wait(job_id, 1e9)
                seconds = (record.finished_at or time.time()) - (
                    record.started_at or record.created_at
                )
                if record.result is not None:
                    answer: dict[str, Any] = {"ok": True, "result": record.result}
                else:
                    answer = {"ok": False, "error": record.error}
                outcomes.append(_outcome(item, answer, seconds))
        finally:
            await engine.close()

    # jobs end in any order; the progress bar advances in submission order (simple, honest)
    asyncio.run(everything())
    yield from outcomes


def _summary(outcomes: Sequence[Outcome], out: Any) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table(title="a2ml-tamp batch")
    for column in ("problem", "status", "time [s]", "replans", "note"):
        table.add_column(column)
    for o in sorted(outcomes, key=lambda o: o.label):
        colour = {"solved": "green", "skipped": "cyan"}.get(o.status, "red")
        table.add_row(
            o.label, f"[{colour}]{o.status}[/]", f"{o.seconds:.2f}", str(o.replans), o.message[:60]
        )
    Console(file=out, width=120).print(table)


def run_batch(
    problems: Sequence[str],
    *,
    out: str,
    robot: str | None,
    domain: str | None = None,
    workers: int | None = None,
    broker: str | None = None,
    planner: str = "pyperplan",
    backend: str = "auto",
    timeout_s: float = DEFAULT_TIMEOUT_S,
    seed: int = 0,
    stream: Any = None,
) -> int:
    """`a2ml-tamp batch` (module docstring); the exit code: 0 every problem solved, 1 some
    not (their status is in the table), 2 bad input."""
    stream = stream or sys.stdout
    if workers is not None and broker is not None:
        raise A2mlError("give --workers (this machine) or --broker (the cluster), not both")
    timeout_s = checked_timeout_s(timeout_s, "--timeout-s")
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    options = {
        "robot": robot,
        "planner": planner,
        "backend": backend,
        "timeout_s": timeout_s,
        "seed": seed,
        "default_timeout_s": timeout_s,
        "max_timeout_s": float("inf"),
        "max_scene_bodies": 1_000_000,
        "max_json_depth": 256,
    }
    outcomes, todo = _skip_finished(batch_items(problems, folder, domain, **options))
    runner = (
        run_cluster(todo, broker)
        if broker is not None
        else run_local(todo, workers or max(1, os.cpu_count() or 1))
    )
    outcomes += _with_progress_bar(runner, len(todo))
    _summary(outcomes, stream)
    planned = [o for o in outcomes if o.status != "skipped"]
    skipped = len(outcomes) - len(planned)
    stream.write(f"{len(planned)} planned, {skipped} skipped (finished before), in {folder}\n")
    solved = all(o.status == "solved" or (o.status == "skipped" and o.message == "solved")
                 for o in outcomes)  # fmt: skip
    return EXIT_OK if solved else EXIT_SOME_UNSOLVED


def _skip_finished(items: Sequence[BatchItem]) -> tuple[list[Outcome], list[BatchItem]]:
    """The `skipped` outcomes of the items whose result file is already finished, and the
    items left to plan."""
    outcomes: list[Outcome] = []
    todo = []
    for item in items:
        known = finished(item.out)
        if known is None:
            todo.append(item)
        else:
            replans = len(known.get("replans", ()))
            total = float(known.get("timings", {}).get("total_s", 0.0))
            outcomes.append(
                Outcome(
                    label=item.label,
                    status="skipped",
                    seconds=total,
                    replans=replans,
                    message=known["status"],
                )
            )
    return outcomes, todo


def _with_progress_bar(runner: Iterable[Outcome], total: int) -> list[Outcome]:
    """The runner's outcomes as they come, a progress bar on a terminal's stderr."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    outcomes: list[Outcome] = []
    with Progress(
        "[progress.description]{task.description}",
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        transient=False,
        disable=not sys.stderr.isatty(),
    ) as bar:
        task = bar.add_task("planning", total=total)
        for outcome in runner:
            outcomes.append(outcome)
            bar.advance(task)
    return outcomes
