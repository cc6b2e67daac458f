"""The trajectory validator: limits found exactly on the Hermite curve, collisions at 5 mm."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp.errors import A2mlError
from a2ml_tamp.scene import (
    Box,
    Capsule,
    CollisionWorld,
    Obstacle,
    Pose,
    Scene,
    SceneObject,
    Sphere,
    validate_configuration,
    validate_trajectory,
)
from a2ml_tamp.scene.validate import RESOLUTION, _Cubics
from a2ml_tamp.trajectory import JointTrajectory
from tests.conftest import random_configurations
from tests.scene.conftest import arm_capsules, hand_capsule


def _linear(q_from, q_to, duration: float, samples: int) -> JointTrajectory:
    """A straight joint-space motion at constant velocity (its Hermite curve is the line)."""
    t = np.linspace(0.0, duration, samples)
    q = q_from + np.outer(t / duration, q_to - q_from)
    qd = np.tile((q_to - q_from) / duration, (samples, 1))
    return JointTrajectory(t, q, qd)


def _swing(arm, samples: int = 3):
    """Joint 1 swung by 1.2 rad about home at half its velocity limit."""
    span = min(0.6, arm.home[0] - arm.lower[0] - 0.05, arm.upper[0] - arm.home[0] - 0.05)
    q_from, q_to = arm.home.copy(), arm.home.copy()
    q_from[0] -= span
    q_to[0] += span
    duration = 2 * span / (0.5 * arm.velocity_limit[0])
    return _linear(q_from, q_to, duration, samples)


# ---------------------------------------------------------------------- clean motions
def test_home_in_an_empty_scene_is_valid(arm):
    world = CollisionWorld(arm)
    report = validate_configuration(arm, world, arm.home)
    assert report.ok and report.first_violation is None and report.checks == 1
    assert report.max_limit_violation == 0.0 and report.min_clearance > 0.0
    stationary = validate_trajectory(arm, world, JointTrajectory.stationary(arm.home))
    assert stationary.ok and stationary.checks == 1


def test_a_swing_in_an_empty_scene_is_valid_and_dense_enough(arm):
    world = CollisionWorld(arm)
    trajectory = _swing(arm)
    checked = []
    closest_pair = world.closest_pair

    def recording(q):
        checked.append(np.array(q))
        return closest_pair(q)

    world.closest_pair = recording  # type: ignore[method-assign]
    report = validate_trajectory(arm, world, trajectory)
    assert report.ok, report
    assert report.max_velocity_ratio == pytest.approx(0.5)
    assert report.checks == len(checked)
    np.testing.assert_array_equal(checked[0], trajectory.q[0])
    np.testing.assert_array_equal(checked[-1], trajectory.q[-1])
    # no point of any link moves more than 5 mm between two checks
    rng = np.random.default_rng(0)
    local = {}
    largest = 0.0
    previous = None
    for q in checked:
        points = []
        for capsule in arm_capsules(arm, q):
            if capsule.link not in local:
                world_points = capsule.surface_points(40, rng)
                local[capsule.link] = (world_points - capsule.centre) @ capsule.axes
            points.append(capsule.centre + local[capsule.link] @ capsule.axes.T)
        points = np.concatenate(points)
        if previous is not None:
            largest = max(largest, float(np.linalg.norm(points - previous, axis=1).max()))
        previous = points
    assert largest <= RESOLUTION
    assert largest > 0.3 * RESOLUTION, "the bound should not be absurdly conservative"


def test_the_checked_curve_is_the_trajectorys_hermite_curve(arm):
    rng = np.random.default_rng(1)
    q = random_configurations(arm, 4, seed=2)
    trajectory = JointTrajectory(np.array([0.0, 0.4, 1.0, 1.3]), q, rng.normal(size=(4, 7)))
    cubics = _Cubics.of(trajectory)
    for k in range(3):
        for s in (0.0, 0.25, 0.7, 1.0):
            time = trajectory.t[k] + s * (trajectory.t[k + 1] - trajectory.t[k])
            position, velocity = trajectory.at(time)
            np.testing.assert_allclose(cubics.position(np.array(s))[k], position, atol=1e-12)
            rate = cubics.rate(np.array(s))[k] / cubics.h[k]
            np.testing.assert_allclose(rate, velocity, atol=1e-9)


# ---------------------------------------------------------------------- the thin bar
def _bar_across_the_swing(arm, trajectory):
    """A bar of radius 5 mm through the hand capsule where it is a quarter of the way, across
    both the capsule's axis and its motion."""
    t_star = 0.25 * trajectory.t_end
    q_star, _ = trajectory.at(t_star)
    hand = hand_capsule(arm, q_star)
    ahead = hand_capsule(arm, trajectory.at(t_star + 1e-4)[0]).centre
    motion = (ahead - hand.centre) / np.linalg.norm(ahead - hand.centre)
    across = np.cross(hand.axis, motion)
    across /= np.linalg.norm(across)
    rotation = np.column_stack([motion, np.cross(across, motion), across])  # z = across
    bar = Obstacle("bar", Capsule(0.005, 0.1), Pose.from_rotation(hand.centre, rotation))
    return bar, t_star, hand.link


