"""SLOT (pending): where the flagship's time goes — imports, symbolic planning,
decomposition, QP, RRT, validation (cProfile of `a2ml_tamp.solve` on push_box/paper_task
plus the CLI's import time, `python -X importtime`), the top two hot spots fixed, before and
after reported. Fill `run` once the flagship solves (issue 10, item 3).
"""

from __future__ import annotations

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py

PARTS = ("imports", "symbolic", "decomposition", "QP", "RRT", "validation")


def run(quick: bool) -> harness.SuiteResult:
    return harness.pending_suite(
        "profile",
        "Profile of the flagship (push_box/paper_task)",
        [f"flagship profile: {part}" for part in PARTS],
        "the flagship task does not solve yet; the profile is taken on the finished task.",
    )


if __name__ == "__main__":
    print(harness.main_table(run(False).rows, harness.machine()))
