"""A reached QP segment whose variables progress unevenly, rebuilt as the A²ML path through
its own path.

The QP follows eq. 9's references, but where a joint limit, a collision damper or the hold
of another variable takes hold mid-way, the realised motion brakes and surges: a goal
variable or the wrist has several speed peaks where eq. 9 gives each one bell. Re-timing the
path alone cannot mend a variable that goes out and comes back along it (the retreats of
the shelf problems: the wrist's orientation swings while the hand backs off). The QP's path
is collision-free and within the limits, so it is a corridor like a sampling planner's found
path: the RRT's A²ML path through it (`RrtSolver.through_path`: the wrist follows it, every
other goal variable moves straight in step with the wrist, in movements rest to rest through
via states of the path where one movement does not pass; each movement one bell per goal
variable by construction, checked at the path's knots) replaces the motion, from the same
start to the same end, when it validates, takes at most twice as long, its joints travel
at most 1.4 times as far as the QP's (the RRT's `CORRIDOR_SLOWDOWN`, `VIA_DETOUR`), and
counted on its samples by the likeness rule (per movement) no variable has more peaks than
before and the peaks beyond one per variable are fewer."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import (
    CorridorRebuilder,
    SegmentResult,
    SegmentSolver,
    SegmentStatus,
)
from a2ml_tamp.execution.soft_paths import tracked_symbols
from a2ml_tamp.language import Segment
from a2ml_tamp.motion.kinematic_series import kinematic_series
from a2ml_tamp.motion.movements import most_peaks
from a2ml_tamp.scene import CollisionWorld
from a2ml_tamp.trajectory import JointTrajectory

MIN_SAMPLES = 4
"""The fewest samples of a QP motion worth rebuilding (fewer: it barely moves)."""


def peaks(arm: Arm, trajectory: JointTrajectory, segment: Segment) -> dict[str, int]:
    """The most speed peaks in one movement (the likeness rule, `most_peaks`) of each
    variable the segment is judged by: its goals, its paths and the wrist."""
    series = kinematic_series(arm, trajectory)
    return {v: most_peaks(series.speed(v), series.qd) for v in sorted(tracked_symbols(segment))}


def excess_peaks(counts: dict[str, int]) -> int:
    """The peaks beyond one bell per variable."""
    return sum(max(0, n - 1) for n in counts.values())


def uneven_qp_peaks(
    arm: Arm, result: SegmentResult, segment: Segment, min_samples: int = MIN_SAMPLES
) -> dict[str, int] | None:
    """`peaks` of a REACHED QP `result` of at least `min_samples` samples whose variables
    have peaks beyond one bell each; None for any other result (nothing to mend)."""
    if result.status is not SegmentStatus.REACHED or result.backend != "qp":
        return None
    if len(result.trajectory) < min_samples:
        return None
    counts = peaks(arm, result.trajectory, segment)
    return counts if excess_peaks(counts) > 0 else None


def qp_as_corridor(
    arm: Arm,
    world: CollisionWorld,
    result: SegmentResult,
    segment: Segment,
    solver: SegmentSolver,
    time_budget: float,
) -> SegmentResult:
    """A REACHED QP `result` with a variable of several peaks in one movement (`peaks`) as
    the A²ML path through its own path (module docstring), its stats under "a2ml_path";
    `result` itself when every variable has one bell or `solver` cannot rebuild it (no
    `CorridorRebuilder`: the RRT is one); with why in its stats when no rebuilt path is
    accepted."""
    trajectory = result.trajectory
    if not isinstance(solver, CorridorRebuilder):
        return result
    before = uneven_qp_peaks(arm, result, segment)
    if before is None:
        return result
    path, smoothing = solver.through_path(arm, world, segment, trajectory, time_budget)
    tried = {"peaks_before": before, "seconds": smoothing.get("seconds")}
    if path is None:
        return _kept(result, {**tried, "refused": smoothing.get("refused", "no A²ML path")})
    after = peaks(arm, path, segment)
    if excess_peaks(after) >= excess_peaks(before) or any(after[v] > before[v] for v in after):
        # the checks at the path's knots passed, its samples did not
        return _kept(result, {**tried, "refused": f"its samples' peaks {after}"})
    movements = int(smoothing.get("via", {}).get("movements", 1))
    how = "one movement" if movements == 1 else f"{movements} movements rest to rest"
    uneven = [v for v, n in before.items() if n > 1]
    stats = {**result.stats, "a2ml_path": {**smoothing, **tried, "peaks": after}}
    return replace(
        result,
        trajectory=path,
        stats=stats,
        message=(
            f"{result.message}; rebuilt as the A²ML path through its own path in {how}, "
            f"{path.duration:.2f} s (was {trajectory.duration:.2f} s, uneven in "
            f"{', '.join(uneven)})"
        ),
    )


def _kept(result: SegmentResult, tried: dict[str, Any]) -> SegmentResult:
    """`result` with why its motion is kept (under "a2ml_path": the peaks, the refusal)."""
    return replace(result, stats={**result.stats, "a2ml_path": tried})
