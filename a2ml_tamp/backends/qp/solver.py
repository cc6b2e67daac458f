"""The QP segment solver of eq. 7 (sec. 5.3.1): velocity-level IK of one complete segment.

At every control step (fixed rate 1/dt) it solves

    argmin_Q'  ½ ‖W (J Q' − Vᵗ)‖²  +  ½ λ ‖Q'‖²
    s.t.       f_min(Q) ≤ Q' ≤ f_max(Q)        (joint position and velocity limits)
               C_col Q' ≤ Δ'_max                (velocity dampers on the distances)

(footnote 5's standard form: H = JᵀWᵀWJ + λI, g = −JᵀWᵀW Vᵗ), with

- J = J_cs or J_tr (eq. 8) of the segment's space, at the current configuration;
- Vᵗ = V_ref(t) + K e(t): V_ref from the cosine profiles of the segment's primitives (eq. 9,
  `SegmentReference`, evaluated once on the step grid; where its configurations would take
  a wrist joint beyond its limits, O_w's reference is blended inside them over the whole
  segment, `within_wrist_limits`, instead of the QP braking against the limit mid-way) plus
  feedback on the state error e between the reference and the actual state (velocity-based
  kinematic control, ref. [55]: the real path converges to the planned one). e: positions
  x_ref − x [m], orientations the rotation vector of R_ref Rᵀ, θ_sw wrapped to (−π, π],
  θ_e plain [rad]; K = `gain` [1/s];
- W diagonal with the paper's schedule (`WeightSchedule`): path-constrained primitives
  constant, goal-directed ones equal at start and end and lower in between;
- f_min, f_max: for each joint, max(−q'_max, −κ_q (q̃ − q_min)) and min(q'_max,
  κ_q (q_max − q̃)), with q̃ the look-ahead of `qp_integration` and κ_q = `limit_gain`,
  κ_q·dt ≤ 1: no point of the trajectory can cross a limit, ever; intersected with
  q'_k ± q''_max dt (the arm's acceleration limits: the trapezoid rule's acceleration is
  constant on each step, so this bounds the validated curve's exactly), and towards a
  position limit |q'| ≤ √(2 · 0.8 q''_max · gap) so that every joint can brake before its
  limit; where the bounds still contradict, the position bound wins; q4's limits are
  tightened to keep a bent elbow off the straight arm (`elbow_off_straight`: at α = π the
  arm-plane normal l flips and θ_sw jumps by π; past it the elbow is hyperextended);
- dampers (Faverjon–Tournassoud, refs. [46, 53]): for every link–obstacle or self pair
  closer than `influence_distance`, ḋ = J_d Q' ≥ −κ_d max(d̃ − d_s, 0) (the rows
  C_col = −J_d, Δ'_max = κ_d max(d̃ − d_s, 0)), d̃ = d + ḋ_k·dt/2 the look-ahead distance,
  d_s = `safety_distance`, κ_d = `collision_gain`, κ_d·dt ≤ 1: a distance shrinks at most
  geometrically towards d_s and never below it (to first order); below d_s it may not
  shrink at all, so Q' = 0 is always feasible.

Q' is the joint velocity at the next sample, integrated by the trapezoid rule
(`qp_integration`), so the Hermite curve the validator checks is exactly the motion
integrated. The QP goes to the solver named by `solver` every step (`qp_solvers`); should
it report failure, that step's velocity is zero (always feasible; counted in
`stats["qp_failures"]`).

After the segment's T a settle phase (V_ref = 0, feedback only, at most `settle_time`)
lets the arm converge; it ends early once the state is within a tenth of the tolerances,
or once the arm has stopped (against a limit or an obstacle). Then the arm brakes to rest
at its acceleration limits. A segment whose tracking the acceleration bound clipped on
more than a tenth of its steps is solved again at a longer T (`_stretched_for_bells`:
eq. 9's accelerations scale as 1/T²), reported in `stats["bell_stretch"]`. The result is
REACHED when the end state is within `position_tolerance` [m] / `angle_tolerance` [rad] of
the reference end, STALLED otherwise (with the limits and
pairs it stopped against, and the residual per variable), TIMEOUT when the time budget ran
out, UNSAFE if the validator finds any violation (never returned as REACHED).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from time import perf_counter
from typing import Any, ClassVar

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.qp.integration import TrapezoidRecorder
from a2ml_tamp.backends.qp.kernel import check_solver_name, qp_backend
from a2ml_tamp.backends.qp.kinematics import (
    RESIDUAL_BLOCKS,
    elbow_off_straight,
    end_elbow_angle,
    reference_on_grid,
    residuals,
    space_kinematics,
)
from a2ml_tamp.backends.qp.result import (
    check_budget,
    check_number,
    check_start,
    conclude,
    within_tolerance,
)
from a2ml_tamp.backends.qp.weights import WeightSchedule
from a2ml_tamp.backends.qp.wrist_reference import within_wrist_limits
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import Segment, SegmentReference, Space, SpaceState
from a2ml_tamp.scene import CollisionWorld

SETTLE_FRACTION = 0.1
"""The settle phase ends once every residual is within this fraction of its tolerance."""
STOPPED_SPEED = 1e-3
"""[rad/s] Below this on every joint for `STOPPED_STEPS` steps, the arm has stopped."""
STOPPED_STEPS = 10
AT_LIMIT = 1e-3
"""[rad] A joint this close to a limit at the end is reported as stopped by it."""
NEAR_SAFETY = 2e-3
"""[m] A pair within d_s + this at the end is reported as what stopped the arm."""
_CLOCK_EVERY = 8  # steps between two looks at the clock
BRAKING_SHARE = 0.8
BELL_CLIPPED_SHARE = 0.1
"""Share of a segment's tracking steps at the acceleration bound above which T is stretched."""
BELL_STRETCH = 1.5
BELL_STRETCHES = 4
"""Share of a joint's acceleration limit its braking distance to a position limit assumes."""


