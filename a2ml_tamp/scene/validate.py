"""The validator every returned trajectory passes: joint limits, velocity and acceleration
limits (jerk limits when the arm has them), collisions.

A `JointTrajectory` is a cubic Hermite curve through its samples (t, q, qd). The validator
checks that curve, not only its samples:

* position limits: at the samples and at every interior extremum of each joint's cubic
  (the roots of its derivative), so an overshoot between samples is found exactly;
* velocity limits: |qd| at the samples, the largest |dq/dt| of each cubic between samples
  (the vertex of its quadratic derivative), and the finite differences |Δq|/Δt between
  samples, so a trajectory cannot claim a small qd while its positions jump;
* acceleration limits: the cubic's q̈(t) = (6A s + 2B) / h² is linear in s on each sample
  interval, so its extremes are exactly at the interval's two ends (both sides of every
  sample: the curve is C¹, its acceleration may jump at a sample);
* jerk limits (when the arm has them, `Arm.jerk_limit`): the cubic's jerk 6A / h³ is constant
  on each interval;
* collisions (and the clearance): at configurations dense enough that no point of the arm
  or of a held object moves more than `resolution` (5 mm) between two checks. With R_i the
  world's motion radii (no point is farther than R_i from joint i's axis) and V_i the largest
  |dq_i/ds| of the cubic on one sample interval (s ∈ [0, 1]), every point moves by at most
  Σ_i V_i R_i over the interval; it is cut into n = ⌈Σ_i V_i R_i / resolution⌉ equal steps
  of s, and each step moves every point by at most `resolution`. The limits are checked
  again on these configurations, which dates a limit violation's start to within one step
  (the exact checks above give its extreme value).

The finite-difference check is implied by the curve check (the mean value theorem: some
point of each cubic moves at |Δq|/Δt); it stays as an independent guard that does not
depend on the interpolation.

Between two checks a distance can still drop by up to `resolution` (one body moving) or twice
that (both bodies of a self pair moving); validate with `clearance=resolution` for certainty
that nothing touches. Expected failures are results: the report says what is violated, when,
where and by how much; misuse (a trajectory of another arm, bad tolerances) raises.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.scene.collision import CollisionWorld
from a2ml_tamp.trajectory import JointTrajectory

RESOLUTION = 0.005
"""Largest motion [m] of any point of the arm between two collision checks."""

VIOLATION_KINDS = (
    "position_limit",
    "velocity_limit",
    "acceleration_limit",
    "jerk_limit",
    "collision",
)
_UNITS = {
    "position_limit": "rad",
    "velocity_limit": "rad/s",
    "acceleration_limit": "rad/s²",
    "jerk_limit": "rad/s³",
    "collision": "m",
}

_CHUNK = 4096  # configurations evaluated at once (bounds memory for long trajectories)


@dataclass(frozen=True)
class Violation:
    """One broken constraint: when, what, by how much.

    time [s]; kind: position_limit | velocity_limit | acceleration_limit | jerk_limit |
    collision; subject: (joint,) or (arm body, other body); value: q [rad], |dq/dt| [rad/s],
    |d²q/dt²| [rad/s²], |d³q/dt³| [rad/s³] or the distance [m]; limit: the bound it breaks;
    amount: how far beyond the bound (always > 0); where: 'sample', 'between samples' or
    'finite difference'.
    """

    time: float
    kind: str
    subject: tuple[str, ...]
    value: float
    limit: float
    amount: float
    where: str = "sample"

    def __str__(self) -> str:
        unit = _UNITS[self.kind]
        return (
            f"{self.kind} of {'–'.join(self.subject)} at t = {self.time:.4f} s ({self.where}): "
            f"{self.value:.6g} vs {self.limit:.6g}, by {self.amount:.3g} {unit}"
        )

    def to_data(self) -> dict[str, Any]:
        return {
            "time": self.time,
            "kind": self.kind,
            "subject": list(self.subject),
            "value": self.value,
            "limit": self.limit,
            "amount": self.amount,
            "where": self.where,
        }


@dataclass(frozen=True)
class ValidationReport:
    """The verdict on a trajectory (or one configuration).

    ok: no violation; first_violation: the earliest one (None if ok); violations: the first
    violation of each kind, earliest first; max_limit_violation [rad]: the largest excursion
    beyond a position limit (0 if none); max_velocity_ratio: the largest |dq/dt| / limit;
    max_acceleration_ratio: the largest |d²q/dt²| / limit; max_jerk_ratio: the largest
    |d³q/dt³| / limit (None: the arm has no jerk limits); min_clearance [m]: the smallest
    distance over the checks (inf: nothing watched), with its pair and time; checks:
    configurations checked for collision; clearance [m] and resolution [m]: what was asked.
    """

    ok: bool
    first_violation: Violation | None
    violations: tuple[Violation, ...]
    max_limit_violation: float
    max_velocity_ratio: float
    min_clearance: float
    min_clearance_pair: tuple[str, str] | None
    min_clearance_time: float | None
    checks: int
    clearance: float
    resolution: float
    max_acceleration_ratio: float = 0.0
    max_jerk_ratio: float | None = None

    def __str__(self) -> str:
        verdict = "ok" if self.ok else f"NOT ok: {self.first_violation}"
        return (
            f"{verdict}; max limit violation {self.max_limit_violation:.3g} rad, max velocity "
            f"ratio {self.max_velocity_ratio:.3f}, max acceleration ratio "
            f"{self.max_acceleration_ratio:.3f}, min clearance {self.min_clearance:.4f} m "
            f"({self.checks} checks)"
        )

    def to_data(self) -> dict[str, Any]:
        """Plain data; `ok`, `max_limit_violation`, `min_clearance` are the plan result's
        verification fields (min_clearance None when no pair is watched)."""
        finite = math.isfinite(self.min_clearance)
        return {
            "ok": self.ok,
            "max_limit_violation": self.max_limit_violation,
            "min_clearance": self.min_clearance if finite else None,
            "min_clearance_pair": (
                list(self.min_clearance_pair) if self.min_clearance_pair else None
            ),
            "min_clearance_time": self.min_clearance_time,
            "max_velocity_ratio": self.max_velocity_ratio,
            "max_acceleration_ratio": self.max_acceleration_ratio,
            "max_jerk_ratio": self.max_jerk_ratio,
            "checks": self.checks,
            "clearance": self.clearance,
            "resolution": self.resolution,
            "first_violation": self.first_violation.to_data() if self.first_violation else None,
            "violations": [v.to_data() for v in self.violations],
        }


# ---------------------------------------------------------------------- Hermite algebra
_END_MARGIN = 1e-9  # interior points closer than this (in s) to a sample are the sample's


def _inside(s: np.ndarray) -> np.ndarray:
    """s where it lies strictly inside (0, 1), NaN elsewhere."""
    return np.where((s > _END_MARGIN) & (s < 1.0 - _END_MARGIN), s, np.nan)


@dataclass(frozen=True)
class _Cubics:
    """Per interval k and joint i: q(s) = A s³ + B s² + C s + D on s ∈ [0, 1], t = t_k + s h_k."""

    t0: np.ndarray  # (K,)
    h: np.ndarray  # (K,)
    A: np.ndarray  # (K, 7)
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray

    @classmethod
    def of(cls, trajectory: JointTrajectory) -> _Cubics:
        t, q, qd = trajectory.t, trajectory.q, trajectory.qd
        h = np.diff(t)
        q0, q1 = q[:-1], q[1:]
        v0, v1 = qd[:-1] * h[:, None], qd[1:] * h[:, None]
        return cls(
            t[:-1],
            h,
            2 * q0 + v0 - 2 * q1 + v1,
            -3 * q0 - 2 * v0 + 3 * q1 - v1,
            v0,
            q0.copy(),
        )

    def position(self, s: np.ndarray) -> np.ndarray:
        return ((self.A * s + self.B) * s + self.C) * s + self.D

    def rate(self, s: np.ndarray) -> np.ndarray:
        """dq/ds (divide by h for dq/dt)."""
        return (3 * self.A * s + 2 * self.B) * s + self.C

    def stationary_points(self) -> tuple[np.ndarray, np.ndarray]:
        """The two roots in (0, 1) of dq/ds = 3A s² + 2B s + C per (k, i); NaN where none."""
        a, b, c = 3 * self.A, 2 * self.B, self.C
        scale = np.abs(a) + np.abs(b) + np.abs(c)
        quadratic = np.abs(a) > 1e-12 * scale
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.sqrt(b * b - 4 * a * c)
            s1 = np.where(quadratic, (-b - root) / (2 * a), -c / b)
            s2 = np.where(quadratic, (-b + root) / (2 * a), np.nan)
        return _inside(s1), _inside(s2)

    def rate_vertex(self) -> np.ndarray:
        """The s in (0, 1) where |dq/ds| has an interior extremum (the quadratic's vertex)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            s = -self.B / (3 * self.A)
        return _inside(s)

    def max_abs_rate(self) -> np.ndarray:
        """max over s ∈ [0, 1] of |dq/ds| per (k, i)."""
        ends = np.maximum(np.abs(self.C), np.abs(self.rate(np.ones(1))))
        vertex = self.rate_vertex()
        inner = np.abs(self.rate(np.nan_to_num(vertex)))
        return np.where(np.isnan(vertex), ends, np.maximum(ends, inner))


# ---------------------------------------------------------------------- checks
class _Findings:
    """Collects the earliest violation of each kind."""

    def __init__(self) -> None:
        self.first: dict[str, Violation] = {}

    def offer(self, violation: Violation) -> None:
        current = self.first.get(violation.kind)
        if current is None or violation.time < current.time:
            self.first[violation.kind] = violation

    def earliest(self, kind: str, times: np.ndarray, excess: np.ndarray, describe: Any) -> None:
        """Offer the earliest entry with excess > 0 of the (M, 7) arrays; describe(m, j)."""
        hit = excess > 0.0
        if not hit.any():
            return
        masked = np.where(hit, times, np.inf)
        m, j = np.unravel_index(int(np.argmin(masked)), masked.shape)
        self.offer(describe(int(m), int(j)))


def _check_arguments(arm: Arm, world: CollisionWorld, tolerances: dict[str, float]) -> None:
    if not isinstance(world, CollisionWorld):
        raise A2mlError(f"validation needs a CollisionWorld, got {type(world).__name__}")
    if world.arm.name != arm.name or world.arm.joint_names != arm.joint_names:
        raise A2mlError(f"the collision world is built for {world.arm.name!r}, not {arm.name!r}")
    for name, value in tolerances.items():
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0.0):
            raise A2mlError(f"{name} must be a finite number >= 0, got {value!r}")


