"""Two repairs of the executor (a2ml_tamp.execution.action_planner) on trajectories built by
hand: a timing-only fault (velocity, acceleration) is stretched away, and near-duplicate sample
times are merged."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.execution.acceptance import SLOWED_PEAK, slowed_down
from a2ml_tamp.execution.joining import distinct_times
from a2ml_tamp.language import parse
from a2ml_tamp.scene import CollisionWorld, Scene, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory

SEGMENT = parse("Pw^p(linear, d=[0, 0, 1], S=0.05, T=1) +Pa Pw^-p(void, T=1)")


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def cosine_motion(arm, q0, q1, duration, samples=201):
    """q0 → q1 with eq. 9's cosine speed: peak |qd| = 2 |Δq| / T."""
    t = np.linspace(0.0, duration, samples)
    s = t / duration - np.sin(2 * math.pi * t / duration) / (2 * math.pi)
    rate = (1 - np.cos(2 * math.pi * t / duration)) / duration
    dq = np.asarray(q1) - np.asarray(q0)
    return JointTrajectory(t, q0 + s[:, None] * dq, rate[:, None] * dq)


def test_a_timing_only_fault_is_stretched(arm) -> None:
    """Too fast for the velocity limits (1.2×) and hence the acceleration limits: stretched by
    c = max(v / 0.95, √(a / 0.95)) — velocities scale by 1/c, accelerations by 1/c²."""
    world = CollisionWorld(arm, Scene())
    q0 = np.array(arm.home)
    q1 = q0.copy()
    q1[3] += 0.3  # the elbow: peak 2·0.3/T rad/s
    limit = arm.velocity_limit[3]
    duration = 2 * 0.3 / (1.2 * limit)  # peaks at 1.2 of its limit
    fast = cosine_motion(arm, q0, q1, duration)
    report = validate_trajectory(arm, world, fast)
    assert {v.kind for v in report.violations} == {"velocity_limit", "acceleration_limit"}
    unsafe = SegmentResult(SegmentStatus.UNSAFE, "rrt", fast, message="too fast")
    slowed = slowed_down(arm, world, unsafe, SEGMENT, frozenset())
    assert slowed.status is SegmentStatus.REACHED
    np.testing.assert_array_equal(slowed.trajectory.q, fast.q)  # the same path
    factor = max(
        report.max_velocity_ratio / SLOWED_PEAK,
        math.sqrt(report.max_acceleration_ratio / SLOWED_PEAK),
    )
    assert slowed.trajectory.duration == pytest.approx(duration * factor)
    assert slowed.stats["stretched_by"] == pytest.approx(factor)
    assert "duration stretched by" in slowed.message
    again = validate_trajectory(arm, world, slowed.trajectory)
    assert again.ok
    ratios = (again.max_velocity_ratio, again.max_acceleration_ratio)
    assert max(ratios) == pytest.approx(SLOWED_PEAK, rel=1e-3)


def test_an_acceleration_only_fault_is_stretched_by_its_square_root(arm) -> None:
    world = CollisionWorld(arm, Scene())
    q0 = np.array(arm.home)
    q1 = q0.copy()
    q1[3] += 0.01  # 1 cm·rad in 50 ms: peak speed 0.4 rad/s, peak acceleration 2π·0.01/T²
    fast = cosine_motion(arm, q0, q1, 0.05)
    report = validate_trajectory(arm, world, fast)
    assert {v.kind for v in report.violations} == {"acceleration_limit"}
    unsafe = SegmentResult(SegmentStatus.UNSAFE, "rrt", fast, message="too brisk")
    slowed = slowed_down(arm, world, unsafe, SEGMENT, frozenset())
    assert slowed.status is SegmentStatus.REACHED
    factor = math.sqrt(report.max_acceleration_ratio / SLOWED_PEAK)
    assert slowed.trajectory.duration == pytest.approx(0.05 * factor)
    again = validate_trajectory(arm, world, slowed.trajectory)
    assert again.ok and again.max_acceleration_ratio == pytest.approx(SLOWED_PEAK, rel=1e-3)


def test_other_faults_are_left_alone(arm) -> None:
    world = CollisionWorld(arm, Scene())
    q0 = np.array(arm.home)
    q1 = q0.copy()
    q1[3] = arm.upper[3] + 0.05  # beyond the elbow's limit: no retiming can mend it
    motion = cosine_motion(arm, q0, q1, 0.1)
    unsafe = SegmentResult(SegmentStatus.UNSAFE, "rrt", motion)
    assert slowed_down(arm, world, unsafe, SEGMENT, frozenset()) is unsafe
    stalled = SegmentResult(SegmentStatus.STALLED, "qp", motion)
    assert slowed_down(arm, world, stalled, SEGMENT, frozenset()) is stalled


def test_near_duplicate_sample_times_are_merged() -> None:
    t = np.array([0.0, 1.0, 2.5, 2.5 + 4.4e-16, 3.0])
    q = np.zeros((5, 7))
    trajectory = distinct_times(JointTrajectory(t, q, q))
    np.testing.assert_array_equal(trajectory.t, [0.0, 1.0, 2.5, 3.0])
    trajectory.shifted(5.515632998333784)  # the shift that made the pair collide
    plain = JointTrajectory(np.array([0.0, 1.0]), np.zeros((2, 7)), np.zeros((2, 7)))
    assert distinct_times(plain) is plain