@dataclass(frozen=True)
class QpSolver:
    """Eq. 7 for one complete segment, in either space (see the module docstring).

    dt [s] control step and sample period; gain K [1/s] of the state feedback; weights: a
    `WeightSchedule` (or a mapping of its fields); solver: a qpsolvers name ('proxqp',
    'daqp', 'osqp', ...); influence_distance, safety_distance [m] of the dampers;
    collision_gain κ_d and limit_gain κ_q [1/s] (each · dt ≤ 1); damping λ of the QP's
    regularisation; settle_time [s] the longest settle phase after T; position_tolerance
    [m] and angle_tolerance [rad] of REACHED.
    """

    name: ClassVar[str] = "qp"

    dt: float = 0.01
    gain: float = 10.0
    weights: WeightSchedule = field(default_factory=WeightSchedule)
    solver: str = "proxqp"
    influence_distance: float = 0.05
    safety_distance: float = 0.005
    collision_gain: float = 10.0
    limit_gain: float = 20.0
    damping: float = 1e-6
    settle_time: float = 1.0
    position_tolerance: float = 1e-3
    angle_tolerance: float = 1e-2

    def __post_init__(self) -> None:
        for name in (
            "dt",
            "gain",
            "influence_distance",
            "safety_distance",
            "collision_gain",
            "limit_gain",
            "damping",
            "position_tolerance",
            "angle_tolerance",
        ):
            object.__setattr__(self, name, check_number(getattr(self, name), name))
        object.__setattr__(
            self, "settle_time", check_number(self.settle_time, "settle_time", zero=True)
        )
        if isinstance(self.weights, Mapping):
            try:
                schedule = WeightSchedule(**self.weights)
            except TypeError:
                raise A2mlError(
                    f"weights takes path, goal, dip and variables; got {sorted(self.weights)}"
                ) from None
            object.__setattr__(self, "weights", schedule)
        elif not isinstance(self.weights, WeightSchedule):
            raise A2mlError(f"weights must be a WeightSchedule, got {self.weights!r}")
        if self.safety_distance >= self.influence_distance:
            raise A2mlError(
                f"safety_distance ({self.safety_distance} m) must be below influence_distance "
                f"({self.influence_distance} m)"
            )
        for name in ("gain", "collision_gain", "limit_gain"):
            if getattr(self, name) * self.dt > 1.0:
                raise A2mlError(
                    f"{name} · dt must be at most 1 (one step may close at most the whole "
                    f"gap), got {getattr(self, name)} · {self.dt}"
                )
        object.__setattr__(self, "solver", check_solver_name(self.solver))

    def supports(self, segment: Segment) -> bool:
        """Any complete segment, in either space."""
        return isinstance(segment, Segment) and segment.is_complete()

    def prefers(self, segment: Segment) -> bool:
        """A segment with a path constraint: the QP tracks its eq. 9 reference exactly."""
        return not segment.all_goal

    def solve(
        self,
        arm: Arm,
        world: CollisionWorld | None,
        segment: Segment,
        q_start: np.ndarray,
        *,
        time_budget: float,
        seed: int = 0,
    ) -> SegmentResult:
        """The joint trajectory of `segment` from `q_start` [rad] at the rate 1/dt. Steps stop
        when `time_budget` [s] is spent (TIMEOUT; the validation of what was computed still
        runs, a few ms). `world` None means no scene (self-collisions still count).
        Deterministic: `seed` is not used."""
        clock = perf_counter()
        deadline = clock + check_budget(time_budget)
        if not self.supports(segment):
            raise A2mlError("the QP solver needs a complete segment (every parameter known)")
        q_start = check_start(arm, q_start)
        world = CollisionWorld(arm) if world is None else world
        result = _Run(self, arm, world, segment, q_start, deadline).execute(clock)
        return self._stretched_for_bells(arm, world, segment, q_start, deadline, result)

    def _stretched_for_bells(
        self,
        arm: Arm,
        world: CollisionWorld,
        segment: Segment,
        q_start: np.ndarray,
        deadline: float,
        result: SegmentResult,
    ) -> SegmentResult:
        """The segment again at a longer T while the acceleration limits clip its motion.

        Where a step's velocity change meets q''_max dt the arm falls behind eq. 9's
        reference; the feedback K e then catches up in a second surge, and the speed has
        two bells or more. Eq. 9's accelerations scale as 1/T², so a segment whose
        tracking met the bound on more than `BELL_CLIPPED_SHARE` of its steps is solved
        again at T × `BELL_STRETCH`, × its square, … (at most `BELL_STRETCHES` times,
        within the budget); the first run that meets the bound on at most that share is
        returned, with its factor in `stats["stretched_by"]` and the reason in
        `stats["bell_stretch"]` and its message. If none does, what clips is not the
        bells' pace (a damper, a joint braking at a limit) and the segment keeps its T.
        (A binding velocity limit is left to the weights of sec. 5.3.1, which decide what
        gives way.)"""
        share = float(result.stats.get("acceleration_bound_share", 0.0))
        if share <= BELL_CLIPPED_SHARE or result.status is not SegmentStatus.REACHED:
            return result
        factor = 1.0
        duration = float(segment.duration)  # type: ignore[arg-type]
        for _ in range(BELL_STRETCHES):
            if perf_counter() > deadline:
                break
            factor *= BELL_STRETCH
            longer = segment.with_duration(duration * factor)
            retry = _Run(self, arm, world, longer, q_start, deadline).execute(perf_counter())
            if retry.status is not SegmentStatus.REACHED:
                break
            if float(retry.stats.get("acceleration_bound_share", 0.0)) > BELL_CLIPPED_SHARE:
                continue
            why = (
                f"T stretched by {factor:.3g} to {duration * factor:.2f} s: the acceleration "
                f"limits clipped {100 * share:.0f} % of the steps at "
                f"T = {duration:.2f} s"
            )
            stats = {
                **retry.stats,
                "stretched_by": factor * float(retry.stats.get("stretched_by", 1.0)),
                "bell_stretch": why,
            }
            return dataclasses.replace(retry, stats=stats, message=f"{retry.message}; {why}")
        return result