def _position_checks(
    arm: Arm,
    trajectory: JointTrajectory,
    cubics: _Cubics | None,
    tolerance: float,
    findings: _Findings,
) -> float:
    """Position limits at the samples and the cubics' interior extrema; returns the largest
    excursion beyond a limit [rad] (0 if none)."""
    lower, upper, names = arm.lower, arm.upper, arm.joint_names
    values = [trajectory.q]
    times = [np.broadcast_to(trajectory.t[:, None], trajectory.q.shape)]
    wheres = ["sample"]
    if cubics is not None:
        for s in cubics.stationary_points():
            values.append(cubics.position(np.nan_to_num(s)))
            values[-1][np.isnan(s)] = np.nan
            times.append(cubics.t0[:, None] + s * cubics.h[:, None])
            wheres.append("between samples")
    largest = 0.0
    for value, time, where in zip(values, times, wheres, strict=True):
        excess = np.fmax(lower - value, value - upper)  # NaN (no extremum) stays NaN
        if np.any(excess > 0.0):
            largest = max(largest, float(np.nanmax(excess)))

        def describe(m: int, j: int, value=value, time=time, where=where) -> Violation:
            below = value[m, j] < lower[j]
            return Violation(
                float(time[m, j]),
                "position_limit",
                (names[j],),
                float(value[m, j]),
                float(lower[j] if below else upper[j]),
                float(lower[j] - value[m, j] if below else value[m, j] - upper[j]),
                where,
            )

        findings.earliest(
            "position_limit", time, np.nan_to_num(excess, nan=-1.0) - tolerance, describe
        )
    return largest


