"""A sampled joint path made into a trajectory a robot can follow: a smooth path through the
planner's waypoints, timed with eq. 9's one bell at the shortest duration within the joint
velocity and acceleration limits.

1. **Smooth path** (`smooth_path`): scipy's `CubicSpline` (not-a-knot) through the waypoints
   (after OMPL's simplifier), parametrised by centripetal chord length (Lee 1989, which does
   not overshoot near sharp turns as chord length does). The spline is checked with the
   planner's own state check at configurations dense enough that no point of the arm moves
   more than `resolution` between two checks (the validator's bound: the motion radii times
   the largest joint steps). Where a piece fails, the polyline's midpoints are added there
   as waypoints and the spline fitted again (it hugs the checked polyline more closely),
   up to `MAX_REFITS` times; then None (the caller keeps the polyline).
2. **One bell** (`bell_timed`): the path is re-parametrised by s ∈ [0, 1], a mix of the
   wrist's and the joints' arc-length fractions (`WRIST_SHARE`: mostly the wrist's, so the
   wrist speed — the likeness rule's measure — follows the bell; the joints' share keeps s
   strictly increasing where the wrist stands still), and timed with eq. 9's cosine profile
   s = σ(t / T). With q_s, q_ss the path's derivatives in s, q̇ = q_s σ' / T and
   q̈ = (q_ss σ'² + q_s σ'') / T², so the shortest T within a fraction of the velocity and
   acceleration limits follows in closed form from their maxima over a dense grid of τ.
3. **Time-optimal reference** (`time_optimal_duration`): toppra (TOPP-RA, Pham & Pham 2018)
   on the same path and limits gives the shortest duration any timing could have; the
   bell's duration is reported beside it (the price of one bell).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.signal import find_peaks

from a2ml_tamp.arm import Arm
from a2ml_tamp.motion.kinematic_series import PEAK_PROMINENCE
from a2ml_tamp.trajectory import JointTrajectory

MAX_REFITS = 4
"""Refits of the spline with more waypoints where a piece fails the state check."""
WRIST_SHARES = (0.95, 0.8, 0.6, 0.3, 0.0)
"""Candidate weights of the wrist's arc-length fraction in the bell's path parameter s (the
joints' have the rest), most wrist-like first; 1.0 would make the wrist speed exactly the
bell but let the joints race wherever the wrist barely moves."""
SHARE_SLOWDOWN = 1.5
"""Without a unimodal candidate, the most wrist-like share at most this factor slower than
the fastest share's is taken."""
UNIMODAL_SLOWDOWN = 3.0
"""The fastest share whose wrist speed is one bell (`wrist_peaks`) is taken when it is at
most this factor slower than the fastest share's."""
MIN_WRIST_TRAVEL = 0.01
"""[m] below this wrist travel the path parameter is the joints' arc length alone."""
GRID = 2000
"""Points of the dense grid of τ (the maxima of the derivatives)."""
PARAMETER_POINTS = 200
"""Configurations the path in s is fitted through (FK at each)."""


@dataclass(frozen=True)
class BellTiming:
    """A timed path: the trajectory, its duration T [s], what set T ("nominal", "velocity",
    "acceleration"), the largest velocity and acceleration ratios of the planned curve, and
    the wrist's share of the path parameter."""

    trajectory: JointTrajectory
    duration: float
    bound: str
    velocity_ratio: float
    acceleration_ratio: float
    wrist_share: float
    parameter: np.ndarray
    """The spline's own parameter u ∈ [0, 1] at each sample."""


def _centripetal(points: np.ndarray) -> np.ndarray:
    steps = np.sqrt(np.linalg.norm(np.diff(points, axis=0), axis=1))
    u = np.concatenate([[0.0], np.cumsum(steps)])
    return u / u[-1]


def _distinct(points: Sequence[np.ndarray]) -> np.ndarray:
    array = np.asarray(points, dtype=float)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(array, axis=0), axis=1) > 1e-9])
    return array[keep]


class BoundedCheck:
    """A state check in two parts: joint bounds, which `failing_pieces` tests for all its
    states at once, and the rest (`rest`, e.g. the collision check), asked only of the
    states within them. Called on one state, it is the whole check. With `along`, the
    rest of a sequence of states in order at once (whether each passes `rest`, by
    conservative advancement: `CollisionWorld.clear_along`; with its second argument, the
    states after the first that fails may be reported failing unchecked)."""

    def __init__(
        self,
        lower: np.ndarray,
        upper: np.ndarray,
        rest: Callable[[np.ndarray], bool],
        along: Callable[[np.ndarray, bool], np.ndarray] | None = None,
    ) -> None:
        self.lower, self.upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
        self.rest, self.along = rest, along

    def within(self, states: np.ndarray) -> np.ndarray:
        """Whether each row of `states` (n, dof) lies within the bounds."""
        return np.all((states >= self.lower) & (states <= self.upper), axis=1)

    def __call__(self, q: np.ndarray) -> bool:
        return bool(self.within(np.asarray(q, dtype=float)[None])[0]) and self.rest(q)


