"""Recordings that are not plans: minimum-jerk wrist motions through IK (Flash & Hogan 1985).

A stroke moves the wrist centre P_w along a straight line with the minimum-jerk progress
σ(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (τ = t/T), turns O_w by the same σ along its shortest rotation
(slerp) and θ_sw by σ of its change; each sample becomes a joint configuration by the
arm's CPSA IK, seeded by the sample before. Consecutive strokes meet at rest (σ' = 0 at
both ends), as a person's reaching strokes do. `with_noise` on the result adds sensor noise.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from a2ml_tamp.arm import Arm, CpsaState
from a2ml_tamp.transfer.recording import Recording

SAMPLE_STEP = 0.01  # [s]


@dataclass(frozen=True)
class WristPose:
    """A CPSA state without its arm: P_w [m] from the shoulder, O_w (3×3), θ_sw [rad]."""

    P_w: tuple[float, float, float]
    O_w: np.ndarray
    theta_sw: float


def minimum_jerk(tau: np.ndarray) -> np.ndarray:
    """σ(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1]."""
    tau = np.clip(tau, 0.0, 1.0)
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)


def minimum_jerk_recording(
    arm: Arm,
    poses: Sequence[WristPose],
    durations: Sequence[float],
    *,
    q_seed: np.ndarray | None = None,
    source: str = "<minimum-jerk>",
) -> Recording:
    """The joint trajectory of strokes poses[i] → poses[i+1], each lasting durations[i] [s]
    (module docstring). Raises UnreachableError if a sample has no IK solution."""
    if len(durations) != len(poses) - 1:
        raise ValueError(f"{len(poses)} poses need {len(poses) - 1} durations")
    q = np.asarray(q_seed if q_seed is not None else arm.home, dtype=float)
    times: list[float] = []
    rows: list[np.ndarray] = []
    clock = 0.0
    for index, (start, end, duration) in enumerate(zip(poses, poses[1:], durations, strict=False)):
        count = max(2, round(duration / SAMPLE_STEP) + 1)
        tau = np.linspace(0.0, 1.0, count)
        if index > 0:
            tau = tau[1:]
        sigma = minimum_jerk(tau)
        slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([start.O_w, end.O_w])))
        frames = slerp(sigma).as_matrix()
        P0, P1 = np.asarray(start.P_w), np.asarray(end.P_w)
        for s, frame, u in zip(sigma, frames, tau, strict=True):
            state = CpsaState.trusted(
                P0 + s * (P1 - P0), frame, start.theta_sw + s * (end.theta_sw - start.theta_sw)
            )
            q = arm.ik_cpsa(state, q)
            times.append(clock + u * duration)
            rows.append(q)
        clock += duration
    return Recording(np.array(times), np.array(rows), source, arm.name, tuple(arm.joint_names))