def _velocity_checks(
    arm: Arm,
    trajectory: JointTrajectory,
    cubics: _Cubics | None,
    tolerance: float,
    findings: _Findings,
) -> float:
    """Velocity limits at the samples, between them and by finite differences; returns the
    largest |dq/dt| / limit."""
    limit, names = arm.velocity_limit, arm.joint_names
    speeds = [np.abs(trajectory.qd)]
    times = [np.broadcast_to(trajectory.t[:, None], trajectory.q.shape)]
    wheres = ["sample"]
    if cubics is not None:
        h = cubics.h[:, None]
        vertex = cubics.rate_vertex()
        inner = np.abs(cubics.rate(np.nan_to_num(vertex))) / h
        inner[np.isnan(vertex)] = 0.0
        speeds.append(inner)
        times.append(cubics.t0[:, None] + np.nan_to_num(vertex) * h)
        wheres.append("between samples")
        speeds.append(np.abs(np.diff(trajectory.q, axis=0)) / h)
        times.append(np.broadcast_to(cubics.t0[:, None] + 0.5 * h, (*h.shape[:1], 7)))
        wheres.append("finite difference")
    ratio = 0.0
    for speed, time, where in zip(speeds, times, wheres, strict=True):
        ratio = max(ratio, float(np.max(speed / limit)))

        def describe(m: int, j: int, speed=speed, time=time, where=where) -> Violation:
            return Violation(
                float(time[m, j]),
                "velocity_limit",
                (names[j],),
                float(speed[m, j]),
                float(limit[j]),
                float(speed[m, j] - limit[j]),
                where,
            )

        findings.earliest("velocity_limit", time, speed - limit - tolerance, describe)
    return ratio


