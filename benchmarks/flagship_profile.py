"""Where the flagship's time goes: push_box/paper_task on COMAN through `a2ml_tamp.solve`,
split into imports, PDDL reading, symbolic planning, decomposition (Opt1/Opt2), the QP, the
RRT, validation and the rest (grounding, world state, blending, the result).

    python benchmarks/flagship_profile.py [--repeats N]

How: the product's phase functions are wrapped by timers for the measured runs (the same
function object replaced wherever a module imported it), each timer keeping its *exclusive*
time (a phase called inside another — validation inside a QP solve — is taken out of its
caller), so the parts add up to the solve's wall time. Timers cost ~1 µs a call, against
calls of 1 ms and more: unlike cProfile, they do not inflate Python-heavy code. Imports are
timed apart, in fresh processes (`import a2ml_tamp.cli` less a bare interpreter). One warm-up
solve first (the planner worker starts, caches fill), then `repeats` solves; medians (min–max).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py

DOMAIN, PROBLEM, ROBOT = "push_box", "push_box/paper_task", "coman_right_arm"
TIMEOUT = 120.0


def _phases() -> dict[str, list[Callable[..., Any]]]:
    """Phase name → the product's functions (and methods) whose time it is."""
    from a2ml_tamp.backends.qp.solver import QpSolver
    from a2ml_tamp.backends.rrt.solver import RrtSolver
    from a2ml_tamp.decompose import decomposition
    from a2ml_tamp.pddl import domain, planner, problem
    from a2ml_tamp.scene import validate

    return {
        "PDDL reading": [domain.load_domain, problem.load_problem],
        "symbolic planning": [planner.PlannerWorker.plan],
        "decomposition": [decomposition.decompose],
        "QP": [QpSolver.solve],
        "RRT": [RrtSolver.solve],
        "validation": [validate.validate_trajectory],
    }


class _Clock:
    """Exclusive time per phase: a phase's time less that of the phases it calls."""

    def __init__(self) -> None:
        self.exclusive: dict[str, float] = {}
        self.calls: dict[str, int] = {}
        self._stack: list[list[float]] = []  # per open call: [start, time of nested phases]

    def wrap(self, phase: str, function: Callable[..., Any]) -> Callable[..., Any]:
        def timed(*args: Any, **kwargs: Any) -> Any:
            frame = [time.perf_counter(), 0.0]
            self._stack.append(frame)
            try:
                return function(*args, **kwargs)
            finally:
                self._stack.pop()
                spent = time.perf_counter() - frame[0]
                self.exclusive[phase] = self.exclusive.get(phase, 0.0) + spent - frame[1]
                self.calls[phase] = self.calls.get(phase, 0) + 1
                if self._stack:
                    self._stack[-1][1] += spent

        timed.__wrapped__ = function  # type: ignore[attr-defined]
        return timed


@contextmanager
def _timed_phases(clock: _Clock) -> Iterator[None]:
    """Every phase function replaced by its timed wrapper wherever it is bound: module
    attributes of a2ml_tamp's modules (`from x import f` copies) and class attributes."""
    replaced: list[tuple[object, str, object]] = []
    for phase, functions in _phases().items():
        for function in functions:
            timed = clock.wrap(phase, function)
            owner = getattr(function, "__qualname__", "").split(".")
            if len(owner) == 2:  # a method: replace it on its class
                cls = getattr(sys.modules[function.__module__], owner[0])
                replaced.append((cls, owner[1], function))
                setattr(cls, owner[1], timed)
                continue
            for name, module in list(sys.modules.items()):
                if not name.startswith("a2ml_tamp") or module is None:
                    continue
                for attribute, value in list(vars(module).items()):
                    if value is function:
                        replaced.append((module, attribute, function))
                        setattr(module, attribute, timed)
    try:
        yield
    finally:
        for owner, attribute, original in reversed(replaced):
            setattr(owner, attribute, original)


def import_seconds(repeats: int) -> harness.Timing:
    """`import a2ml_tamp.cli` in a fresh interpreter, less the interpreter's own start."""

    def start(code: str) -> float:
        began = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        return time.perf_counter() - began

    timings = harness.interleaved(
        {"bare": lambda _: start("pass"), "cli": lambda _: start("import a2ml_tamp.cli")},
        repeats,
    )
    return harness.Timing.of(
        c - b for c, b in zip(timings["cli"].samples, timings["bare"].samples, strict=True)
    )


