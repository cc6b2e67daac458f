"""The cost of one iteration of the feedback loop (symbolic plan, grounding and refinement of
its actions until one fails geometrically), on the shipped tasks whose first plan fails:
push_box/paper_task (pushing A runs into B), shelf_pick_place/swap (the high shelf out of
reach) and wave_and_point/two_visitors (the stairs hidden), COMAN, pyperplan.

    python benchmarks/replanning_loop.py [--repeats R]   (or the `replanning` suite of run.py)

How: the loop's symbolic planning call (`a2ml_tamp.tamp.loop.plan`) is wrapped by a timer
for the measured runs; iteration k runs from the start of the k-th symbolic call to the start
of the next one (the last to the end of the solve), and its refinement time is the span less
its symbolic call. The first iteration of each task is the one that fails and is fed back;
the last is the plan that solves. One warm-up solve per task first; medians (min–max).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py

TASKS = (
    ("push_box", "push_box/paper_task"),
    ("shelf_pick_place", "shelf_pick_place/swap"),
    ("wave_and_point", "wave_and_point/two_visitors"),
)
ROBOT = "coman_right_arm"
TIMEOUT = 120.0


@contextmanager
def _timed_symbolic(calls: list[tuple[float, float]]) -> Iterator[None]:
    """The loop's `plan` replaced by one that appends (start, end) of each call."""
    from a2ml_tamp.tamp import loop

    original = loop.plan

    def timed(*args: Any, **kwargs: Any) -> Any:
        began = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            calls.append((began, time.perf_counter()))

    loop.plan = timed
    try:
        yield
    finally:
        loop.plan = original


def iterations(domain: str, problem: str) -> tuple[list[tuple[float, float]], Any]:
    """[(symbolic s, refinement s)] per iteration of one solve, and its TaskResult."""
    from a2ml_tamp import solve

    calls: list[tuple[float, float]] = []
    with _timed_symbolic(calls):
        result = solve(domain, problem, robot=ROBOT, timeout_s=TIMEOUT)
        ended = time.perf_counter()
    if result.status != "solved" or not result.replans:
        raise RuntimeError(f"{problem}: {result.status} after {len(result.replans)} replans")
    spans = []
    for index, (began, symbolic_end) in enumerate(calls):
        until = calls[index + 1][0] if index + 1 < len(calls) else ended
        spans.append((symbolic_end - began, until - symbolic_end))
    return spans, result


def measure(repeats: int) -> dict[str, dict[str, Any]]:
    """Per task: timings of the failed and the final iteration, and what the loop did."""
    for domain, problem in TASKS:
        iterations(domain, problem)  # warm-up: planner worker, parse trees
    samples: dict[str, dict[str, list[float]]] = {}
    facts: dict[str, dict[str, Any]] = {}

    def one(domain: str, problem: str) -> Callable[[int], float]:
        def sample(_: int) -> float:
            began = time.perf_counter()
            spans, result = iterations(domain, problem)
            wall = time.perf_counter() - began
            store = samples.setdefault(problem, {})
            (first_symbolic, first_refine), (last_symbolic, last_refine) = spans[0], spans[-1]
            for key, value in (
                ("failed symbolic", first_symbolic),
                ("failed refinement", first_refine),
                ("failed iteration", first_symbolic + first_refine),
                ("final symbolic", last_symbolic),
                ("final refinement", last_refine),
            ):
                store.setdefault(key, []).append(value)
            failed_plan = result.plans[0]
            failed_at = next(
                (i for i, a in enumerate(failed_plan) if a == result.replans[0].failed_action),
                len(failed_plan) - 1,
            )
            facts[problem] = {
                "iterations": len(spans),
                "failed": result.replans[0].failed_action,
                "refined before": failed_at + 1,
                "final actions": len(result.steps),
                "facts": ", ".join(result.replans[0].facts_added) or harness.NO_VALUE,
            }
            return wall

        return sample

    walls = harness.interleaved({problem: one(d, problem) for d, problem in TASKS}, repeats)
    return {
        problem: {
            "wall": walls[problem],
            **{key: harness.Timing.of(values) for key, values in samples[problem].items()},
            **facts[problem],
        }
        for _, problem in TASKS
    }


def run(quick: bool, repeats: int | None = None) -> harness.SuiteResult:
    repeats = repeats or (1 if quick else 5)
    results = measure(repeats)
    suite = harness.SuiteResult("replanning", "The replanning loop: cost per iteration")
    table = harness.Table(
        f"Per task (COMAN, pyperplan), median (min–max) over {repeats} repeats",
        (
            "task",
            "iterations",
            "failed iteration: symbolic",
            "refinement (actions, the failing one included)",
            "facts fed back",
            "final iteration: symbolic",
            "refinement (actions)",
            "whole solve",
        ),
    )
    for problem, r in results.items():
        table.add(
            problem,
            r["iterations"],
            r["failed symbolic"],
            f"{r['failed refinement']} ({r['refined before']}, {r['failed']})",
            r["facts"],
            r["final symbolic"],
            f"{r['final refinement']} ({r['final actions']})",
            r["wall"],
        )
        suite.rows.append(
            harness.Row(
                f"replanning loop: the failed iteration of {problem}",
                r["failed iteration"],
                note=f"{100 * r['failed iteration'].median / r['wall'].median:.0f} % of the solve",
            )
        )
    suite.tables.append(table)
    suite.notes.append(
        "An iteration costs one symbolic plan (pyperplan in the warm planner worker, tens of "
        "milliseconds) and the refinement of the plan's actions up to the one that fails; the "
        "refinements of the prefix are kept by the loop (`refined`), so a replan that starts "
        "with the same actions from the same world does not solve them again: a later "
        "iteration pays for its new actions only (the final column's refinement)."
    )
    return suite


def main() -> None:
    harness.script_main(run, __doc__, "--repeats", 5)


if __name__ == "__main__":
    main()
