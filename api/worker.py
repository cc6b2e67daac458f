"""A planning worker: a process of its own that runs `solve` for the service, one job at a time.

Started by the pool (pool.py) as `python -m a2ml_tamp.api.worker`, in a session of its own,
and talked to in JSON lines: jobs on stdin (`PlanJob.message`), answers on the original stdout
(fd 1 is pointed at stderr, so nothing a library prints can corrupt an answer). It imports the
whole stack and plans a tiny task once before saying it is ready, so a request does not pay
the imports or the planner's start. The server stops it at a job's deadline (process_tree.py);
it never has to stop itself.

Answers: {"ok": true, "result": <plan result JSON>} or {"ok": false, "error": {"type":
"input" | "unknown_name" | "rejected" | "internal", "message", "location", "kind", "name",
"valid"}}. Shipped files are named in errors relative to the shipped folders
(`domains/push_box/domain.pddl`), never by their place on the server.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import traceback
from dataclasses import asdict
from pathlib import Path
from typing import IO, Any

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


def _error(exc: BaseException) -> dict[str, Any]:
    from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError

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


def run_job(job: dict[str, Any]) -> dict[str, Any]:
    """Solve one job through the facade (the CLI's `solve`); the answer as data."""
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
        )
        return {"ok": True, "result": result_to_json(result)}
    except Exception as exc:  # a worker answers; it does not die of a bad job
        return {"ok": False, "error": _error(exc)}


def _warm_up() -> None:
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
    _warm_up()
    _write(answers, {"ready": True, "pid": os.getpid()})
    for line in sys.stdin:
        try:
            job = json.loads(line)
        except json.JSONDecodeError as exc:
            _write(answers, {"ok": False, "error": {"type": "internal", "message": str(exc)}})
            continue
        try:
            _write(answers, run_job(job))
        except ValueError as exc:  # a result JSON cannot hold (NaN): a bug, reported as one
            _write(answers, {"ok": False, "error": _error(exc)})


if __name__ == "__main__":
    main()
