"""SLOT (pending): the replanning loop's cost per iteration — a task whose first plans fail
geometrically (e.g. the flagship, where pushing box A is obstructed by box B), timed per
iteration of the feedback loop (symbolic replan + grounding + the failed refinement), from
the TaskResult's replans and timings. Fill `run` once the flagship solves.
"""

from __future__ import annotations

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py


def run(quick: bool) -> harness.SuiteResult:
    return harness.pending_suite(
        "replanning",
        "The replanning loop: cost per iteration",
        ["replanning loop, per iteration (symbolic replan + failed refinement)"],
        "needs the flagship's obstruction to be found and replanned around (being finished).",
    )


if __name__ == "__main__":
    print(harness.main_table(run(False).rows, harness.machine()))
