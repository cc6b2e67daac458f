"""A planning worker: a process of its own that runs `solve` for the service, one job at a time.

Started by the pool (pool.py) as `python -m a2ml_tamp.api.worker`, in a session of its own,
and talked to in JSON lines: jobs on stdin (`PlanJob.message`), answers on the original stdout
(fd 1 is pointed at stderr, so nothing a library prints can corrupt an answer); before its
answer, a job's progress events (`{"event": {...}}`, see `progress_events`). The Celery task
(celery_app.py) runs the same `run_job` in a Celery worker's process. It imports the
whole stack and plans a tiny task once before saying it is ready, so a request does not pay
the imports or the planner's start. The server stops it at a job's deadline (process_tree.py);
it never has to stop itself.

Answers: {"ok": true, "result": <plan result JSON>} or {"ok": false, "error": {"type":
"input" | "unknown_name" | "rejected" | "memory" | "internal", "message", "location", "kind",
"name", "valid"}}. A worker's address space is capped (`limit_memory`, RLIMIT_AS): a plan
that needs more fails with MemoryError, answered as a "memory" error. Shipped files are named
in errors relative to the shipped folders (`domains/push_box/domain.pddl`), never by their
place on the server.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import sys
import traceback
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import IO, Any

MEMORY_ENV = "A2ML_TAMP_WORKER_MEMORY_MB"
EventSink = Callable[[dict[str, Any]], None]

WARM_DOMAIN = """(define (domain warm) (:requirements :strips) (:predicates (at ?x) (link ?x ?y))
 (:action go :parameters (?a ?b) :precondition (and (at ?a) (link ?a ?b))
  :effect (and (at ?b) (not (at ?a)))))"""
WARM_PROBLEM = """(define (problem warm) (:domain warm) (:objects a b)
 (:init (at a) (link a b)) (:goal (at b)))"""


def _public(text: str) -> str:
    """`text` with the server's shipped folders written as `robots/`, `domains/`, `problems/`."""
    from a2ml_tamp.resources import shipped_dir

    for kind in ("domains", "problems", "robots"):
        text = text.replace(str(shipped_dir(kind)), kind)
    return text


def limit_memory(megabytes: int | None = None) -> int:
    """Cap this process's address space (RLIMIT_AS, inherited by what it starts) at
    `megabytes` MiB (default: $A2ML_TAMP_WORKER_MEMORY_MB; 0 or unset: no cap); the cap set."""
    if megabytes is None:
        megabytes = int(os.environ.get(MEMORY_ENV, "0") or 0)
    if megabytes > 0:
        cap = megabytes * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    return megabytes


def _memory_cap_mb() -> int:
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    return 0 if soft == resource.RLIM_INFINITY else soft // (1024 * 1024)