PROBE_POINTS = 33
"""Points per spline piece its largest point speed is estimated at."""


def _piece_states(
    spline: CubicSpline, knots: np.ndarray, radii: np.ndarray, resolution: float
) -> tuple[np.ndarray, np.ndarray]:
    """The states the state check of every piece [knots[k], knots[k+1]] looks at (its end,
    not its start, and dense enough that no point moves more than `resolution` between two),
    all pieces' in order, and the index where each piece's begin (one more: the end)."""
    knots = np.asarray(knots, dtype=float)
    widths = np.diff(knots)
    fractions = np.linspace(0.0, 1.0, PROBE_POINTS)
    probe = knots[:-1, None] + widths[:, None] * fractions  # (pieces, PROBE_POINTS)
    speed = np.abs(spline.derivative()(probe.ravel())) @ radii  # [m] per unit of u
    rate = speed.reshape(probe.shape).max(axis=1)
    reach = rate * widths * 1.1  # margin for the probe's coarseness
    counts = np.maximum(2, np.ceil(reach / resolution).astype(int) + 1) - 1
    starts = np.concatenate([[0], np.cumsum(counts)])
    u = np.concatenate(
        [knots[k] + widths[k] * np.arange(1, n + 1) / n for k, n in enumerate(counts.tolist())]
    )
    u[starts[1:] - 1] = knots[1:]  # each piece's end exactly at its knot
    return np.asarray(spline(u)), starts


def failing_pieces(
    spline: CubicSpline,
    knots: np.ndarray,
    state_is_valid: Callable[[np.ndarray], bool],
    radii: np.ndarray,
    resolution: float,
    first_only: bool = False,
) -> list[int]:
    """The indices k of the spline pieces [knots[k], knots[k+1]] that fail the state check
    (checked no coarser than `resolution` of point motion); with `first_only`, the first of
    them only (the later pieces are not checked). A `BoundedCheck` has its bounds tested
    for every state at once, its `rest` asked of those within them."""
    states, starts = _piece_states(spline, knots, radii, resolution)
    check = state_is_valid
    passed: np.ndarray | None = None  # every state's result, where known at once
    if isinstance(state_is_valid, BoundedCheck):
        within = state_is_valid.within(states)
        check = state_is_valid.rest
        if state_is_valid.along is not None:
            passed = within & state_is_valid.along(states, first_only)
    else:
        within = np.ones(len(states), dtype=bool)
    failing = []
    for k in range(len(knots) - 1):
        a, b = int(starts[k]), int(starts[k + 1])
        if passed is not None:
            fails = not passed[a:b].all()
        else:
            fails = not within[a:b].all() or not all(check(q) for q in states[a:b])
        if fails:
            failing.append(k)
            if first_only:
                break
    return failing


def smooth_path(
    waypoints: Sequence[np.ndarray],
    state_is_valid: Callable[[np.ndarray], bool],
    radii: np.ndarray,
    resolution: float,
) -> CubicSpline | None:
    """The spline path through `waypoints` that passes `state_is_valid` everywhere (module
    docstring, step 1), with its parameter u ∈ [0, 1]; None when none was found."""
    points = _distinct(waypoints)
    if len(points) < 2:
        return None
    for _ in range(MAX_REFITS + 1):
        if len(points) == 2:  # a straight motion: the planner checked it already
            return CubicSpline([0.0, 1.0], points, axis=0, bc_type="natural")
        knots = _centripetal(points)
        spline = CubicSpline(knots, points, axis=0)
        failing = failing_pieces(spline, knots, state_is_valid, radii, resolution)
        if not failing:
            return spline
        refined = [points[0]]
        for k in range(len(points) - 1):
            if k in failing or k - 1 in failing or k + 1 in failing:
                refined.append(0.5 * (points[k] + points[k + 1]))
            refined.append(points[k + 1])
        points = np.asarray(refined)
    return None


