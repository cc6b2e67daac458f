"""The straight arm (α = π) in a real task: Centauro's raise-hand on push_box/paper_task, the
type V segment `Os^p(rotation, axis=l, S=-0.99) +Pa Os^-g(theta_e=1.24, Ow=…)`. The forearm
meets the table and the goal variables give way; before the QP bounded the elbow off the
straight arm, θ_e was pushed through α = π, the arm-plane normal l flipped and θ_sw jumped
by π between two samples (and the RRT segment after it started hyperextended)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.backends.qp.kinematics import STRAIGHT_MARGIN
from a2ml_tamp.facade import solve
from a2ml_tamp.trajectory import hermite_accelerations

pytestmark = pytest.mark.slow  # a full solve, a few seconds


def test_raise_hand_on_centauro_keeps_off_the_straight_arm() -> None:
    result = solve("push_box", "push_box/paper_task", robot="centauro_right_arm", timeout_s=120)
    assert result.status == "solved", result.message
    arm = result.arm
    segments = [
        record
        for step in result.steps
        if step.result is not None and "raise-hand" in str(step.action)
        for record in step.result.segments
    ]
    assert segments and segments[0].backend == "qp" and "axis=l" in segments[0].text
    for record in segments:
        trajectory = record.result.trajectory
        alpha = np.array([arm.pose(q).alpha for q in trajectory.q])
        theta = np.array([arm.cpsa(q).theta_sw for q in trajectory.q])
        jumps = np.abs(np.remainder(np.diff(theta) + math.pi, 2 * math.pi) - math.pi)
        assert alpha.max() <= math.pi - STRAIGHT_MARGIN + 1e-3, record.text
        assert jumps.max() < 0.05, record.text
        acceleration = hermite_accelerations(trajectory.t, trajectory.q, trajectory.qd)
        assert np.all(np.abs(acceleration).reshape(-1, 7) <= arm.acceleration_limit * (1 + 1e-6))
