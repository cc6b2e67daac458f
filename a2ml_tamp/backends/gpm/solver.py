"""The gradient projection method (GPM), the paper's baseline of sec. 6.3 (eqs. 15–16).

    Q' = J⁺ X' + k (I − J⁺ J) ∇H(Q),     H(Q) = −(Q − Q̄)ᵀ (Q − Q̄),  ∇H = −2 (Q − Q̄)   (15, 16)

J is the 6×7 Jacobian [J_w; J_hand] of the wrist centre's position and the hand's
orientation, J⁺ its Moore–Penrose pseudoinverse, Q̄ the median joint angles (the middle of
each joint's range) and k = 10 [1/s] the paper's gain. X' is the Cartesian reference
velocity of the wrist: P_w' and the angular velocity of O_w from a CPSA segment's
reference (eq. 9; θ_sw is ignored, as the paper says the GPM cannot control it), plus the
same state feedback the QP uses (K e, K = `gain`), so that the wrist converges to its path.
An explicit wrist path (`WristPath`, e.g. fig. 12's semi-elliptic detours) is tracked by
`track`.

The GPM enforces neither joint limits nor velocity limits nor collisions: that is the
point of the comparison. Its trajectory is integrated like the QP's (trapezoid rule, see
`qp_result`) and checked by the validator; a violation makes the result UNSAFE, with the
validator's first violation in the message and `stats["limit_excess"]` giving, per joint,
how far [rad] it went beyond its limits (what figs. 10–12 show). Otherwise the result is
REACHED when P_w and O_w end within tolerance (θ_sw is reported, not judged), STALLED if not.
Near a singularity J⁺ explodes; once a joint would exceed 100× its velocity limit the
integration stops there (`stats["diverged"]`), and what was integrated is reported.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from time import perf_counter
from typing import Any, ClassVar

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult
from a2ml_tamp.backends.gpm.path import WristPath
from a2ml_tamp.backends.qp.integration import TrapezoidRecorder
from a2ml_tamp.backends.qp.kinematics import reference_on_grid, residuals, space_kinematics
from a2ml_tamp.backends.qp.result import (
    check_budget,
    check_number,
    check_start,
    conclude,
    within_tolerance,
)
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import Segment, SegmentReference, Space, SpaceState, StateVariable
from a2ml_tamp.scene import CollisionWorld

_SWIVEL = StateVariable.THETA_SW.symbol
_SETTLE_FRACTION = 0.1
_CLOCK_EVERY = 8
_STOPPED_SPEED = 1e-3  # [rad/s]
_STOPPED_STEPS = 10
_DIVERGED = 100.0
"""Integration stops once a joint would move faster than this many times its velocity limit
(J⁺ near a singularity): the motion so far is reported, UNSAFE."""


@dataclass(frozen=True)
class GpmSolver:
    """Eqs. 15–16 for a CPSA segment or an explicit wrist path (see the module docstring).

    k [1/s] the null-space gain of eq. 15 (the paper's 10); dt [s] the control step and
    sample period; gain K [1/s] of the wrist feedback; settle_time [s] the longest settle
    phase after the motion; position_tolerance [m], angle_tolerance [rad] of REACHED.
    """

    name: ClassVar[str] = "gpm"

    k: float = 10.0
    dt: float = 0.01
    gain: float = 10.0
    settle_time: float = 1.0
    position_tolerance: float = 1e-3
    angle_tolerance: float = 1e-2

    def __post_init__(self) -> None:
        for name in ("dt", "position_tolerance", "angle_tolerance"):
            object.__setattr__(self, name, check_number(getattr(self, name), name))
        for name in ("k", "gain", "settle_time"):
            object.__setattr__(self, name, check_number(getattr(self, name), name, zero=True))
        if self.gain * self.dt > 1.0:
            raise A2mlError(f"gain · dt must be at most 1, got {self.gain} · {self.dt}")

    def supports(self, segment: Segment) -> bool:
        """A complete CPSA segment (the GPM tracks P_w and O_w)."""
        return (
            isinstance(segment, Segment) and segment.is_complete() and segment.space is Space.CPSA
        )

    def prefers(self, segment: Segment) -> bool:
        """None: the GPM is a baseline for comparison (sec. 6)."""
        return False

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
        """The GPM's joint trajectory for the wrist reference of `segment` (its P_w and O_w,
        eq. 9) from `q_start` [rad]. `world` None: no scene. `seed` is not used."""
        clock = perf_counter()
        deadline = clock + check_budget(time_budget)
        if not self.supports(segment):
            raise A2mlError("the GPM baseline needs a complete CPSA segment")
        q_start = check_start(arm, q_start)
        duration = float(segment.duration)  # type: ignore[arg-type]
        times = self.dt * np.arange(_steps(duration, self.dt) + 1)
        reference = SegmentReference(segment, SpaceState.from_states(*arm.states(q_start)))
        states, velocities = reference_on_grid(reference, times)
        end = reference_on_grid(reference, np.array([duration]))[0][0]
        return self._run(arm, world, q_start, states, velocities, end, deadline, clock, True)

    def track(
        self,
        arm: Arm,
        world: CollisionWorld | None,
        path: WristPath,
        q_start: np.ndarray,
        *,
        time_budget: float,
    ) -> SegmentResult:
        """The GPM's joint trajectory along an explicit wrist path (`WristPath`) from
        `q_start` [rad]; the wrist should start where the path does (the feedback pulls it
        there otherwise). Residuals: P_w and O_w against the path's end."""
        clock = perf_counter()
        deadline = clock + check_budget(time_budget)
        if not isinstance(path, WristPath):
            raise A2mlError(f"track needs a WristPath, got {type(path).__name__}")
        q_start = check_start(arm, q_start)
        times = self.dt * np.arange(_steps(path.duration, self.dt) + 1)
        positions, rotations, linear, angular = path.sample(times)
        count = times.shape[0]
        states = np.concatenate(
            [positions, rotations.reshape(count, 9), np.zeros((count, 1))], axis=1
        )
        velocities = np.concatenate([linear, angular, np.zeros((count, 1))], axis=1)
        return self._run(
            arm, world, q_start, states, velocities, states[-1], deadline, clock, False
        )

    def _run(
        self,
        arm: Arm,
        world: CollisionWorld | None,
        q_start: np.ndarray,
        states: np.ndarray,
        velocities: np.ndarray,
        end: np.ndarray,
        deadline: float,
        clock: float,
        swivel_known: bool,
    ) -> SegmentResult:
        """Integrate eq. 15 along the reference `states` / `velocities` (CPSA rows), then
        settle on `end`; θ_sw is judged only when `swivel_known`.

        Long because it is the GPM's step loop, like the QP's: the reference rows, gains and
        tolerances are read into locals once and every step uses them in place."""
        world = CollisionWorld(arm) if world is None else world
        track = states.shape[0] - 1
        settle = math.ceil(self.settle_time / self.dt - 1e-9)
        kinematics = space_kinematics(arm, Space.CPSA)
        recorder = TrapezoidRecorder(q_start, self.dt, track + settle + 1)
        reference_states, reference_velocities = states.tolist(), velocities.tolist()
        end_state = end.tolist()
        median = 0.5 * (arm.lower + arm.upper)  # Q̄ of eq. 16
        gain, k_null = self.gain, self.k
        position_tol = self.position_tolerance * _SETTLE_FRACTION
        angle_tol = self.angle_tolerance * _SETTLE_FRACTION
        zero_velocity = [0.0] * 7
        timed_out, diverged, still, steps = False, False, 0, 0
        divergence = _DIVERGED * np.asarray(arm.velocity_limit)
        q = recorder.q
        for step in range(track + settle):
            if step % _CLOCK_EVERY == 0 and perf_counter() > deadline:
                timed_out = True
                break
            if step < track:
                reference, v_ref = reference_states[step], reference_velocities[step + 1]
            else:
                reference, v_ref = end_state, zero_velocity
            kinematics.update(q)
            error = kinematics.error(reference)
            if step >= track:
                done = residuals(Space.CPSA, error)
                if within_tolerance(done, position_tol, angle_tol, ignore=(_SWIVEL,)):
                    break
            # X' = [P_w'; ω_w] of the reference + K e (θ_sw ignored)
            wrist_rate = np.array([v_ref[i] + gain * error[i] for i in range(6)])
            velocity = _gpm_velocity(kinematics.jacobian[0:6], wrist_rate, q, median, k_null)
            if not np.all(np.abs(velocity) <= divergence):  # also catches NaN
                diverged = True
                break
            q = recorder.advance(velocity)
            steps += 1
            if step >= track:
                still = still + 1 if np.max(np.abs(velocity)) < _STOPPED_SPEED else 0
                if still >= _STOPPED_STEPS:
                    break
        recorder.stop()
        kinematics.update(recorder.q)
        final = residuals(Space.CPSA, kinematics.error(end_state))
        if not swivel_known:
            del final[_SWIVEL]
        stats: dict[str, Any] = {
            "k": k_null,
            "diverged": diverged,
            "steps": steps,
            "samples": recorder.count,
        }
        stats["solve_s"] = perf_counter() - clock
        return self._conclude(arm, world, recorder, final, stats, timed_out=timed_out)

    def _conclude(
        self,
        arm: Arm,
        world: CollisionWorld,
        recorder: TrapezoidRecorder,
        final: dict[str, float],
        stats: dict[str, Any],
        *,
        timed_out: bool,
    ) -> SegmentResult:
        """The integrated motion validated and judged (`conclude`): P_w and O_w against the
        tolerances, θ_sw reported only."""
        return conclude(
            arm,
            world,
            recorder,
            backend=self.name,
            final=final,
            position_tolerance=self.position_tolerance,
            angle_tolerance=self.angle_tolerance,
            stats=stats,
            stalled_because=(
                "the pseudoinverse diverged near a singularity"
                if stats["diverged"]
                else "the wrist did not reach its goal"
            ),
            timed_out=timed_out,
            ignore=(_SWIVEL,),
        )


def _gpm_velocity(
    jacobian: np.ndarray, wrist_rate: np.ndarray, q: np.ndarray, median: np.ndarray, k: float
) -> np.ndarray:
    """Eqs. 15–16: Q' = J⁺ X' + k (I − J⁺ J) ∇H(Q), ∇H = −2 (Q − Q̄); J = [J_w; J_hand]."""
    inverse = np.linalg.pinv(jacobian)
    gradient = -2.0 * (q - median)  # ∇H(Q), eq. 16
    return inverse @ wrist_rate + k * ((np.eye(7) - inverse @ jacobian) @ gradient)


def _steps(duration: float, dt: float) -> int:
    return max(1, math.ceil(duration / dt - 1e-9))