def _derivative_checks(
    arm: Arm,
    cubics: _Cubics | None,
    tolerance: float,
    findings: _Findings,
) -> tuple[float, float | None]:
    """Acceleration limits at both ends of every interval (exact: q̈ is linear on each) and
    jerk limits on every interval (constant on each) when the arm has them; returns the
    largest |q̈| / limit and |q⃛| / limit (None without jerk limits)."""
    jerk_limit = arm.jerk_limit
    if cubics is None:
        return 0.0, (None if jerk_limit is None else 0.0)
    names = arm.joint_names
    h2 = cubics.h[:, None] ** 2
    checks: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]] = []
    acceleration_limit = arm.acceleration_limit
    start = np.abs(2.0 * cubics.B) / h2
    end = np.abs(6.0 * cubics.A + 2.0 * cubics.B) / h2
    t_end = np.broadcast_to((cubics.t0 + cubics.h)[:, None], start.shape)
    t_start = np.broadcast_to(cubics.t0[:, None], start.shape)
    checks.append(("acceleration_limit", start, t_start, acceleration_limit))
    checks.append(("acceleration_limit", end, t_end, acceleration_limit))
    if jerk_limit is not None:
        jerk = np.abs(6.0 * cubics.A) / (h2 * cubics.h[:, None])
        middle = np.broadcast_to((cubics.t0 + 0.5 * cubics.h)[:, None], jerk.shape)
        checks.append(("jerk_limit", jerk, middle, jerk_limit))
    ratios = {"acceleration_limit": 0.0, "jerk_limit": 0.0}
    for kind, value, time, limit in checks:
        ratios[kind] = max(ratios[kind], float(np.max(value / limit)))

        def describe(m: int, j: int, kind=kind, value=value, time=time, limit=limit) -> Violation:
            return Violation(
                float(time[m, j]), kind, (names[j],), float(value[m, j]), float(limit[j]),
                float(value[m, j] - limit[j]), "between samples",
            )  # fmt: skip

        scale = tolerance * limit  # relative: rounding of (6A s + 2B) / h² at tiny h
        findings.earliest(kind, time, value - limit - scale, describe)
    return ratios["acceleration_limit"], (None if jerk_limit is None else ratios["jerk_limit"])


def _check_configurations(
    world: CollisionWorld,
    times: np.ndarray,
    configurations: np.ndarray,
    clearance: float,
    state: dict[str, Any],
    findings: _Findings,
    on_sample: np.ndarray | None = None,
) -> None:
    """Distances at each configuration (in time order); `on_sample` marks those at samples
    (all when None)."""
    closest_pair = world.closest_pair
    pairs = world.pairs
    best = state["min_clearance"]
    for m, (time, q) in enumerate(zip(times.tolist(), configurations, strict=True)):
        distance, index = closest_pair(q)
        if distance < best:
            best = distance
            state["min_clearance"] = distance
            state["pair"] = pairs[index].names
            state["time"] = time
        if distance < clearance and "collision" not in findings.first:
            where = "sample" if on_sample is None or on_sample[m] else "between samples"
            amount = clearance - distance
            findings.offer(
                Violation(time, "collision", pairs[index].names, distance, clearance, amount, where)
            )
    state["checks"] += len(times)