def _bar_clearance(world, q) -> float:
    found = world.distances(q)
    return min(
        d for d, pair in zip(found.distance, found.pairs, strict=True) if "bar" in pair.names
    )


def test_a_thin_bar_between_samples_is_caught(arm):
    trajectory = _swing(arm, samples=3)  # samples at 0, T/2, T: the bar is at T/4
    bar, t_star, hand_link = _bar_across_the_swing(arm, trajectory)
    world = CollisionWorld(arm, Scene(obstacles=(bar,)))
    for q in trajectory.q:  # the samples themselves straddle the bar, clear of it
        assert _bar_clearance(world, q) > 0.01
    assert world.clearance(trajectory.q[0]) > 0.0, "and the arm is clear of itself"
    q_star = trajectory.at(t_star)[0]
    assert _bar_clearance(world, q_star) == pytest.approx(
        -(hand_capsule(arm, q_star).radius + 0.005), abs=1e-6
    )
    report = validate_trajectory(arm, world, trajectory)
    assert not report.ok
    violation = report.first_violation
    assert violation.kind == "collision" and "bar" in violation.subject
    assert 0.0 < violation.time < t_star and violation.where == "between samples"
    assert violation.amount > 0.0 and violation.value < 0.0 and violation.limit == 0.0
    assert report.min_clearance < -0.03 and "bar" in report.min_clearance_pair
    assert abs(report.min_clearance_time - t_star) < 0.1 * trajectory.t_end
    # a coarse check (only the samples) misses it: the resolution is what finds it
    coarse = validate_trajectory(arm, world, trajectory, resolution=100.0)
    assert coarse.ok and coarse.checks == 3
    assert hand_link in {p.arm_body for p in world.pairs if p.other_body == "bar"}


def test_a_clearance_margin_is_a_collision_below_it(arm):
    trajectory = _swing(arm)
    far = Obstacle("far", Sphere(0.02), Pose((2.0, 0.0, 0.0)))
    world = CollisionWorld(arm, Scene(obstacles=(far,)))
    assert validate_trajectory(arm, world, trajectory).ok
    report = validate_trajectory(arm, world, trajectory, clearance=3.0)
    assert report.first_violation.kind == "collision"
    assert report.first_violation.time == 0.0
    assert report.first_violation.amount == pytest.approx(3.0 - world.clearance(trajectory.q[0]))


# ---------------------------------------------------------------------- limits
def _unobstructed(arm) -> CollisionWorld:
    """A world watching no pair: the limit checks alone."""
    return CollisionWorld(arm, exclude=[pair.names for pair in CollisionWorld(arm).pairs])


def test_a_position_limit_violation_names_the_joint_and_amount(arm):
    over = arm.home.copy()
    over[3] = arm.upper[3] + 0.05
    trajectory = JointTrajectory(
        np.array([0.0, 1.0, 2.0]), np.array([arm.home, over, arm.home]), np.zeros((3, 7))
    )
    report = validate_trajectory(arm, _unobstructed(arm), trajectory)
    assert not report.ok
    violation = report.first_violation
    assert violation.kind == "position_limit" and violation.subject == (arm.joint_names[3],)
    assert violation.limit == arm.upper[3]
    assert report.max_limit_violation == pytest.approx(0.05, abs=1e-12)
    # the smoothstep from home to `over` crosses the limit at s with q(s) = upper: dated to
    # within one check step
    gap = arm.upper[3] - arm.home[3]
    s = np.roots([-2.0, 3.0, 0.0, -gap / (gap + 0.05)])
    crossing = float(np.real(s[(np.abs(s.imag) < 1e-12) & (s.real > 0) & (s.real < 1)][0]))
    assert crossing - 1e-9 <= violation.time < crossing + 0.02
    assert 0.0 < violation.amount < 0.01


def test_an_overshoot_between_samples_is_found_exactly(arm):
    """Both samples 1 cm inside the upper limit, moving out then back at 0.2 rad/s over 1 s:
    q(s) = q0 + 0.2 s − 0.2 s², 0.05 rad above q0 at s = 0.5, 0.04 beyond the limit."""
    q0 = arm.home.copy()
    q0[2] = arm.upper[2] - 0.01
    qd0, qd1 = np.zeros(7), np.zeros(7)
    qd0[2], qd1[2] = 0.2, -0.2
    trajectory = JointTrajectory(np.array([0.0, 1.0]), np.array([q0, q0]), np.array([qd0, qd1]))
    world = _unobstructed(arm)
    report = validate_trajectory(arm, world, trajectory)
    assert report.max_limit_violation == pytest.approx(0.04, abs=1e-12)
    violation = report.first_violation
    assert violation.kind == "position_limit" and violation.where == "between samples"
    assert violation.subject == (arm.joint_names[2],)
    # q = upper where 0.2 s − 0.2 s² = 0.01: s = (1 − √0.8) / 2, dated to within one step of
    # the check grid (n = ⌈0.2 rad · R_3 / 5 mm⌉ steps: only joint 3 moves, at most 0.2 rad/s)
    crossing = (1 - np.sqrt(0.8)) / 2
    step = 1.0 / np.ceil(0.2 * world.motion_radii()[2] / RESOLUTION)
    assert crossing <= violation.time <= crossing + step + 1e-12


