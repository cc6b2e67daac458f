"""A soft path (types V and VII, sec. 5.2) followed as far as it goes, in one bell.

When the QP stops short on a soft path (a joint limit, the table), the motion it executed
brakes and restarts as the constraints take hold and let go: several speed peaks per
variable, where eq. 9 gives each variable of a segment one bell. The segment keeps the part
of that motion before the first prominent dip of the speed of any variable it tracks (the
wrist, the path's variable, each goal variable: the likeness rule, a dip and the rise after
it both ≥ `PEAK_PROMINENCE` of the speed's maximum) and re-times that part along its
joint-space arc length with eq. 9's profile, rest to rest: q(t) = q(s(σ(t))), σ of eq. 9,
at the shortest duration, not shorter than the part took, that keeps `PEAK_RATIO` of the
velocity and acceleration limits. The next segment takes the arm on from where this one
stops. The re-timed part replaces the motion only when it validates (limits, collisions)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.interpolate import CubicSpline

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.rrt.path_timing import progress_timed
from a2ml_tamp.language import Kind, Segment, StateVariable, Void
from a2ml_tamp.language.features import path_unit
from a2ml_tamp.motion.kinematic_series import PEAK_PROMINENCE, kinematic_series
from a2ml_tamp.motion.state_values import goal_value, moved_value, residuals, state_values
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory

PEAK_RATIO = 0.95
"""The re-timed part's highest velocity and acceleration, a fraction of the limits."""
MIN_TRAVEL = 1e-3
"""[rad] a part shorter than this in joint space is not worth a segment: the motion stays."""


def first_dip(speed: np.ndarray, prominence: float = PEAK_PROMINENCE) -> int | None:
    """The first sample where `speed` (n,) dips between two rises: a local minimum below the
    highest speed before it and below a later speed, by at least `prominence` of the
    highest speed in both; None for one bell."""
    top = float(np.max(speed)) if speed.size else 0.0
    if top <= 0.0:
        return None
    threshold = prominence * top
    before = np.maximum.accumulate(speed)
    after = np.maximum.accumulate(speed[::-1])[::-1]
    for k in range(1, speed.size - 1):
        if speed[k] > speed[k - 1] or speed[k] > speed[k + 1]:
            continue
        if before[k] - speed[k] >= threshold and after[k + 1] - speed[k] >= threshold:
            return k
    return None


def bell_timed(arm: Arm, q: np.ndarray, at_least: float, dt: float) -> JointTrajectory:
    """The joint path through the samples `q` (m, 7), parametrised by its arc length and
    timed by eq. 9's profile, rest to rest, at the shortest duration ≥ `at_least` within
    `PEAK_RATIO` of the limits (the RRT's `progress_timed`), from q[0] to q[-1] exactly."""
    steps = np.linalg.norm(np.diff(q, axis=0), axis=1)
    keep = np.concatenate([[True], steps > 1e-12])
    s = np.concatenate([[0.0], np.cumsum(steps)])[keep]
    path = CubicSpline(s / s[-1], q[keep])
    return progress_timed(arm, path, at_least, dt, PEAK_RATIO, ends=(q[0], q[-1])).trajectory


def followed_in_one_bell(
    arm: Arm, world: CollisionWorld, result: SegmentResult, segment: Segment, q_start: np.ndarray
) -> SegmentResult:
    """A FOLLOWED QP result cut before its first dip and re-timed in one bell (module
    docstring); `result` itself when it has one bell already, or the cut part is too short,
    or it does not validate."""
    trajectory = result.trajectory
    if result.status is not SegmentStatus.FOLLOWED or len(trajectory) < 4:
        return result
    tracked = {
        b.variable
        for b in segment.basics
        if b.kind is Kind.GOAL or not isinstance(b.feature, Void)  # not the holds
    }
    series = kinematic_series(arm, trajectory)  # the wrist's speed counts too
    symbols = {v.symbol for v in tracked} | {StateVariable.P_W.symbol}
    dips = [k for k in (first_dip(series.speed(v)) for v in symbols) if k is not None]
    if not dips:
        return result
    cut = min(dips)
    part = trajectory.q[: cut + 1]
    if float(np.sum(np.linalg.norm(np.diff(part, axis=0), axis=1))) < MIN_TRAVEL:
        return result
    dt = float(np.median(np.diff(trajectory.t)))
    timed = bell_timed(arm, part, float(trajectory.t[cut] - trajectory.t[0]), dt)
    report = validate_trajectory(arm, world, timed)
    if not report.ok:
        return result
    left = _residuals(arm, segment, q_start, timed.q[-1])
    text = ", ".join(f"{name} {value:.3g}" for name, value in sorted(left.items()))
    stats = dict(result.stats)
    stats["one_bell"] = {"cut_at_s": float(trajectory.t[cut]), "duration_s": timed.duration}
    return replace(
        result,
        trajectory=timed,
        residuals=left,
        stats=stats,
        message=(
            f"{result.message}; kept up to its first speed dip at {trajectory.t[cut]:.2f} s, "
            f"in one bell of {timed.duration:.2f} s (residuals {text})"
        ),
    )


def _residuals(
    arm: Arm, segment: Segment, q_start: np.ndarray, q_end: np.ndarray
) -> dict[str, float]:
    """The segment's goals and path ends against the values at q_end."""
    start = state_values(arm, q_start)
    shoulder = np.asarray(start[StateVariable.O_S])
    target = {}
    for basic in segment.basics:
        if basic.kind is Kind.GOAL:
            target[basic.variable] = goal_value(basic.goal)
        elif basic.kind is Kind.PATH and isinstance(basic.size, int | float):  # grounded
            unit = path_unit(basic.feature, shoulder)
            target[basic.variable] = moved_value(
                basic.variable, start[basic.variable], unit, float(basic.size)
            )
    return residuals(target, state_values(arm, q_end))