def _peak_mb() -> float:
    """The most address space this process has held [MiB] (VmPeak; 0 where unknown)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmPeak:"):
                return int(line.split()[1]) / 1024
    except (OSError, ValueError, IndexError):
        pass
    return 0.0


def reached_memory_cap(exc: BaseException) -> bool:
    """Whether `exc` came of the memory cap: a MemoryError, or any failure of native code
    (which reports a refused allocation as it likes) once the process came near the cap."""
    cap = _memory_cap_mb()
    if cap == 0:
        return isinstance(exc, MemoryError)
    return isinstance(exc, MemoryError) or _peak_mb() >= 0.9 * cap


def _error(exc: BaseException) -> dict[str, Any]:
    from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError

    if reached_memory_cap(exc):
        return {
            "type": "memory",
            "message": "the plan needed more memory than a planning worker may use here "
            f"({_memory_cap_mb()} MiB; the server's A2ML_TAMP_WORKER_MEMORY_MB): make the "
            "task smaller (fewer objects or action parameters to ground)",
        }

    if isinstance(exc, InputError):
        location = asdict(exc.location)
        location["source"] = _public(str(location["source"]))
        return {"type": "input", "message": _public(exc.message), "location": location}
    if isinstance(exc, UnknownNameError):
        return {
            "type": "unknown_name",
            "message": _public(str(exc)),
            "kind": exc.kind,
            "name": exc.name,
            "valid": list(exc.valid),
        }
    if isinstance(exc, A2mlError):
        return {"type": "rejected", "message": _public(str(exc))}
    traceback.print_exc(file=sys.stderr)  # for the server's log; the client sees no traceback
    return {"type": "internal", "message": type(exc).__name__}


def progress_events(sink: EventSink) -> Callable[[Any, Any], None]:
    """The facade's progress callback (the one the CLI's progress bar takes) as events:
    `action` for each refined action (with `ok`), and `replan` after one the geometry
    refuted (the loop then replans, or ends when it cannot)."""
    count = 0

    def progress(action: Any, result: Any) -> None:
        nonlocal count
        count += 1
        ok = bool(result.ok)
        sink(
            {
                "type": "action",
                "index": count,
                "action": str(action),
                "ok": ok,
                "action_type": result.decomposition.type.value,
                "duration_s": float(result.trajectory.duration),
            }
        )
        if not ok:
            sink(
                {
                    "type": "replan",
                    "failed_action": str(action),
                    "reason": f"{result.status}: {result.message}"[:500],
                }
            )

    return progress


def run_job(
    job: dict[str, Any],
    on_event: EventSink | None = None,
    passthrough: tuple[type[BaseException], ...] = (),
) -> dict[str, Any]:
    """Solve one job through the facade (the CLI's `solve`); the answer as data. Progress
    events go to `on_event` as they happen; exceptions of `passthrough` types are raised."""
    from a2ml_tamp.facade import solve
    from a2ml_tamp.outputs.result import result_to_json
    from a2ml_tamp.pddl import shipped_domain_file, shipped_problem_file

    try:
        domain_in, problem_in = job["domain"], job["problem"]
        # shipped names become the server's own files here; texts stay texts (they hold '(')
        domain: str | Path = (
            shipped_domain_file(domain_in["shipped"])
            if "shipped" in domain_in
            else domain_in["text"]
        )
        problem: str | Path = (
            shipped_problem_file(*problem_in["shipped"])
            if "shipped" in problem_in
            else problem_in["text"]
        )
        result = solve(
            domain,
            problem,
            scene=job["scene"],
            robot=job["robot"],
            planner=job["planner"],
            backend=job["backend"],
            timeout=float(job["timeout_s"]),
            seed=int(job["seed"]),
            progress=progress_events(on_event) if on_event is not None else None,
        )
        return {"ok": True, "result": result_to_json(result)}
    except passthrough:
        raise
    except (Exception, MemoryError, RecursionError) as exc:  # it answers; a bad job is no crash
        return {"ok": False, "error": _error(exc)}


def warm_up() -> None:
    """Import the whole stack and plan a tiny task, so that the first job pays neither."""
    from a2ml_tamp.arm import load_arm, robot_names

    for name in robot_names():
        load_arm(name)
    answer = run_job(
        {
            "domain": {"text": WARM_DOMAIN},
            "problem": {"text": WARM_PROBLEM},
            "scene": None,
            "robot": None,
            "planner": "pyperplan",
            "backend": "auto",
            "timeout_s": 60.0,
            "seed": 0,
        }
    )
    if not answer["ok"]:
        sys.stderr.write(f"a2ml-tamp worker: the warm-up plan failed: {answer['error']}\n")


def _write(stream: IO[str], message: dict[str, Any]) -> None:
    stream.write(json.dumps(message, allow_nan=False) + "\n")
    stream.flush()


def main() -> None:
    answers = os.fdopen(os.dup(1), "w", encoding="utf-8")
    os.dup2(2, 1)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the server stops its workers itself
    warm_up()
    limit_memory()  # after the warm-up: the stack's own imports are not a job's to pay for
    _write(answers, {"ready": True, "pid": os.getpid()})

    def event(data: dict[str, Any]) -> None:
        _write(answers, {"event": data})

    for line in sys.stdin:
        try:
            job = json.loads(line)
        except (ValueError, RecursionError) as exc:
            _write(answers, {"ok": False, "error": {"type": "internal", "message": str(exc)}})
            continue
        try:
            _write(answers, run_job(job, event))
        except (ValueError, MemoryError) as exc:  # a result JSON cannot hold (NaN): a bug
            _write(answers, {"ok": False, "error": _error(exc)})


if __name__ == "__main__":
    main()
