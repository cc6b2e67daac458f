"""The task-space series of a joint trajectory: what the plots and the human-likeness report
read off a motion, sample by sample.

For every sample (t, Q, Q') of a trajectory: the wrist centre P_w (relative to the shoulder
centre S, base frame) and its velocity P_w' = J_w Q' [m/s]; the swivel angle θ_sw [rad]
(full circle, unwrapped over time so that a turn through ±π stays continuous) and its rate
(row 7 of J_cs, eq. 8 / app. B); the elbow angle α = θ_e [rad] and its rate; the angular
velocities [rad/s] of the upper arm (O_s') and of the hand (O_w'), both in the base frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.trajectory import JointTrajectory

PEAK_PROMINENCE = 0.05
"""The likeness rule: a local maximum of a speed profile counts as a peak when it stands out
by at least this fraction of the profile's highest speed (the likeness report, the RRT's
bell timing and the soft path's first dip all count by it)."""


@dataclass(frozen=True, eq=False)
class KinematicSeries:
    """Task-space quantities per sample of a trajectory (module docstring); arrays (n, …)."""

    t: np.ndarray
    """[s] sample times."""
    q: np.ndarray
    """(n, 7) [rad] joint positions."""
    qd: np.ndarray
    """(n, 7) [rad/s] joint velocities."""
    P_w: np.ndarray
    """(n, 3) [m] wrist centre relative to the shoulder centre, base frame."""
    P_w_rate: np.ndarray
    """(n, 3) [m/s] wrist-centre velocity, base frame."""
    O_w_rate: np.ndarray
    """(n, 3) [rad/s] angular velocity of the hand (O_w), base frame."""
    O_s_rate: np.ndarray
    """(n, 3) [rad/s] angular velocity of the upper arm (O_s), base frame."""
    theta_sw: np.ndarray
    """(n,) [rad] swivel angle, unwrapped over time."""
    theta_sw_rate: np.ndarray
    """(n,) [rad/s]."""
    alpha: np.ndarray
    """(n,) [rad] elbow angle α = θ_e (the arm triangle's angle at the elbow)."""
    alpha_rate: np.ndarray
    """(n,) [rad/s]."""

    @property
    def wrist_speed(self) -> np.ndarray:
        """|P_w'| [m/s]."""
        return np.linalg.norm(self.P_w_rate, axis=1)

    @property
    def joint_speed(self) -> np.ndarray:
        """|Q'| [rad/s], the Euclidean norm of the joint velocity vector."""
        return np.linalg.norm(self.qd, axis=1)

    def speed(self, symbol: str) -> np.ndarray:
        """The speed of one state variable by its ascii name (Pw, Ow, theta_sw, Os, theta_e):
        a norm [m/s or rad/s] for vectors, the absolute rate for angles."""
        series = {
            "Pw": self.P_w_rate,
            "Ow": self.O_w_rate,
            "Os": self.O_s_rate,
            "theta_sw": self.theta_sw_rate[:, None],
            "theta_e": self.alpha_rate[:, None],
        }
        return np.linalg.norm(series[symbol], axis=1)


def kinematic_series(arm: Arm, trajectory: JointTrajectory) -> KinematicSeries:
    """The series of `trajectory` on `arm` (one forward pass with Jacobians per sample)."""
    n = len(trajectory)
    P_w = np.empty((n, 3))
    rates = np.empty((n, 7))  # J_cs Q': P_w' (0:3), O_w' (3:6), θ_sw' (6)
    shoulder = np.empty((n, 3))
    theta = np.empty(n)
    alpha = np.empty(n)
    alpha_rate = np.empty(n)
    for i, (q, qd) in enumerate(zip(trajectory.q, trajectory.qd, strict=True)):
        differential = arm.differential(q)
        assert differential.J_cs is not None
        rates[i] = differential.J_cs @ qd
        hat_rates = differential.J_tr @ qd
        shoulder[i] = hat_rates[0:3]
        alpha_rate[i] = hat_rates[3]
        P_w[i] = differential.pose.P_w
        theta[i] = differential.cpsa.theta_sw
        alpha[i] = differential.pose.alpha
    return KinematicSeries(
        t=np.array(trajectory.t),
        q=np.array(trajectory.q),
        qd=np.array(trajectory.qd),
        P_w=P_w,
        P_w_rate=rates[:, 0:3],
        O_w_rate=rates[:, 3:6],
        O_s_rate=shoulder,
        theta_sw=np.unwrap(theta),
        theta_sw_rate=rates[:, 6],
        alpha=alpha,
        alpha_rate=alpha_rate,
    )