def _grid_checks(
    arm: Arm,
    world: CollisionWorld,
    trajectory: JointTrajectory,
    cubics: _Cubics | None,
    limits: tuple[float, float, float, float],
    findings: _Findings,
) -> dict[str, Any]:
    """Collisions, and the limits again, at the checked configurations: s = j / n_k on every
    interval k (n_k from the motion bound), then the last sample. The limits' extreme values
    come from the exact checks; this grid dates their first violation to within one step."""
    clearance, resolution, position_tolerance, velocity_tolerance = limits
    state: dict[str, Any] = {"min_clearance": math.inf, "pair": None, "time": None, "checks": 0}
    if cubics is None:
        _check_configurations(world, trajectory.t, trajectory.q, clearance, state, findings)
        return state
    reach = cubics.max_abs_rate() @ world.motion_radii()  # (K,) bound on any point's path [m]
    steps = np.maximum(1, np.ceil(reach / resolution)).astype(np.int64)
    ends = np.cumsum(steps)
    total = int(ends[-1])
    names = arm.joint_names
    for start in range(0, total, _CHUNK):
        index = np.arange(start, min(start + _CHUNK, total))
        k = np.searchsorted(ends, index, side="right")
        s = ((index - (ends[k] - steps[k])) / steps[k])[:, None]
        A, B, C, D = cubics.A[k], cubics.B[k], cubics.C[k], cubics.D[k]
        q = ((A * s + B) * s + C) * s + D
        speed = np.abs((3 * A * s + 2 * B) * s + C) / cubics.h[k][:, None]
        time = cubics.t0[k] + s[:, 0] * cubics.h[k]
        times = np.broadcast_to(time[:, None], q.shape)
        below = arm.lower - q
        excess = np.maximum(below, q - arm.upper)

        def position(m: int, j: int, q=q, time=time, below=below, excess=excess) -> Violation:
            low = below[m, j] > 0.0
            bound = arm.lower[j] if low else arm.upper[j]
            return Violation(
                float(time[m]), "position_limit", (names[j],), float(q[m, j]), float(bound),
                float(excess[m, j]), "between samples",
            )  # fmt: skip

        def velocity(m: int, j: int, speed=speed, time=time) -> Violation:
            limit = arm.velocity_limit[j]
            return Violation(
                float(time[m]), "velocity_limit", (names[j],), float(speed[m, j]), float(limit),
                float(speed[m, j] - limit), "between samples",
            )  # fmt: skip

        findings.earliest("position_limit", times, excess - position_tolerance, position)
        findings.earliest(
            "velocity_limit", times, speed - arm.velocity_limit - velocity_tolerance, velocity
        )
        _check_configurations(world, time, q, clearance, state, findings, s[:, 0] == 0.0)
    _check_configurations(world, trajectory.t[-1:], trajectory.q[-1:], clearance, state, findings)
    return state


def _report(
    findings: _Findings,
    limit_violation: float,
    velocity_ratio: float,
    state: dict[str, Any],
    clearance: float,
    resolution: float,
    derivative_ratios: tuple[float, float | None] = (0.0, None),
) -> ValidationReport:
    violations = tuple(sorted(findings.first.values(), key=lambda v: (v.time, v.kind)))
    return ValidationReport(
        ok=not violations,
        first_violation=violations[0] if violations else None,
        violations=violations,
        max_limit_violation=limit_violation,
        max_velocity_ratio=velocity_ratio,
        min_clearance=float(state["min_clearance"]),
        min_clearance_pair=state["pair"],
        min_clearance_time=state["time"],
        checks=int(state["checks"]),
        clearance=float(clearance),
        resolution=float(resolution),
        max_acceleration_ratio=derivative_ratios[0],
        max_jerk_ratio=derivative_ratios[1],
    )


