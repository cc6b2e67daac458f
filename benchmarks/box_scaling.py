"""SLOT (pending): time against the number of actions — a family of push_box problems with
1, 2, 4, 8, 16 boxes to push, solved end to end; plot the curve, fit a line (as
obstacle_scaling.py does: `obstacle_scaling.linear_fit`, `harness.FIGURES`) and say whether
it grows linearly. Fill `run` once the flagship solves (issue 10, item 2).
"""

from __future__ import annotations

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py

BOXES = (1, 2, 4, 8, 16)


def run(quick: bool) -> harness.SuiteResult:
    return harness.pending_suite(
        "boxes",
        "Scaling with the number of actions (1–16 boxes to push)",
        [f"push_box with {n} box{'es' if n > 1 else ''}, end to end" for n in BOXES],
        "needs the problem family and a flagship that solves (being finished elsewhere).",
    )


if __name__ == "__main__":
    print(harness.main_table(run(False).rows, harness.machine()))
