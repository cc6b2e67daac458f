"""How far a trajectory's joints travel, and the bound past which that is absurdly far for
where they go: the thrashing rule the execution layer judges every reached segment by, and
the sampling backend keeps its via paths within."""

from __future__ import annotations

import numpy as np

from a2ml_tamp.trajectory import JointTrajectory

THRASHING_FACTOR = 5.0
"""A segment whose joint path ∫|q̇|dt is longer than THRASHING_FACTOR × its straight joint
distance |q_end − q_start| + THRASHING_SLACK is thrashing: not reached, whatever its end."""
THRASHING_SLACK = 1.0  # [rad]


def joint_travel_bound(straight: float) -> float:
    """[rad] the longest joint path that is not thrashing for a straight joint distance
    `straight` [rad]."""
    return THRASHING_FACTOR * straight + THRASHING_SLACK


def joint_path(trajectory: JointTrajectory) -> float:
    """[rad] the joint path ∫|q̇|dt (the trapezoid rule on the samples' velocities): what
    the thrashing rule measures."""
    t, qd = trajectory.t, trajectory.qd
    return float(np.trapezoid(np.linalg.norm(qd, axis=1), t)) if len(t) > 1 else 0.0


def joint_travel(trajectory: JointTrajectory) -> float:
    """[rad] the joints' path length through the samples (the polyline): what one motion is
    compared with another by."""
    return float(np.sum(np.linalg.norm(np.diff(np.asarray(trajectory.q), axis=0), axis=1)))


def straight_distance(trajectory: JointTrajectory) -> float:
    """[rad] |q_end − q_start|."""
    q = np.asarray(trajectory.q)
    return float(np.linalg.norm(q[-1] - q[0]))
