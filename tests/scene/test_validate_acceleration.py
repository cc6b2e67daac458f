"""The validator's acceleration (and jerk) checks, exact on the trajectory's own cubic Hermite
curve, against an independent computation: a constant acceleration sampled exactly, and the
finite differences of the samples' velocities."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp.scene import CollisionWorld, Scene, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory, hermite_accelerations


def _constant_acceleration(arm, joint: int, acceleration: float, duration: float, n: int = 11):
    """q_j(t) = q0 + ½ a t², qd_j = a t: the Hermite curve through the samples is exactly it."""
    t = np.linspace(0.0, duration, n)
    q = np.tile(arm.home, (n, 1))
    qd = np.zeros((n, 7))
    q[:, joint] += 0.5 * acceleration * t**2
    qd[:, joint] = acceleration * t
    return JointTrajectory(t, q, qd)


def test_the_default_acceleration_limit_is_20_rad_s2(arm):
    np.testing.assert_array_equal(arm.acceleration_limit, np.full(7, 20.0))
    assert arm.jerk_limit is None
    assert arm.summary()["acceleration_limit"] == [20.0] * 7


def test_a_constant_acceleration_is_measured_exactly(arm):
    world = CollisionWorld(arm, Scene())
    a = 0.5 * arm.acceleration_limit[2]
    trajectory = _constant_acceleration(arm, 2, a, 0.2)
    ends = hermite_accelerations(trajectory.t, trajectory.q, trajectory.qd)
    np.testing.assert_allclose(ends[:, :, 2], a, rtol=1e-9)
    finite = np.diff(trajectory.qd, axis=0) / np.diff(trajectory.t)[:, None]
    np.testing.assert_allclose(finite[:, 2], a, rtol=1e-9)  # independent: Δqd / Δt
    report = validate_trajectory(arm, world, trajectory)
    assert report.ok
    assert report.max_acceleration_ratio == pytest.approx(0.5, rel=1e-9)


def test_an_acceleration_beyond_the_limit_is_found_with_its_value(arm):
    world = CollisionWorld(arm, Scene())
    a = 1.5 * arm.acceleration_limit[1]
    report = validate_trajectory(arm, world, _constant_acceleration(arm, 1, a, 0.1))
    assert not report.ok
    violation = report.first_violation
    assert violation.kind == "acceleration_limit"
    assert violation.subject == (arm.joint_names[1],) and violation.time == 0.0
    assert violation.value == pytest.approx(a) and violation.limit == arm.acceleration_limit[1]
    assert "rad/s²" in str(violation)
    assert report.to_data()["max_acceleration_ratio"] == pytest.approx(1.5)


def test_an_acceleration_jump_between_samples_is_found(arm):
    """qd = 0 at both samples while q moves: q̈ = ±6 Δq / h² at the ends of the interval,
    which no finite difference of the velocities (both zero) shows."""
    world = CollisionWorld(arm, Scene())
    h = 0.5
    q_to = arm.home.copy()
    q_to[0] += 0.05
    trajectory = JointTrajectory(np.array([0.0, h]), np.array([arm.home, q_to]), np.zeros((2, 7)))
    report = validate_trajectory(arm, world, trajectory)
    assert report.max_acceleration_ratio == pytest.approx(6 * 0.05 / h**2 / 20.0)


def test_jerk_limits_are_checked_when_the_arm_has_them(arm, monkeypatch):
    world = CollisionWorld(arm, Scene())
    h = 0.5
    q_to = arm.home.copy()
    q_to[0] += 0.05
    trajectory = JointTrajectory(np.array([0.0, h]), np.array([arm.home, q_to]), np.zeros((2, 7)))
    assert validate_trajectory(arm, world, trajectory).max_jerk_ratio is None
    jerk = 12 * 0.05 / h**3  # |6A| / h³, A = 2 q0 + v0 − 2 q1 + v1 = −2 Δq (qd = 0)
    monkeypatch.setattr(arm, "jerk_limit", np.full(7, 0.5 * jerk))
    report = validate_trajectory(arm, world, trajectory)
    assert report.max_jerk_ratio == pytest.approx(2.0)
    assert any(v.kind == "jerk_limit" for v in report.violations)