def profile(repeats: int) -> tuple[dict[str, harness.Timing], dict[str, int], harness.Timing]:
    """(phase → exclusive seconds per solve, phase → calls per solve, solve wall time)."""
    from a2ml_tamp import solve

    solve(DOMAIN, PROBLEM, robot=ROBOT, timeout_s=TIMEOUT)  # warm-up: planner worker, caches
    samples: dict[str, list[float]] = {}
    walls, calls = [], {}
    for _ in range(repeats):
        clock = _Clock()
        with _timed_phases(clock):
            began = time.perf_counter()
            result = solve(DOMAIN, PROBLEM, robot=ROBOT, timeout_s=TIMEOUT)
            wall = time.perf_counter() - began
        if result.status != "solved":
            raise RuntimeError(f"the flagship ended {result.status}, not solved")
        walls.append(wall)
        for phase in _phases():
            samples.setdefault(phase, []).append(clock.exclusive.get(phase, 0.0))
        samples.setdefault("the rest", []).append(wall - sum(clock.exclusive.values()))
        calls = clock.calls
    return {p: harness.Timing.of(s) for p, s in samples.items()}, calls, harness.Timing.of(walls)


def run(quick: bool) -> harness.SuiteResult:
    repeats = 1 if quick else 5
    suite = harness.SuiteResult("profile", "Profile of the flagship (push_box/paper_task, COMAN)")
    imports = import_seconds(2 if quick else 5)
    phases, calls, wall = profile(repeats)
    suite.rows.append(harness.Row("flagship profile: imports (a2ml_tamp.cli)", imports))
    suite.rows.append(harness.Row("flagship profile: one solve in a warm process", wall))
    table = harness.Table(
        f"Exclusive time per phase of one solve (median over {repeats})",
        ("phase", "time", "share of the solve", "calls"),
    )
    for phase, timing in sorted(phases.items(), key=lambda item: -item[1].median):
        share = f"{100.0 * timing.median / wall.median:.0f} %"
        table.add(phase, timing, share, calls.get(phase, harness.NO_VALUE))
        suite.rows.append(harness.Row(f"flagship profile: {phase}", timing))
    suite.tables.append(table)
    suite.notes.append(
        "**Before and after the two hot-spot fixes** (the same profile, this machine, 5 warm "
        "solves, median): before, one solve took 2.39 s — decomposition 964 ms (40 %), PDDL "
        "reading 308 ms, symbolic planning 298 ms, QP 293 ms, validation 206 ms, RRT 145 ms, "
        "the rest 169 ms. Fix 1, decomposition: the axis–angle rotations of Opt1/Opt2 and of "
        "the RRT's sampling space by Rodrigues' formula in numpy (`a2ml_tamp.rotations`) "
        "instead of a scipy Rotation per call: 964 → 837 ms. Fix 2, PDDL reading and symbolic "
        "planning: a domain's parse tree kept and reused for each of its problems, in process "
        "and in the planner worker (`a2ml_tamp.pddl.parse_cache`): PDDL reading 308 → 84 ms, "
        "symbolic 298 → 174 ms. And outside the solve, the CLI's start: unified-planning's "
        "environment without ConfigSpace and scipy.stats (`a2ml_tamp.pddl.lazy_configspace`, "
        "1.7 → 0.44 s) and the likeness report's peak count in numpy instead of "
        "scipy.signal (−0.8 s): the flagship through the CLI 7.1 → 5.1 s wall."
    )
    suite.notes.append(
        "Phases are exclusive (validation inside a QP or RRT solve counts as validation; "
        "decomposition includes its IK and clearance queries). *The rest*: grounding, the "
        "world state, blending, the loop's bookkeeping and the result."
    )
    return suite


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=5)
    options = parser.parse_args()
    phases, calls, wall = profile(options.repeats)
    print(f"one solve: {wall}")
    for phase, timing in sorted(phases.items(), key=lambda item: -item[1].median):
        share = 100.0 * timing.median / wall.median
        print(f"{phase:<20} {timing!s:<28} {share:5.1f} %  calls {calls.get(phase, '—')}")
    print(f"imports (a2ml_tamp.cli): {import_seconds(5)}")


if __name__ == "__main__":
    main()