class _Run:
    """One solve: everything built once for the segment, then the step loop."""

    def __init__(
        self,
        options: QpSolver,
        arm: Arm,
        world: CollisionWorld,
        segment: Segment,
        q_start: np.ndarray,
        deadline: float,
    ) -> None:
        self.options, self.arm, self.world, self.segment = options, arm, world, segment
        self.deadline = deadline
        self.space = segment.space
        dt = options.dt
        duration = float(segment.duration)  # type: ignore[arg-type]
        self.track_steps = max(1, math.ceil(duration / dt - 1e-9))
        self.settle_steps = math.ceil(options.settle_time / dt - 1e-9)
        times = dt * np.arange(self.track_steps + 1)
        reference = SegmentReference(segment, SpaceState.from_states(*arm.states(q_start)))
        states, velocities = reference_on_grid(reference, times)
        replanned = within_wrist_limits(
            arm, self.space, states, velocities, q_start, times, duration
        )
        self.wrist_blend: dict[str, float] = {}
        if replanned is not None:  # O_w's reference kept within the wrist joints' limits
            states, velocities, self.wrist_blend = replanned
        self.states = states.tolist()
        self.velocities = velocities.tolist()
        self.end_state = reference_on_grid(reference, np.array([duration]))[0][0].tolist()
        # the joint limits, q4's tightened to keep the elbow off the straight arm
        self.limits = np.stack([arm.lower, arm.upper])
        low, high = elbow_off_straight(
            arm, float(q_start[3]), end_elbow_angle(arm, self.space, self.end_state)
        )
        self.limits[0, 3] = max(self.limits[0, 3], low)
        self.limits[1, 3] = min(self.limits[1, 3], high)
        self.weights = options.weights.weights(segment, times).tolist()
        # eq. 7 as least squares: rows 0–6 of `system` hold W J (written by the kinematics),
        # rows 7–13 √λ I, so that H = systemᵀ system = JᵀWᵀWJ + λI (footnote 5, damped)
        self.system = np.zeros((14, 7))
        self.system[7:14] = math.sqrt(options.damping) * np.eye(7)
        self.kinematics = space_kinematics(arm, self.space, self.system[0:7])
        self.backend = qp_backend(options.solver, 7, len(world.pairs))
        braking = math.ceil(float(np.max(arm.velocity_limit / arm.acceleration_limit)) / dt) + 2
        self.recorder = TrapezoidRecorder(
            q_start, dt, self.track_steps + self.settle_steps + 1 + braking
        )
        self.watch_pairs = len(world.pairs) > 0

    def execute(self, clock: float) -> SegmentResult:
        """The control loop of eq. 7 from `clock`: one QP per step, tracking the reference
        and then settling on the segment's end, concluded as a SegmentResult.

        Long because it is the QP step loop: every buffer is hoisted into a local once and
        each step updates them in place; split into per-step calls, it would pay Python's
        call and attribute cost on every one of thousands of steps."""
        options, arm, recorder = self.options, self.arm, self.recorder
        kinematics, backend, world = self.kinematics, self.backend, self.world
        gain = options.gain
        influence, safety = options.influence_distance, options.safety_distance
        kappa_d, kappa_q = options.collision_gain, options.limit_gain
        system = self.system
        system_t, weighted_t = system.T, system[0:7].T
        hessian, linear, target = np.empty((7, 7)), np.empty(7), np.empty(7)
        # f_min(Q), f_max(Q) = clip(κ_q (limits − q̃), −q'_max, q'_max), written straight into
        # the solver's box
        limits = self.limits
        speed = np.array(arm.velocity_limit, dtype=float)
        negative_speed = -speed
        change = np.asarray(arm.acceleration_limit, dtype=float) * options.dt
        clipped_change, clipped = (1.0 - 1e-6) * change, 0
        reach_lower, reach_upper = np.empty(7), np.empty(7)
        box_lower, box_upper = np.empty(7), np.empty(7)
        braking = np.empty((2, 7))
        braking_gain = 2.0 * BRAKING_SHARE * np.asarray(arm.acceleration_limit, dtype=float)
        gaps = np.empty((2, 7))
        gap_lower, gap_upper = gaps[0], gaps[1]
        lower, upper = backend.box[0], backend.box[1]
        zero = np.zeros(7)
        zero_velocity = [0.0] * 7
        track, settle = self.track_steps, self.settle_steps
        end_weights = self.weights[track]
        position_tol = options.position_tolerance * SETTLE_FRACTION
        angle_tol = options.angle_tolerance * SETTLE_FRACTION
        step_total, step_max, rows_total, rows_max = 0.0, 0.0, 0, 0
        still, timed_out, settled, steps = 0, False, 0, 0
        errors: list[list[float]] = []
        states, velocities, weights = self.states, self.velocities, self.weights
        watch_pairs, deadline = self.watch_pairs, self.deadline
        q = recorder.q
        hat = self.space is Space.HAT
        held_l: tuple[float, float, float] | None = None
        for k in range(track + settle):
            started = perf_counter()
            if k % _CLOCK_EVERY == 0 and started > deadline:
                timed_out = True
                break
            if k < track:
                reference, v_ref, w = states[k], velocities[k + 1], weights[k + 1]
            else:
                reference, v_ref, w = self.end_state, zero_velocity, end_weights
            kinematics.update(q, w)  # system[0:7] = W J
            if hat:
                held_l = _hold_arm_plane_normal(kinematics, held_l)
            error = kinematics.error(reference)
            if k >= track:
                if within_tolerance(residuals(self.space, error), position_tol, angle_tol):
                    break
                settled += 1
            errors.append(error)
            # g = −(WJ)ᵀ W Vᵗ with Vᵗ = V_ref + K e (velocity-based kinematic control)
            target[:] = [-wi * (vi + gain * ei) for wi, vi, ei in zip(w, v_ref, error, strict=True)]
            weighted_t.dot(target, out=linear)
            system_t.dot(system, out=hessian)
            np.subtract(limits, recorder.lookahead, out=gaps)
            gaps *= kappa_q
            np.maximum(gap_lower, negative_speed, out=lower)
            np.minimum(gap_upper, speed, out=upper)
            # |q'_{k+1} − q'_k| ≤ a_max dt: the trapezoid rule's acceleration is constant on
            # a step, so this bounds the Hermite curve's exactly; where it contradicts the
            # position/velocity box (a joint braking at a limit), the box wins
            # a joint must be able to brake to rest before its limit at the acceleration
            # limit: |q'| ≤ √(2 a_brake gap) towards it (a_brake = BRAKING_SHARE × a_max)
            np.subtract(limits, recorder.lookahead, out=braking)
            np.abs(braking, out=braking)
            braking *= braking_gain
            np.sqrt(braking, out=braking)
            np.maximum(lower, -braking[0], out=lower)
            np.minimum(upper, braking[1], out=upper)
            box_lower[:], box_upper[:] = lower, upper
            np.subtract(recorder.qd, change, out=reach_lower)
            np.add(recorder.qd, change, out=reach_upper)
            np.maximum(lower, reach_lower, out=reach_lower)
            np.minimum(upper, reach_upper, out=reach_upper)
            feasible = reach_lower <= reach_upper
            np.copyto(lower, reach_lower, where=feasible)
            np.copyto(upper, reach_upper, where=feasible)
            rows = bound = None
            if watch_pairs:
                distance, rate, _ = world.distance_rows(q, influence)
                count = distance.shape[0]
                if count:
                    # ḋ ≥ −κ_d max(d̃ − d_s, 0) with d̃ = d + ḋ_k dt/2
                    bound = rate.dot(recorder.half_step)
                    bound += distance
                    bound -= safety
                    bound *= -kappa_d
                    np.minimum(bound, 0.0, out=bound)
                    rows = rate
                    rows_total += count
                    if count > rows_max:
                        rows_max = count
            solution = backend.solve(hessian, linear, rows, bound)
            if solution is None and rows is not None:
                # the dampers cannot be met within one step's velocity change (the arm
                # moves too fast towards a body to stop in time): safety first, the
                # acceleration bound gives way for this step (the validator reports it)
                lower[:], upper[:] = box_lower, box_upper
                solution = backend.solve(hessian, linear, rows, bound)
            velocity = recorder.slot()
            np.minimum(zero if solution is None else solution, upper, out=velocity)
            np.maximum(velocity, lower, out=velocity)
            if k < track and np.any(np.abs(velocity - recorder.qd) >= clipped_change):
                clipped += 1
            q = recorder.advance()
            steps += 1
            if k >= track:
                still = still + 1 if np.max(np.abs(velocity)) < STOPPED_SPEED else 0
                if still >= STOPPED_STEPS:
                    break
            elapsed = perf_counter() - started
            step_total += elapsed
            if elapsed > step_max:
                step_max = elapsed
        recorder.stop(arm.acceleration_limit)
        self.clipped_share = clipped / max(1, min(steps, track))
        return self._conclude(
            clock, steps, settled, step_total, step_max, rows_total, rows_max, errors, timed_out
        )

    def _conclude(
        self,
        clock: float,
        steps: int,
        settled: int,
        step_total: float,
        step_max: float,
        rows_total: int,
        rows_max: int,
        errors: list[list[float]],
        timed_out: bool,
    ) -> SegmentResult:
        options, arm, world, recorder = self.options, self.arm, self.world, self.recorder
        kinematics = self.kinematics
        kinematics.update(recorder.q)
        final_error = kinematics.error(self.end_state)
        tracking = np.asarray(errors[: self.track_steps]) if errors else np.zeros((0, 7))
        stats: dict[str, Any] = {
            "solver": options.solver,
            "space": self.space.value,
            "steps": steps,
            "settle_steps": settled,
            "samples": recorder.count,
            "mean_step_us": 1e6 * step_total / max(steps, 1),
            "max_step_us": 1e6 * step_max,
            "mean_collision_rows": rows_total / max(steps, 1),
            "max_collision_rows": rows_max,
            "qp_failures": self.backend.failures,
            "max_tracking_error": _max_errors(self.space, tracking),
            "acceleration_bound_share": self.clipped_share,
            "wrist_reference_blend": self.wrist_blend,
            "solve_s": perf_counter() - clock,
        }
        return conclude(
            arm,
            world,
            recorder,
            backend=self.options.name,
            final=residuals(self.space, final_error),
            position_tolerance=options.position_tolerance,
            angle_tolerance=options.angle_tolerance,
            stats=stats,
            stalled_because=self._what_stopped(),
            timed_out=timed_out,
            stretch_for_timing=True,
        )

    def _what_stopped(self) -> str:
        """The joint limits and collision pairs the arm ended against."""
        arm, q = self.arm, self.recorder.q
        reasons = []
        for name, value, lo, hi in zip(arm.joint_names, q, arm.lower, arm.upper, strict=True):
            if value - lo < AT_LIMIT:
                reasons.append(f"{name} at its lower limit {lo:.4g} rad")
            elif hi - value < AT_LIMIT:
                reasons.append(f"{name} at its upper limit {hi:.4g} rad")
        elbow = float(q[3])
        if min(elbow - self.limits[0, 3], self.limits[1, 3] - elbow) < AT_LIMIT and not (
            min(elbow - arm.lower[3], arm.upper[3] - elbow) < AT_LIMIT
        ):
            reasons.append(
                f"the elbow held off the straight arm (α = {arm.pose(q).alpha:.3f} rad, "
                "where the arm-plane normal l flips)"
            )
        if self.watch_pairs:
            near = self.options.safety_distance + NEAR_SAFETY
            distance, _, pairs = self.world.distance_rows(q, near)
            for d, pair in zip(distance.tolist(), pairs, strict=True):
                reasons.append(f"{pair} at {1e3 * d:.2f} mm")
        return "; ".join(reasons) if reasons else "no limit or obstacle binds: a local minimum"


