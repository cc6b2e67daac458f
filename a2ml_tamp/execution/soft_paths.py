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
stops. The re-timed part replaces the motion only when it validates (limits, collisions).

A reached QP segment can have the same fault with a good path: a collision damper that
takes hold mid-way deflects the wrist, which lags its reference and then catches up in a
second surge. Its whole realised path is re-timed with eq. 9's bell along a mix of the
wrist's and the joints' arc lengths (`reached_in_one_bell`, the RRT's `bell_timed`: the
wrist speed follows the bell), at no shorter a duration, from the same start to the same
end; kept when it validates, its wrist speed has one bell and no variable the segment
tracks gains a dip."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.interpolate import CubicSpline

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.execution.hand_in_step import hand_in_step
from a2ml_tamp.language import Kind, Segment, StateVariable, Void
from a2ml_tamp.language.features import path_unit
from a2ml_tamp.motion.kinematic_series import PEAK_PROMINENCE, KinematicSeries, kinematic_series
from a2ml_tamp.motion.path_timing import bell_timed as wrist_bell_timed
from a2ml_tamp.motion.path_timing import progress_timed
from a2ml_tamp.motion.state_values import goal_value, moved_value, residuals, state_values
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory

PEAK_RATIO = 0.95
"""The re-timed part's highest velocity and acceleration, a fraction of the limits."""
MIN_TRAVEL = 1e-3
"""[rad] a part shorter than this in joint space is not worth a segment: the motion stays."""
MIN_WRIST_TRAVEL = 0.01
"""[m] a reached segment whose wrist travels less than this keeps its timing (a held wrist)."""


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


def joint_arc_path(q: np.ndarray) -> CubicSpline:
    """The joint path through the samples `q` (m, 7) in its arc-length fraction s ∈ [0, 1]."""
    steps = np.linalg.norm(np.diff(q, axis=0), axis=1)
    keep = np.concatenate([[True], steps > 1e-12])
    s = np.concatenate([[0.0], np.cumsum(steps)])[keep]
    return CubicSpline(s / s[-1], q[keep])


def bell_timed(arm: Arm, q: np.ndarray, at_least: float, dt: float) -> JointTrajectory:
    """The joint path through the samples `q` (m, 7), parametrised by its arc length and
    timed by eq. 9's profile, rest to rest, at the shortest duration ≥ `at_least` within
    `PEAK_RATIO` of the limits (the RRT's `progress_timed`), from q[0] to q[-1] exactly."""
    path = joint_arc_path(q)
    return progress_timed(arm, path, at_least, dt, PEAK_RATIO, ends=(q[0], q[-1])).trajectory


def tracked_symbols(segment: Segment) -> set[str]:
    """The variables whose speed a segment's bell is judged by: its goals, its paths (not
    the holds) and the wrist."""
    tracked = {
        b.variable.symbol
        for b in segment.basics
        if b.kind is Kind.GOAL or not isinstance(b.feature, Void)
    }
    return tracked | {StateVariable.P_W.symbol}


def reached_in_one_bell(
    arm: Arm, world: CollisionWorld, result: SegmentResult, segment: Segment
) -> SegmentResult:
    """A REACHED QP result whose wrist speed dips between two bells (`first_dip`) re-timed
    along its own path in one bell (module docstring), its hand first put back on O_w's
    reference in step with the wrist (`hand_in_step`) when that validates too; `result`
    itself when the wrist has one bell or barely moves (`MIN_WRIST_TRAVEL`), or no re-timed
    motion validates with one bell in the wrist speed and no dip added to a tracked
    variable."""
    trajectory = result.trajectory
    if result.status is not SegmentStatus.REACHED or result.backend != "qp" or len(trajectory) < 4:
        return result
    series = kinematic_series(arm, trajectory)
    if first_dip(series.wrist_speed) is None or _wrist_travel(series) < MIN_WRIST_TRAVEL:
        return result
    dipped = {v for v in tracked_symbols(segment) if first_dip(series.speed(v)) is not None}
    stepped = hand_in_step(arm, segment, trajectory.q)
    for q, how in ((stepped, ", its hand in step with the wrist"), (trajectory.q, "")):
        if q is None:
            continue
        timed = _one_bell(arm, world, q, trajectory, tracked_symbols(segment) - dipped)
        if timed is None:
            continue
        stats = {**result.stats, "wrist_bell": {"duration_s": timed.duration, "hand": bool(how)}}
        left = {**result.residuals, **_residuals(arm, segment, q[0], timed.q[-1])}
        return replace(
            result,
            trajectory=timed,
            residuals=left,
            stats=stats,
            message=(
                f"{result.message}; its path re-timed in one bell of {timed.duration:.2f} s"
                f"{how} (was {trajectory.duration:.2f} s with a dip in the wrist speed)"
            ),
        )
    return result


def _one_bell(
    arm: Arm,
    world: CollisionWorld,
    q: np.ndarray,
    trajectory: JointTrajectory,
    undipped: set[str],
) -> JointTrajectory | None:
    """The path through the samples q timed with eq. 9's bell along the wrist (the RRT's
    `bell_timed`) at no shorter a duration than `trajectory`'s, if it validates, its wrist
    speed has no dip and neither has any variable of `undipped`; else None."""
    dt = float(np.median(np.diff(trajectory.t)))
    timed = wrist_bell_timed(arm, joint_arc_path(q), trajectory.duration, dt, PEAK_RATIO)
    after = kinematic_series(arm, timed.trajectory)
    if first_dip(after.wrist_speed) is not None:
        return None
    if any(first_dip(after.speed(symbol)) is not None for symbol in undipped):
        return None
    if not validate_trajectory(arm, world, timed.trajectory).ok:
        return None
    return timed.trajectory


def _wrist_travel(series: KinematicSeries) -> float:
    """[m] the wrist's path length over the samples."""
    return float(np.sum(np.linalg.norm(np.diff(series.P_w, axis=0), axis=1)))


def followed_in_one_bell(
    arm: Arm, world: CollisionWorld, result: SegmentResult, segment: Segment, q_start: np.ndarray
) -> SegmentResult:
    """A FOLLOWED QP result cut before its first dip and re-timed in one bell (module
    docstring); `result` itself when it has one bell already, or the cut part is too short,
    or it does not validate."""
    trajectory = result.trajectory
    if result.status is not SegmentStatus.FOLLOWED or len(trajectory) < 4:
        return result
    series = kinematic_series(arm, trajectory)
    dips = [
        k for k in (first_dip(series.speed(v)) for v in tracked_symbols(segment)) if k is not None
    ]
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
    """The segment's goals, path ends and holds (their start values) against the values at
    q_end."""
    start = state_values(arm, q_start)
    shoulder = np.asarray(start[StateVariable.O_S])
    target = {}
    for basic in segment.basics:
        if basic.kind is Kind.GOAL:
            target[basic.variable] = goal_value(basic.goal)
        elif isinstance(basic.feature, Void):
            target[basic.variable] = start[basic.variable]
        elif basic.kind is Kind.PATH and isinstance(basic.size, int | float):  # grounded
            unit = path_unit(basic.feature, shoulder)
            target[basic.variable] = moved_value(
                basic.variable, start[basic.variable], unit, float(basic.size)
            )
    return residuals(target, state_values(arm, q_end))