def _bell_parameter(
    arm: Arm, spline: CubicSpline
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """`PARAMETER_POINTS` configurations q of the u-spline with their joints' and wrist's
    arc-length fractions (FK at each; the wrist's is the joints' when it barely moves), and
    the wrist's arc length [m] along them."""
    u = np.linspace(0.0, 1.0, PARAMETER_POINTS)
    q = spline(u)
    joint_length = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
    wrist = arm.cpsa_along(q)[0]
    wrist_length = np.concatenate(
        [[0.0], np.cumsum(np.linalg.norm(np.diff(wrist, axis=0), axis=1))]
    )
    joints = joint_length / joint_length[-1]
    if wrist_length[-1] < MIN_WRIST_TRAVEL:
        return q, joints, joints, wrist_length
    return q, joints, wrist_length / wrist_length[-1], wrist_length


def wrist_peaks(s: np.ndarray, wrist_length: np.ndarray) -> int:
    """The peaks of the wrist speed of the bell timing along the path parameter s (the
    likeness rule: prominence ≥ `PEAK_PROMINENCE` of the highest, zero speed before and
    after; scipy's `find_peaks`). The speed's shape does not depend on T:
    |P_w'| = |dP_w/ds| σ'(τ) / T, |dP_w/ds| from the wrist's arc length per step of s."""
    keep = np.diff(s) > 1e-12
    middle = 0.5 * (s[:-1] + s[1:])[keep]
    rate = (np.diff(wrist_length)[keep]) / np.diff(s)[keep]
    tau = np.linspace(0.0, 1.0, GRID // 4)
    phase = 2.0 * math.pi * tau
    sigma = tau - np.sin(phase) / (2.0 * math.pi)
    speed = np.interp(sigma, middle, rate) * (1.0 - np.cos(phase))
    top = float(np.max(speed))
    if not top > 0.0:
        return 0
    padded = np.concatenate([[0.0], speed, [0.0]])
    peaks, _ = find_peaks(padded, prominence=PEAK_PROMINENCE * top)
    return len(peaks)


def _path_in(q: np.ndarray, s: np.ndarray) -> CubicSpline:
    keep = np.concatenate([[True], np.diff(s) > 1e-12])
    return CubicSpline(s[keep], q[keep], axis=0)


def _shortest_bell(
    arm: Arm, path: CubicSpline, limit_fraction: float
) -> tuple[float, float, float, float]:
    """(T_velocity, T_acceleration, speed, push) of `path` timed by eq. 9's bell: the
    shortest T within `limit_fraction` of the velocity / acceleration limits, and the
    largest ratios × T and × T²."""
    first, second = path.derivative(1), path.derivative(2)
    tau = np.linspace(0.0, 1.0, GRID)
    phase = 2.0 * math.pi * tau
    sigma = tau - np.sin(phase) / (2.0 * math.pi)
    rate = 1.0 - np.cos(phase)  # dσ/dτ
    curvature = 2.0 * math.pi * np.sin(phase)  # d²σ/dτ²
    q_s, q_ss = first(sigma), second(sigma)
    speed = float(np.max(np.abs(q_s * rate[:, None]) / arm.velocity_limit))  # × 1/T
    push = float(
        np.max(
            np.abs(q_ss * (rate**2)[:, None] + q_s * curvature[:, None]) / arm.acceleration_limit
        )
    )  # × 1/T²
    return speed / limit_fraction, math.sqrt(push / limit_fraction), speed, push


def bell_timed(
    arm: Arm,
    spline: CubicSpline,
    nominal: float,
    dt: float,
    limit_fraction: float,
) -> BellTiming:
    """The path `spline` timed with eq. 9's bell (module docstring, step 2): the shortest
    T ≥ `nominal` at which every joint stays within `limit_fraction` of its velocity and
    acceleration limits; samples every ≤ `dt` seconds (exact velocities).

    The wrist's share of the path parameter is, of `WRIST_SHARES`, the fastest whose wrist
    speed has one bell (within `UNIMODAL_SLOWDOWN` of the fastest share's T), else the most
    wrist-like within `SHARE_SLOWDOWN` (a wrist that follows the bell exactly can make the
    joints race where it barely moves)."""
    q, joints, wrist, wrist_length = _bell_parameter(arm, spline)
    u_grid = np.linspace(0.0, 1.0, PARAMETER_POINTS)
    candidates = []
    for share in WRIST_SHARES:
        s = share * wrist + (1.0 - share) * joints
        path = _path_in(q, s)
        by_velocity, by_acceleration, speed, push = _shortest_bell(arm, path, limit_fraction)
        duration = max(nominal, by_velocity, by_acceleration, 4 * dt)
        peaks = wrist_peaks(s, wrist_length)
        candidates.append(
            (duration, share, path, by_velocity, by_acceleration, speed, push, peaks, s)
        )
        if np.array_equal(wrist, joints):
            break
    fastest = min(c[0] for c in candidates)
    unimodal = [c for c in candidates if c[7] <= 1 and c[0] <= UNIMODAL_SLOWDOWN * fastest]
    chosen = (
        min(unimodal, key=lambda c: c[0])
        if unimodal
        else next(c for c in candidates if c[0] <= SHARE_SLOWDOWN * fastest)
    )
    duration, share, path, by_velocity, by_acceleration, speed, push, _, s_grid = chosen
    bound = "nominal"
    if duration == by_velocity:
        bound = "velocity"
    elif duration == by_acceleration:
        bound = "acceleration"
    trajectory, sigma_t = _sampled(path, duration, dt, spline(0.0), spline(1.0))
    return BellTiming(
        trajectory,
        duration,
        bound,
        speed / duration,
        push / duration**2,
        share,
        np.interp(sigma_t, s_grid, u_grid),
    )


def _sampled(
    path: CubicSpline, duration: float, dt: float, start: np.ndarray, end: np.ndarray
) -> tuple[JointTrajectory, np.ndarray]:
    """`path` (in its progress s) timed by eq. 9's s = σ(t / T) over `duration`, sampled
    every ≤ `dt` seconds with exact velocities, from `start` to `end` at rest; and σ at
    each sample."""
    first = path.derivative(1)
    count = max(5, math.ceil(duration / dt) + 1)
    times = np.linspace(0.0, duration, count)
    tau_t = times / duration
    phase_t = 2.0 * math.pi * tau_t
    sigma_t = np.clip(tau_t - np.sin(phase_t) / (2.0 * math.pi), 0.0, 1.0)
    positions = path(sigma_t)
    velocities = first(sigma_t) * ((1.0 - np.cos(phase_t)) / duration)[:, None]
    positions[0], positions[-1] = start, end
    velocities[0] = velocities[-1] = 0.0
    return JointTrajectory(times, positions, velocities), sigma_t


def progress_timed(
    arm: Arm,
    path: CubicSpline,
    nominal: float,
    dt: float,
    limit_fraction: float,
    ends: tuple[np.ndarray, np.ndarray] | None = None,
) -> BellTiming:
    """A path whose own parameter s ∈ [0, 1] is already the progress every variable should
    follow (`corridor_path`) timed with eq. 9's s = σ(t / T) at the shortest T ≥ `nominal`
    within `limit_fraction` of the velocity and acceleration limits (module docstring,
    step 2, without the choice of a parameter). `ends`: the exact first and last samples
    (the path's knots; a cubic spline evaluated at its last knot may differ from it in the
    last bit), else path(0) and path(1)."""
    by_velocity, by_acceleration, speed, push = _shortest_bell(arm, path, limit_fraction)
    duration = max(nominal, by_velocity, by_acceleration, 4 * dt)
    bound = "nominal"
    if duration == by_velocity:
        bound = "velocity"
    elif duration == by_acceleration:
        bound = "acceleration"
    start, end = (path(0.0), path(1.0)) if ends is None else ends
    trajectory, sigma_t = _sampled(path, duration, dt, start, end)
    return BellTiming(
        trajectory, duration, bound, speed / duration, push / duration**2, 1.0, sigma_t
    )


def time_optimal_duration(arm: Arm, spline: CubicSpline) -> float | None:
    """The shortest duration [s] of any timing of the path within the joint velocity and
    acceleration limits (toppra's TOPP-RA, from rest to rest); None when toppra fails."""
    import toppra
    import toppra.algorithm as algorithm
    import toppra.constraint as constraint

    knots = np.asarray(spline.x)
    path = toppra.SplineInterpolator(knots, spline(knots))
    velocity = np.column_stack([-arm.velocity_limit, arm.velocity_limit])
    acceleration = np.column_stack([-arm.acceleration_limit, arm.acceleration_limit])
    problem = algorithm.TOPPRA(
        [
            constraint.JointVelocityConstraint(velocity),
            constraint.JointAccelerationConstraint(acceleration),
        ],
        path,
        gridpoints=np.linspace(0.0, float(knots[-1]), 101),
        parametrizer="ParametrizeConstAccel",
    )
    trajectory = problem.compute_trajectory()
    return None if trajectory is None else float(trajectory.duration)