def validate_trajectory(
    arm: Arm,
    world: CollisionWorld,
    trajectory: JointTrajectory,
    *,
    clearance: float = 0.0,
    position_tolerance: float = 1e-9,
    velocity_tolerance: float = 1e-6,
    resolution: float = RESOLUTION,
    acceleration_tolerance: float = 1e-6,
) -> ValidationReport:
    """Check `trajectory` (its Hermite curve) against the arm's position, velocity and
    acceleration limits (and jerk limits, if any) and the world's collisions (distance <
    `clearance` [m] is a collision), with no point moving more than `resolution` [m] between
    collision checks. Tolerances: [rad], [rad/s], and a fraction of the acceleration (and
    jerk) limit."""
    _check_arguments(
        arm,
        world,
        {
            "clearance": clearance,
            "position_tolerance": position_tolerance,
            "velocity_tolerance": velocity_tolerance,
            "acceleration_tolerance": acceleration_tolerance,
        },
    )
    if not (isinstance(resolution, (int, float)) and math.isfinite(resolution) and resolution > 0):
        raise A2mlError(f"resolution must be a positive length [m], got {resolution!r}")
    if not isinstance(trajectory, JointTrajectory) or trajectory.dof != 7:
        raise A2mlError("validate_trajectory needs a 7-joint JointTrajectory")
    cubics = _Cubics.of(trajectory) if len(trajectory) > 1 else None
    findings = _Findings()
    limit_violation = _position_checks(arm, trajectory, cubics, position_tolerance, findings)
    velocity_ratio = _velocity_checks(arm, trajectory, cubics, velocity_tolerance, findings)
    derivative_ratios = _derivative_checks(arm, cubics, acceleration_tolerance, findings)
    limits = (clearance, resolution, position_tolerance, velocity_tolerance)
    state = _grid_checks(arm, world, trajectory, cubics, limits, findings)
    return _report(
        findings, limit_violation, velocity_ratio, state, clearance, resolution, derivative_ratios
    )


def validate_configuration(
    arm: Arm,
    world: CollisionWorld,
    q: np.ndarray,
    *,
    clearance: float = 0.0,
    position_tolerance: float = 1e-9,
) -> ValidationReport:
    """Check one configuration q [rad] against the position limits and collisions (t = 0)."""
    _check_arguments(arm, world, {"clearance": clearance, "position_tolerance": position_tolerance})
    q = np.asarray(q, dtype=float)
    if q.shape != (7,) or not np.all(np.isfinite(q)):
        raise A2mlError(f"a configuration is 7 finite joint values [rad], got {q!r}")
    trajectory = JointTrajectory.stationary(q)
    findings = _Findings()
    limit_violation = _position_checks(arm, trajectory, None, position_tolerance, findings)
    limits = (clearance, RESOLUTION, position_tolerance, 0.0)
    state = _grid_checks(arm, world, trajectory, None, limits, findings)
    return _report(findings, limit_violation, 0.0, state, clearance, RESOLUTION)


TIMING_KINDS = frozenset({"velocity_limit", "acceleration_limit", "jerk_limit"})
"""The violations a slower timing of the same path mends."""


@dataclass(frozen=True)
class Stretch:
    """A trajectory stretched in time for its timing limits (`stretched_for_limits`)."""

    trajectory: JointTrajectory
    factor: float
    before: ValidationReport
    after: ValidationReport

    def describe(self) -> str:
        kinds = ", ".join(sorted({v.kind.replace("_limit", "") for v in self.before.violations}))
        return (
            f"duration stretched by {self.factor:.3f} to {self.trajectory.duration:.2f} s "
            f"(only timing limits were exceeded: {kinds}; peak velocity ratio "
            f"{self.before.max_velocity_ratio:.3f}, acceleration ratio "
            f"{self.before.max_acceleration_ratio:.3f})"
        )


def stretched_for_limits(
    arm: Arm,
    world: CollisionWorld,
    trajectory: JointTrajectory,
    report: ValidationReport,
    peak: float = 0.95,
) -> Stretch | None:
    """`trajectory`, whose `report` shows only timing faults (velocity, acceleration, jerk),
    stretched in time: the same path with t − t0 scaled by c and qd by 1/c, so velocities
    scale by exactly 1/c, accelerations by 1/c² and jerks by 1/c³; c the smallest that
    brings each ratio to `peak` of its limit. Positions do not change, so the position
    limits and collisions it passed still hold; the result is validated again. None when a
    fault is not a timing one, or the stretched trajectory still fails."""
    if report.ok or len(trajectory) < 2:
        return None
    if any(v.kind not in TIMING_KINDS for v in report.violations):
        return None
    factor = max(
        1.0,
        report.max_velocity_ratio / peak,
        math.sqrt(report.max_acceleration_ratio / peak),
        (report.max_jerk_ratio / peak) ** (1.0 / 3.0) if report.max_jerk_ratio else 1.0,
    )
    t0 = trajectory.t_start
    slowed = JointTrajectory(
        t0 + (trajectory.t - t0) * factor, trajectory.q, trajectory.qd / factor
    )
    again = validate_trajectory(
        arm, world, slowed, clearance=report.clearance, resolution=report.resolution
    )
    if not again.ok:
        return None
    return Stretch(slowed, factor, report, again)
