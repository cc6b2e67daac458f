"""A sampled path made executable (a2ml_tamp.motion.path_timing): the spline passes the state
check the planner used, its bell timing stays within the velocity and acceleration limits (the
validator says so, independently), is never faster than toppra's time-optimal timing of the
same path, and gives the wrist one bell."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.motion.path_timing import bell_timed, smooth_path, time_optimal_duration
from a2ml_tamp.outputs.likeness import motion_likeness
from a2ml_tamp.scene import CollisionWorld, Scene, validate_trajectory


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def _waypoints(arm):
    q0 = np.array(arm.home)
    q1 = q0 + np.array([0.4, 0.2, 0.3, 0.5, 0.2, 0.1, 0.0])
    q2 = q0 + np.array([0.8, 0.1, 0.5, 0.7, 0.3, 0.2, 0.1])
    return [q0, q1, q2]


def test_the_spline_passes_through_the_waypoints_and_the_state_check(arm):
    waypoints = _waypoints(arm)
    checked: list[np.ndarray] = []

    def valid(q):
        checked.append(q)
        return True

    world = CollisionWorld(arm, Scene())
    spline = smooth_path(waypoints, valid, world.motion_radii(), 0.005)
    assert spline is not None
    np.testing.assert_allclose(spline(spline.x), np.array(waypoints), atol=1e-12)
    # dense enough: no point of the arm moves more than 5 mm between two checks
    steps = np.abs(np.diff(np.array(checked), axis=0)) @ world.motion_radii()
    assert np.max(steps[steps < 0.1]) <= 0.005 + 1e-9


def test_a_failing_piece_is_refitted_or_refused(arm):
    waypoints = _waypoints(arm)
    world = CollisionWorld(arm, Scene())
    assert smooth_path(waypoints, lambda q: False, world.motion_radii(), 0.005) is None


def test_the_bell_is_within_the_limits_and_not_faster_than_time_optimal(arm):
    world = CollisionWorld(arm, Scene())
    spline = smooth_path(_waypoints(arm), lambda q: True, world.motion_radii(), 0.005)
    timing = bell_timed(arm, spline, nominal=0.1, dt=0.01, limit_fraction=0.9)
    report = validate_trajectory(arm, world, timing.trajectory)
    assert report.ok, report
    assert report.max_acceleration_ratio <= 1.0 and report.max_velocity_ratio <= 1.0
    assert timing.bound in ("velocity", "acceleration")  # the nominal 0.1 s is too short
    optimal = time_optimal_duration(arm, spline)
    assert optimal is not None and optimal <= timing.duration
    np.testing.assert_allclose(timing.trajectory.q[-1], spline(1.0), atol=1e-12)
    assert np.all(timing.trajectory.qd[[0, -1]] == 0.0)


def test_the_wrist_speed_is_one_bell(arm):
    world = CollisionWorld(arm, Scene())
    spline = smooth_path(_waypoints(arm), lambda q: True, world.motion_radii(), 0.005)
    timing = bell_timed(arm, spline, nominal=2.0, dt=0.01, limit_fraction=0.9)
    assert timing.bound == "nominal" and timing.duration == 2.0
    likeness = motion_likeness(arm, timing.trajectory)
    assert likeness.wrist.unimodal and likeness.joints.unimodal


def test_a_bounded_check_tests_the_bounds_of_every_state_first_and_asks_the_rest_within(arm):
    """`failing_pieces` with a `BoundedCheck`: the same pieces fail as with the whole check
    asked state by state, the rest is never asked of a state outside the bounds, and with
    `first_only` nothing after the first failing piece is checked."""
    from scipy.interpolate import CubicSpline

    from a2ml_tamp.motion.path_timing import BoundedCheck, failing_pieces

    world = CollisionWorld(arm, Scene())
    radii = world.motion_radii()
    knots = np.linspace(0.0, 1.0, 6)
    q0 = np.array(arm.home)
    swing = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    points = [q0 + 0.1 * k * swing for k in range(6)]
    spline = CubicSpline(knots, points, axis=0)
    upper = arm.upper.copy()
    upper[3] = q0[3] + 0.25  # the pieces past 0.25 rad of joint 4 leave the bounds
    asked: list[np.ndarray] = []

    def rest(q):
        asked.append(q)
        return bool(q[0] < 1e9)

    def whole(q):
        return bool(np.all(q >= arm.lower) and np.all(q <= upper)) and rest(q)

    expected = failing_pieces(spline, knots, whole, radii, 0.005)
    asked.clear()
    check = BoundedCheck(arm.lower, upper, rest)
    assert failing_pieces(spline, knots, check, radii, 0.005) == expected == [2, 3, 4]
    assert asked and all(q[3] <= upper[3] for q in asked)
    asked.clear()
    assert failing_pieces(spline, knots, check, radii, 0.005, first_only=True) == [2]
    assert all(q[3] <= q0[3] + 0.2 + 1e-12 for q in asked)  # pieces 0 and 1 only
    assert check(points[1]) and not check(points[4])
