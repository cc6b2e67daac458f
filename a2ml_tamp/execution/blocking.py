"""Which scene bodies stopped a motion (what the TAMP loop feeds back to the symbolic
planner), and the failure cause a segment's status stands for."""

from __future__ import annotations

import numpy as np

from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.scene import CollisionWorld
from a2ml_tamp.status import FailureCause

BLOCKING_DISTANCE = 0.02  # [m] scene bodies this close to a stalled arm count as blocking it
CAUSES: dict[SegmentStatus, FailureCause] = {
    SegmentStatus.STALLED: FailureCause.BLOCKED,
    SegmentStatus.NO_VALID_GOAL: FailureCause.UNREACHABLE,
    SegmentStatus.NOT_FOUND: FailureCause.NOT_FOUND,
    SegmentStatus.TIMEOUT: FailureCause.TIMEOUT,
    SegmentStatus.UNSAFE: FailureCause.UNSAFE,
    SegmentStatus.THRASHING: FailureCause.THRASHING,
}
"""The action's failure cause for a segment that ended so."""


def blocking_bodies(world: CollisionWorld, q: np.ndarray) -> tuple[str, ...]:
    """Scene bodies (obstacles, objects) closer than BLOCKING_DISTANCE to the arm or to what
    it holds, nearest first."""
    distances = world.distances(q)
    scene_names = {body.name for body in world.scene.bodies}
    near = sorted(
        (float(d), pair.other_body)
        for d, pair in zip(distances.distance, distances.pairs, strict=True)
        if pair.kind in ("obstacle", "object", "held") and d < BLOCKING_DISTANCE
    )
    names: list[str] = []
    for _, name in near:
        if name not in names and name in scene_names:
            names.append(name)
    return tuple(names)


def blocking_along(world: CollisionWorld, q: np.ndarray, result: SegmentResult) -> tuple[str, ...]:
    """Scene bodies in the way of a failed search: those colliding along the straight joint
    motion to the goal configuration the RRT aimed for (if it had one)."""
    goals = result.stats.get("goal_q")
    if not goals:
        return ()
    names: list[str] = []
    target = np.asarray(goals[0])
    for fraction in np.linspace(0.0, 1.0, 41):
        for name in blocking_bodies(world, q + fraction * (target - q)):
            if name not in names:
                names.append(name)
    return tuple(names)


def failure_blocking(
    world: CollisionWorld, q: np.ndarray, result: SegmentResult
) -> tuple[str, ...]:
    """The bodies that blocked a failed segment started at `q`: near where it stalled or
    where its search ended, else (a search or a goal that failed) along the straight motion
    to the goal it aimed for."""
    cause = CAUSES[result.status]
    near_end = cause in (FailureCause.BLOCKED, FailureCause.NOT_FOUND)
    blocking = blocking_bodies(world, result.q_final) if near_end else ()
    if cause in (FailureCause.NOT_FOUND, FailureCause.UNREACHABLE) and not blocking:
        blocking = blocking_along(world, q, result)
    return blocking
