"""Whether a segment solver's answer is what the segment asked for: its ends within the
solver's tolerances (all but its soft holds), its timing faults stretched away, its path not
thrashing (absurdly long for where it goes)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.language import Segment
from a2ml_tamp.motion.thrashing import (
    THRASHING_FACTOR,
    THRASHING_SLACK,
    joint_path,
    joint_travel_bound,
    straight_distance,
)
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.scene.validate import stretched_for_limits
from a2ml_tamp.trajectory import JointTrajectory

SLOWED_PEAK = 0.95  # a trajectory slowed down for its velocity limits peaks at this fraction


def on_target(result: SegmentResult, segment: Segment, soft: frozenset[Any]) -> bool:
    """Whether the segment's goals and user paths (all but its soft holds) end within the
    solver's tolerances."""
    tolerances = result.stats.get("tolerances", {"position": 1e-3, "angle": 1e-2})
    for basic in segment.basics:
        if basic.variable in soft:
            continue
        limit = tolerances["position"] if basic.variable.symbol == "Pw" else tolerances["angle"]
        if result.residuals.get(basic.variable.symbol, 0.0) > limit:
            return False
    return True


def slowed_down(
    arm: Arm,
    world: CollisionWorld,
    result: SegmentResult,
    segment: Segment,
    soft: frozenset[Any],
) -> SegmentResult:
    """An unsafe segment result whose only faults are joint velocity, acceleration (or jerk)
    excesses — timing faults, not geometric ones — stretched in time
    (`stretched_for_limits`: the same path, every ratio brought to SLOWED_PEAK of its
    limit), validated again and reported (message and `stats["stretched_by"]`). Any other
    fault, or an end off the segment's target, leaves the result as it was."""
    trajectory = result.trajectory
    if result.status is not SegmentStatus.UNSAFE or len(trajectory) < 2:
        return result
    if not on_target(result, segment, soft):
        return result
    report = validate_trajectory(arm, world, trajectory)
    stretch = stretched_for_limits(arm, world, trajectory, report, SLOWED_PEAK)
    if stretch is None:
        return result
    return replace(
        result,
        status=SegmentStatus.REACHED,
        trajectory=stretch.trajectory,
        message=f"{result.message}; {stretch.describe()}",
        stats={**result.stats, "stretched_by": stretch.factor},
    )


WRIST_DETOUR_FACTOR = 4.0
"""… and so is one whose wrist travels more than WRIST_DETOUR_FACTOR × its displacement +
WRIST_DETOUR_SLACK (the room an obstacle detour may take)."""
WRIST_DETOUR_SLACK = 0.3  # [m]
THRASHING_RESEARCHES = 2
"""Further searches (other seeds) a sampling backend gets after a thrashing path."""


def path_lengths(arm: Arm, trajectory: JointTrajectory) -> dict[str, float]:
    """The joint path ∫|q̇|dt [rad] (the trapezoid rule on the samples' velocities), the
    straight joint distance [rad], the wrist's path and displacement [m] (FK at the samples)."""
    wrist = np.array([arm.pose(qi).P_w for qi in trajectory.q])
    return {
        "joint_path": joint_path(trajectory),
        "joint_straight": straight_distance(trajectory),
        "wrist_path": float(np.sum(np.linalg.norm(np.diff(wrist, axis=0), axis=1))),
        "wrist_displacement": float(np.linalg.norm(wrist[-1] - wrist[0])),
    }


def not_thrashing(arm: Arm, world: CollisionWorld, result: SegmentResult) -> SegmentResult:
    """A reached segment whose joints or wrist travel absurdly far for where it goes
    (THRASHING_FACTOR, WRIST_DETOUR_FACTOR) is not reached: THRASHING, with the lengths."""
    if not result.done or len(result.trajectory) < 2:
        return result
    lengths = path_lengths(arm, result.trajectory)
    joint_bound = joint_travel_bound(lengths["joint_straight"])
    wrist_bound = WRIST_DETOUR_FACTOR * lengths["wrist_displacement"] + WRIST_DETOUR_SLACK
    faults = []
    if lengths["joint_path"] > joint_bound:
        faults.append(
            f"the joints travel {lengths['joint_path']:.2f} rad for a straight joint distance "
            f"of {lengths['joint_straight']:.2f} rad (more than {THRASHING_FACTOR:g} × it + "
            f"{THRASHING_SLACK:g} rad)"
        )
    if lengths["wrist_path"] > wrist_bound:
        faults.append(
            f"the wrist travels {lengths['wrist_path']:.2f} m for a displacement of "
            f"{lengths['wrist_displacement']:.3f} m (more than {WRIST_DETOUR_FACTOR:g} × it + "
            f"{WRIST_DETOUR_SLACK:g} m)"
        )
    if not faults:
        return result
    return replace(
        result,
        status=SegmentStatus.THRASHING,
        message=f"thrashing: {'; '.join(faults)} ({result.message})",
        stats={**result.stats, "path_lengths": lengths},
    )


def on_target_or_stalled(
    result: SegmentResult, segment: Segment, soft: frozenset[Any]
) -> SegmentResult:
    """A REACHED result whose goals or user paths end above the solver's tolerances is not
    reached (whatever the solver said): STALLED, with the residuals."""
    if not result.reached or on_target(result, segment, soft):
        return result
    text = ", ".join(f"{name} {value:.3g}" for name, value in sorted(result.residuals.items()))
    return replace(
        result,
        status=SegmentStatus.STALLED,
        message=f"residuals above tolerance ({text}): not reached ({result.message})",
    )