def test_a_velocity_limit_violation_names_the_joint_and_amount(arm):
    q_to = arm.home.copy()
    q_to[0] += 0.3
    duration = 0.3 / (1.2 * arm.velocity_limit[0])
    report = validate_trajectory(arm, _unobstructed(arm), _linear(arm.home, q_to, duration, 4))
    violation = report.first_violation
    assert violation.kind == "velocity_limit" and violation.subject == (arm.joint_names[0],)
    assert violation.time == 0.0 and violation.where == "sample"
    assert violation.amount == pytest.approx(0.2 * arm.velocity_limit[0])
    assert report.max_velocity_ratio == pytest.approx(1.2)
    assert report.max_limit_violation == 0.0


def test_a_trajectory_cannot_hide_its_speed_in_qd(arm):
    """qd = 0 at both samples while q moves 2·limit·h: the curve's peak speed is 1.5 |Δq|/h."""
    h = 0.1
    q_to = arm.home.copy()
    q_to[1] += 2 * arm.velocity_limit[1] * h
    if q_to[1] > arm.upper[1]:
        q_to[1] = arm.home[1] - 2 * arm.velocity_limit[1] * h
    trajectory = JointTrajectory(np.array([0.0, h]), np.array([arm.home, q_to]), np.zeros((2, 7)))
    report = validate_trajectory(arm, _unobstructed(arm), trajectory, position_tolerance=10.0)
    assert report.max_velocity_ratio == pytest.approx(3.0)
    # from rest to 3× the velocity limit in h/2: the acceleration limit breaks first (t = 0)
    assert report.first_violation.kind == "acceleration_limit"
    violation = next(v for v in report.violations if v.kind == "velocity_limit")
    assert violation.subject == (arm.joint_names[1],)
    # |dq/dt| = 6 |Δq| s (1 − s) / h reaches the limit at s (1 − s) = 1/12
    assert violation.time == pytest.approx(h * (1 - np.sqrt(2 / 3)) / 2, abs=0.01 * h)


# ---------------------------------------------------------------------- held objects
def test_a_held_object_is_validated_against_the_scene(arm):
    hand = hand_capsule(arm, arm.home)
    tip = hand.centre - (hand.half_length + hand.radius) * hand.axis
    carried = SceneObject("carried", Box((0.04, 0.04, 0.12)), Pose.from_rotation(tip, hand.axes))
    ball = Obstacle("ball", Sphere(0.015), Pose(tuple(tip - 0.065 * hand.axis)))
    world = CollisionWorld(arm, Scene(obstacles=(ball,), objects=(carried,)))
    radii_before = world.motion_radii()
    world.attach("carried", world.grasp_placement("carried", arm.home))
    assert np.all(world.motion_radii() >= radii_before)
    assert world.motion_radii()[0] > radii_before[0], "the held bar reaches farther"
    report = validate_configuration(arm, world, arm.home)
    assert not report.ok
    assert report.first_violation.subject == ("carried", "ball")
    assert report.first_violation.amount == pytest.approx(0.01, abs=1e-8)


# ---------------------------------------------------------------------- the report
def test_the_report_serialises_with_the_plan_result_keys(arm):
    report = validate_trajectory(arm, CollisionWorld(arm), _swing(arm))
    data = report.to_data()
    assert {"ok", "max_limit_violation", "min_clearance"} <= set(data)
    assert data["ok"] is True and data["first_violation"] is None
    assert data["checks"] == report.checks and data["min_clearance"] == report.min_clearance
    empty = _unobstructed(arm)
    assert empty.pairs == ()
    nothing = validate_configuration(arm, empty, arm.home).to_data()
    assert nothing["min_clearance"] is None and nothing["ok"] is True


def test_misuse_raises(arm):
    world = CollisionWorld(arm)
    trajectory = JointTrajectory.stationary(arm.home)
    with pytest.raises(A2mlError, match="clearance"):
        validate_trajectory(arm, world, trajectory, clearance=-1.0)
    with pytest.raises(A2mlError, match="resolution"):
        validate_trajectory(arm, world, trajectory, resolution=0.0)
    with pytest.raises(A2mlError, match="7-joint"):
        validate_trajectory(arm, world, JointTrajectory.stationary(np.zeros(6)))
    with pytest.raises(A2mlError, match="7 finite"):
        validate_configuration(arm, world, np.full(7, np.nan))
    from a2ml_tamp import load_arm, robot_names

    other = next(load_arm(name) for name in robot_names() if name != arm.name)
    with pytest.raises(A2mlError, match="built for"):
        validate_trajectory(other, world, JointTrajectory.stationary(other.home))
