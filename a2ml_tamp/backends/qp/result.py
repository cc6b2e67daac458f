"""How a motion of the velocity-level solvers (QP of eq. 7, GPM of eq. 15) becomes a
`SegmentResult`, and the argument checks they share.

Verdict: every trajectory is checked by `validate_trajectory` (limits, velocity limits,
collisions); one that fails is UNSAFE whatever the solver thinks, with the validator's first
violation and, per joint, how far it went beyond its limits (`limit_excess`, exact for the
trapezoid-rule trajectories of `qp_integration`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from time import perf_counter
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.qp.integration import TrapezoidRecorder
from a2ml_tamp.errors import A2mlError, OutOfLimitsError
from a2ml_tamp.language import StateVariable
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.scene.validate import ValidationReport, stretched_for_limits
from a2ml_tamp.trajectory import JointTrajectory


def limit_excess(arm: Arm, trajectory: JointTrajectory) -> dict[str, float]:
    """Per joint name, how far [rad] the trajectory's curve goes beyond the joint's limits
    (only joints that do). Exact for the trapezoid-rule trajectories of this module: inside
    a step the extremum of the quadratic is where the velocity changes sign."""
    q, qd, t = trajectory.q, trajectory.qd, trajectory.t
    highest, lowest = q.max(axis=0), q.min(axis=0)
    if len(t) > 1:
        v0, v1 = qd[:-1], qd[1:]
        h = np.diff(t)[:, None]
        turning = v0 * v1 < 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            extremum = np.where(turning, q[:-1] + 0.5 * h * v0 * v0 / (v0 - v1), q[:-1])
        highest = np.maximum(highest, extremum.max(axis=0))
        lowest = np.minimum(lowest, extremum.min(axis=0))
    excess = np.maximum(highest - arm.upper, arm.lower - lowest)
    return {
        name: float(value)
        for name, value in zip(arm.joint_names, excess, strict=True)
        if value > 0.0
    }


def within_tolerance(
    values: Mapping[str, float],
    position_tolerance: float,
    angle_tolerance: float,
    ignore: Iterable[str] = (),
) -> bool:
    """Whether every residual is within its tolerance: P_w in [m], the rest in [rad]."""
    skipped = set(ignore)
    for name, value in values.items():
        if name in skipped:
            continue
        bound = position_tolerance if name == StateVariable.P_W.symbol else angle_tolerance
        if not value <= bound:
            return False
    return True


def _validated(
    arm: Arm,
    world: CollisionWorld,
    trajectory: JointTrajectory,
    stats: dict[str, Any],
    stretch_for_timing: bool,
) -> tuple[JointTrajectory, ValidationReport]:
    """The recorded motion and its validation report, stretched in time first when asked and
    only timing faults stand in the way; the report's figures go into `stats`."""
    clock = perf_counter()
    report = validate_trajectory(arm, world, trajectory)
    if stretch_for_timing:
        stretch = stretched_for_limits(arm, world, trajectory, report)
        if stretch is not None:  # the bells could not be followed within the limits
            trajectory, report = stretch.trajectory, stretch.after
            stats["stretched_by"] = stretch.factor
            stats["stretch"] = stretch.describe()
    stats["validation_s"] = perf_counter() - clock
    stats["min_clearance"] = report.min_clearance
    stats["max_velocity_ratio"] = report.max_velocity_ratio
    stats["max_limit_violation"] = report.max_limit_violation
    return trajectory, report


def _residual_text(final: Mapping[str, float]) -> str:
    """The residuals per variable for a message: P_w in mm, the angles in rad."""
    return ", ".join(
        f"{name} {value * (1e3 if name == StateVariable.P_W.symbol else 1.0):.3g}"
        f"{' mm' if name == StateVariable.P_W.symbol else ' rad'}"
        for name, value in final.items()
    )


def conclude(
    arm: Arm,
    world: CollisionWorld,
    recorder: TrapezoidRecorder,
    *,
    backend: str,
    final: Mapping[str, float],
    position_tolerance: float,
    angle_tolerance: float,
    stats: dict[str, Any],
    stalled_because: str,
    timed_out: bool,
    ignore: Iterable[str] = (),
    stretch_for_timing: bool = False,
) -> SegmentResult:
    """Validate the recorded motion and say how it ended.

    UNSAFE if the validator finds a violation (its first one in the message; `stats` gets
    `first_violation` and `limit_excess` per joint); else TIMEOUT if the budget ran out;
    REACHED if every residual in `final` (per variable, [m] or [rad]; except the `ignore`d
    ones) is within tolerance; STALLED with `stalled_because` otherwise. With
    `stretch_for_timing`, a motion whose only faults are timing ones (velocity,
    acceleration) is first stretched in time (`stretched_for_limits`; `stats["stretched_by"]`
    and the message say so)."""
    trajectory, report = _validated(arm, world, recorder.trajectory(), stats, stretch_for_timing)
    excess = limit_excess(arm, trajectory)
    stats["limit_excess"] = excess
    stats["tolerances"] = {"position": position_tolerance, "angle": angle_tolerance}
    final = dict(final)
    text = _residual_text(final)
    if not report.ok:
        stats["first_violation"] = report.first_violation.to_data()  # type: ignore[union-attr]
        beyond = ", ".join(f"{name} by {value:.4g} rad" for name, value in excess.items())
        message = f"unsafe: {report.first_violation}" + (
            f"; beyond the joint limits: {beyond}" if beyond else ""
        )
        status = SegmentStatus.UNSAFE
    elif timed_out:
        status, message = SegmentStatus.TIMEOUT, f"time budget spent; residuals {text}"
    elif within_tolerance(final, position_tolerance, angle_tolerance, ignore):
        status, message = SegmentStatus.REACHED, f"reached; residuals {text}"
    else:
        status, message = SegmentStatus.STALLED, f"stalled ({stalled_because}); residuals {text}"
    if "stretch" in stats and status is not SegmentStatus.UNSAFE:
        message = f"{message}; {stats['stretch']}"
    return SegmentResult(
        status=status,
        backend=backend,
        trajectory=trajectory,
        message=message,
        residuals=final,
        stats=stats,
    )


def check_start(arm: Arm, q_start: Any, tolerance: float = 1e-9) -> np.ndarray:
    """q_start as a (7,) float array within the joint limits (misuse raises)."""
    q = np.asarray(q_start, dtype=float)
    if q.shape != (7,) or not np.all(np.isfinite(q)):
        raise A2mlError(f"q_start must be 7 finite joint values [rad], got {q_start!r}")
    if not arm.within_limits(q, tolerance):
        violations = arm.limit_violations(q)
        text = ", ".join(
            f"{n} = {v:.6g} not in [{lo:.6g}, {hi:.6g}]" for n, v, lo, hi in violations
        )
        raise OutOfLimitsError(f"q_start lies outside the joint limits: {text}", violations)
    return np.clip(q, arm.lower, arm.upper)


def check_budget(time_budget: Any) -> float:
    """A positive time budget [s] (misuse raises)."""
    return check_number(time_budget, "time_budget")


def check_number(value: Any, what: str, *, zero: bool = False) -> float:
    """`value` as a finite float, positive (or ≥ 0 with `zero`); an A2mlError otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise A2mlError(f"{what} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or number < 0.0 or (number == 0.0 and not zero):
        raise A2mlError(f"{what} must be {'≥ 0' if zero else 'positive'}, got {number!r}")
    return number
