"""A reached QP motion that a collision damper deflected, made again as two movements rest to
rest through the state where the damper let go.

Eq. 9 moves every goal variable of a segment straight (a line for P_w, a geodesic for O_w,
…). Where that straight motion sweeps a link through an obstacle, the QP's dampers hold the
link at the safety distance and it slides along the surface while the references run on;
once past it, the feedback catches up in a surge. The realised path is collision-free but
goes out and comes back, and its variables have several speed peaks. (The retreats of the
shelf problems: the hand backs off a table or a shelf board and the line to the home pose
runs through its edge, 58 to 89 samples of eq. 9's configurations in the scene's
obstacles. Centauro's retreat of swap from table-left: joints 8.11 rad for 3.23 straight, T
stretched 6.6 times by the acceleration clipping, O_w 5 peaks, P_w 4; without the scene's
obstacles the same QP segment is one bell per variable at its nominal T.)

The last sample of the QP's motion at which a link is within `CONTACT_BAND` of the safety
distance of an obstacle is where its path clears the obstacle: the via state. The QP solves
the segment again as two segments of its own, each timed by eq. 9 from its start (its
distance D): from the start to the via state's values of the segment's goal variables, and
from there to the segment's goals. Both are straight motions, one bell each, where the
straight motion of the whole was not. They replace the motion, from the same start to the
same end, when both are reached, the joined motion validates, takes at most `MAX_SLOWDOWN`
times as long and its joints travel no farther than the QP's, and counted on its samples
by the likeness rule (per movement) no variable has more peaks than before and the peaks
beyond one per variable are fewer."""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentSolver, SegmentStatus
from a2ml_tamp.execution.qp_as_corridor import (
    excess_peaks,
    peaks,
    uneven_qp_peaks,
)
from a2ml_tamp.language import Primitive, Segment
from a2ml_tamp.motion.state_values import goal_primitive, state_values
from a2ml_tamp.motion.thrashing import joint_travel
from a2ml_tamp.motion.timing import initial_state, segment_duration
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory

MAX_SLOWDOWN = 2.0
"""The two movements may take at most this many times as long as the QP's motion (as the
A²ML path through it may: one bell per variable is worth a slower motion, within reason;
Centauro's retreat of swap: 17.2 s → 5.3 s, faster; COMAN's: 3.33 s → 4.19 s, slower)."""
CONTACT_BAND = 2e-3
"""[m] A link within the safety distance plus this of an obstacle is held by its damper (the
QP reports such a pair as what stopped the arm)."""


def contact_exit(q: np.ndarray, world: CollisionWorld, safety_distance: float) -> int | None:
    """The index of the last configuration of `q` (n, 7) at which a link is held by a damper
    (within `CONTACT_BAND` of `safety_distance` of an obstacle), if one is before the last."""
    near = safety_distance + CONTACT_BAND
    held = [k for k in range(len(q)) if len(world.distance_rows(q[k], near)[0])]
    if not held or held[-1] >= len(q) - 1:
        return None
    return held[-1]


def _towards(arm: Arm, segment: Segment, q_via: np.ndarray, q_from: np.ndarray) -> Segment:
    """`segment` with its goals at their values in `q_via`, timed by eq. 9 from `q_from`."""
    values = state_values(arm, q_via)

    def at_via(primitive: Primitive | None) -> Primitive | None:
        if primitive is None:
            return None
        return goal_primitive({b.variable: values[b.variable] for b in primitive.basics})

    primitive = at_via(segment.primitive)
    assert primitive is not None
    via = Segment(primitive, at_via(segment.complement))
    return via.with_duration(segment_duration(via, initial_state(arm, q_from)))


def through_contact_exit(
    arm: Arm,
    world: CollisionWorld,
    result: SegmentResult,
    segment: Segment,
    solver: SegmentSolver,
    time_budget: float,
) -> SegmentResult:
    """A REACHED QP `result` of the all-goal `segment` with a variable of several peaks in one
    movement, as two QP movements through the state where a damper let go (module
    docstring), described under stats["contact_exit"]; `result` itself when it has one
    bell per variable, no damper held it, `solver` is no QP or the two are not accepted."""
    trajectory = result.trajectory
    safety = getattr(solver, "safety_distance", None)  # the QP's dampers' distance [m]
    if solver.name != "qp" or not isinstance(safety, float) or not segment.all_goal:
        return result
    before = uneven_qp_peaks(arm, result, segment, min_samples=2)
    if before is None:
        return result
    q = np.asarray(trajectory.q)
    via_index = contact_exit(q, world, safety)
    if via_index is None:
        return result
    deadline = time.perf_counter() + time_budget
    first = _solved(arm, world, solver, _towards(arm, segment, q[via_index], q[0]), q[0], deadline)
    if first is None:
        return result
    rest = segment.with_duration(segment_duration(segment, initial_state(arm, first.q_final)))
    second = _solved(arm, world, solver, rest, first.q_final, deadline)
    if second is None:
        return result
    joined = first.trajectory.then(second.trajectory)
    after = peaks(arm, joined, segment)
    fewer = excess_peaks(after) < excess_peaks(before) and all(after[v] <= before[v] for v in after)
    slow_enough = joined.duration <= MAX_SLOWDOWN * trajectory.duration
    if not (fewer and slow_enough and joint_travel(joined) <= joint_travel(trajectory)):
        return result
    if not validate_trajectory(arm, world, joined).ok:
        return result
    return _joined(result, joined, second, via_index, before, after)


def _solved(
    arm: Arm,
    world: CollisionWorld,
    solver: SegmentSolver,
    segment: Segment,
    q_start: np.ndarray,
    deadline: float,
) -> SegmentResult | None:
    """The QP's motion of `segment` from `q_start` if it is reached within the time left."""
    remaining = deadline - time.perf_counter()
    if remaining <= 0.0:
        return None
    answer = solver.solve(arm, world, segment, q_start, time_budget=remaining)
    return answer if answer.status is SegmentStatus.REACHED else None


def _joined(
    result: SegmentResult,
    joined: JointTrajectory,
    second: SegmentResult,
    via_index: int,
    before: dict[str, int],
    after: dict[str, int],
) -> SegmentResult:
    """`result` with the two movements' motion, the second's residuals and how it was made."""
    was = result.trajectory.duration
    via_time = float(result.trajectory.t[via_index] - result.trajectory.t[0])
    stats = {
        **result.stats,
        "contact_exit": {
            "via_time_in_qp": via_time,
            "peaks_before": before,
            "peaks": after,
            "duration_before": was,
        },
    }
    uneven = ", ".join(v for v, n in before.items() if n > 1)
    return replace(
        result,
        trajectory=joined,
        residuals=dict(second.residuals),
        stats=stats,
        message=(
            f"{result.message}; made again in 2 movements rest to rest through where the "
            f"damper let go ({via_time:.2f} s into the QP's motion), {joined.duration:.2f} s "
            f"(was {was:.2f} s, uneven in {uneven})"
        ),
    )