def _hold_arm_plane_normal(
    kinematics: Any, previous: tuple[float, float, float] | None
) -> tuple[float, float, float]:
    """The HAT state's arm-plane normal l held continuous through α = π (the arm straight).

    l = ±z_4 with the sign of sin ψ (`arm.evaluator`): where the elbow passes straight, l
    flips, O_s = [r, l, r × l] turns by π about r and θ_sw jumps, and the joints would chase
    it. l cannot turn by more than a right angle in one control step, so a step where it
    points against its previous value is that flip: l (and r × l) keep their previous
    sense, α continues beyond π (2π − |ψ|) and θ_e's Jacobian row changes sign with l —
    one continuous chart through the singularity. Returns the l used."""
    state = kinematics.state
    current = (state[1], state[4], state[7])
    if previous is None or (
        current[0] * previous[0] + current[1] * previous[1] + current[2] * previous[2] >= 0.0
    ):
        return current
    for i in (1, 4, 7, 2, 5, 8):  # l and r × l: the 2nd and 3rd columns of O_s
        state[i] = -state[i]
    state[9] = 2.0 * math.pi - state[9]
    kinematics.jacobian[3, 3] = -kinematics.jacobian[3, 3]
    return (state[1], state[4], state[7])


def _max_errors(space: Space, tracking: np.ndarray) -> dict[str, float]:
    """The largest error per variable [m or rad] over the tracking phase."""
    if tracking.shape[0] == 0:
        return {variable.symbol: 0.0 for variable, _ in RESIDUAL_BLOCKS[space]}
    return {
        variable.symbol: float(np.sqrt((tracking[:, rows] ** 2).sum(axis=1)).max())
        for variable, rows in RESIDUAL_BLOCKS[space]
    }
