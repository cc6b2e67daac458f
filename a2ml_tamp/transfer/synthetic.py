"""Recordings that are not plans: minimum-jerk motions through IK (Flash & Hogan 1985).

A stroke to a `WristPose` moves the wrist centre P_w along a straight line with the
minimum-jerk progress σ(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (τ = t/T), turns O_w by the same σ along its
shortest rotation (slerp) and θ_sw by σ of its change; each sample becomes a joint
configuration by the arm's CPSA IK, seeded by the sample before. A stroke to an
`UpperArmPose` does the same in the HAT space: O_s and O_w by slerp, θ_e by σ, HAT IK.
Each stroke starts from where the previous one ended (in its own space); consecutive
strokes meet at rest (σ' = 0 at both ends), as a person's strokes do. `with_noise` on the
result adds sensor noise.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from a2ml_tamp.arm import Arm, CpsaState, HatState
from a2ml_tamp.transfer.recording import Recording

SAMPLE_STEP = 0.01  # [s]


@dataclass(frozen=True)
class WristPose:
    """A CPSA state without its arm: P_w [m] from the shoulder, O_w (3×3), θ_sw [rad]."""

    P_w: tuple[float, float, float]
    O_w: np.ndarray
    theta_sw: float


@dataclass(frozen=True)
class UpperArmPose:
    """A HAT state without its arm: O_s (3×3), θ_e [rad], O_w (3×3)."""

    O_s: np.ndarray
    theta_e: float
    O_w: np.ndarray


def minimum_jerk(tau: np.ndarray) -> np.ndarray:
    """σ(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1]."""
    tau = np.clip(tau, 0.0, 1.0)
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)


def _slerp(start: np.ndarray, end: np.ndarray, sigma: np.ndarray) -> np.ndarray:
    return Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([start, end])))(sigma).as_matrix()


def _stroke(
    arm: Arm, q: np.ndarray, end: WristPose | UpperArmPose, sigma: np.ndarray
) -> list[np.ndarray]:
    """The configurations of one stroke from q to `end` at the progress values `sigma`."""
    out = []
    if isinstance(end, WristPose):
        start = arm.cpsa(q)
        frames = _slerp(start.O_w, end.O_w, sigma)
        P0, P1 = start.P_w, np.asarray(end.P_w)
        for s, frame in zip(sigma, frames, strict=True):
            theta = start.theta_sw + s * float(
                np.angle(np.exp(1j * (end.theta_sw - start.theta_sw)))
            )
            q = arm.ik_cpsa(CpsaState.trusted(P0 + s * (P1 - P0), frame, theta), q)
            out.append(q)
        return out
    hat = arm.hat(q)
    shoulders = _slerp(hat.O_s, end.O_s, sigma)
    wrists = _slerp(hat.O_w, end.O_w, sigma)
    for s, shoulder, wrist in zip(sigma, shoulders, wrists, strict=True):
        alpha = hat.theta_e + s * (end.theta_e - hat.theta_e)
        q = arm.ik_hat(HatState.trusted_frames(shoulder, alpha, wrist), q)
        out.append(q)
    return out


def minimum_jerk_recording(
    arm: Arm,
    poses: Sequence[WristPose | UpperArmPose],
    durations: Sequence[float],
    *,
    q_seed: np.ndarray | None = None,
    source: str = "<minimum-jerk>",
) -> Recording:
    """The joint trajectory of strokes poses[i] → poses[i+1], each lasting durations[i] [s]
    (module docstring); poses[0] is the start. Raises UnreachableError if a sample has no
    IK solution within the limits."""
    if len(durations) != len(poses) - 1:
        raise ValueError(f"{len(poses)} poses need {len(poses) - 1} durations")
    seed = np.asarray(q_seed if q_seed is not None else arm.home, dtype=float)
    first = poses[0]
    if isinstance(first, WristPose):
        state = CpsaState.trusted(np.asarray(first.P_w), first.O_w, first.theta_sw)
        q = arm.ik_cpsa(state, seed)
    else:
        q = arm.ik_hat(HatState.trusted_frames(first.O_s, first.theta_e, first.O_w), seed)
    times: list[float] = [0.0]
    rows: list[np.ndarray] = [q]
    clock = 0.0
    for end, duration in zip(poses[1:], durations, strict=True):
        count = max(2, round(duration / SAMPLE_STEP) + 1)
        tau = np.linspace(0.0, 1.0, count)[1:]
        rows.extend(_stroke(arm, rows[-1], end, minimum_jerk(tau)))
        times.extend((clock + tau * duration).tolist())
        clock += duration
    return Recording(np.array(times), np.array(rows), source, arm.name, tuple(arm.joint_names))
