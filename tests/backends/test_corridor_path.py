"""The A²ML path through a sampled corridor (a2ml_tamp.backends.rrt.corridor_path): the wrist
follows the found path, the other goal variables move straight in step with it, so that
eq. 9's one timing gives each goal variable one bell (the likeness rule, measured on the
trajectory), within the velocity and acceleration limits (the validator, independently);
where no such path passes the checks, the RRT keeps the found path's spline."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.backends.rrt import solver as rrt
from a2ml_tamp.backends.rrt.corridor_path import (
    PATH_POINTS,
    Corridor,
    CorridorPath,
    corridor_path,
)
from a2ml_tamp.language import Space, StateVariable, parse
from a2ml_tamp.motion.path_timing import bell_timed, progress_timed, smooth_path
from a2ml_tamp.outputs.likeness import segment_likeness
from a2ml_tamp.scene import CollisionWorld, Scene, scene_from_data, validate_trajectory

GOALS = [StateVariable.P_W, StateVariable.O_W, StateVariable.THETA_SW]
SYMBOLS = [v.symbol for v in GOALS]


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def _goal_segment(arm, q_goal, T=2.0):
    g = arm.cpsa(q_goal)
    text = (
        f"Pw Ow theta_sw^g(Pw={g.P_w.tolist()}, Ow=(f={g.f.tolist()}, p={g.p.tolist()}), "
        f"theta_sw={g.theta_sw!r}, T={T})"
    )
    return parse(text, start="segment")


def _wobbly_corridor(arm):
    """A free-space joint path from home whose hand turns out and back and whose elbow
    swings out and back on the way: its goal variables do not progress in step."""
    q0 = np.array(arm.home)
    q1 = q0 + np.array([-0.5, -0.3, 0.2, -0.4, 0.2, 0.1, -0.2])
    bump = np.array([0.0, 0.0, 0.5, 0.0, 0.6, 0.0, 0.5])
    u = np.linspace(0.0, 1.0, 200)[:, None]
    return q0 + u * (q1 - q0) + np.sin(np.pi * u) * bump


def _peaks(arm, trajectory):
    variables = segment_likeness(arm, trajectory, SYMBOLS)["variables"]
    return {k: v["peaks"] for k, v in variables.items()}


def test_a_wobbly_path_gets_one_bell_per_goal_variable_within_the_limits(arm):
    world = CollisionWorld(arm, Scene())
    radii = world.motion_radii()
    q = _wobbly_corridor(arm)
    assert all(arm.within_limits(x) for x in q)
    # timed along its own spline, the path's goal variables have several bells
    spline = smooth_path([*q[::20], q[-1]], lambda x: True, radii, 0.005)
    before = _peaks(arm, bell_timed(arm, spline, 2.0, 0.01, 0.9).trajectory)
    assert max(before.values()) > 1, before

    path = corridor_path(arm, Space.CPSA, GOALS, Corridor(arm, q), arm.within_limits, radii, 0.005)
    assert isinstance(path, CorridorPath), path
    assert path.peaks == {"Ow": 1, "Pw": 1, "theta_sw": 1}
    timing = progress_timed(arm, path.spline, 0.5, 0.01, 0.9)
    trajectory = timing.trajectory
    np.testing.assert_allclose(trajectory.q[[0, -1]], q[[0, -1]], atol=1e-12)
    assert _peaks(arm, trajectory) == {"Pw": 1, "Ow": 1, "theta_sw": 1}
    report = validate_trajectory(arm, world, trajectory)
    assert report.ok, report
    assert report.max_acceleration_ratio <= 1.0 and report.max_velocity_ratio <= 1.0
    assert timing.bound in ("velocity", "acceleration")  # the nominal 0.5 s is too short


def test_a_path_that_fails_the_state_check_is_refused_with_its_reason(arm):
    radii = CollisionWorld(arm, Scene()).motion_radii()
    corridor = Corridor(arm, _wobbly_corridor(arm))
    refused = corridor_path(arm, Space.CPSA, GOALS, corridor, lambda x: False, radii, 0.005)
    assert isinstance(refused, str) and "fails the state check" in refused
    with pytest.raises(Exception, match="blend"):
        corridor_path(arm, Space.CPSA, GOALS, corridor, lambda x: True, radii, 0.005, 1.0)


def _bar_world(arm):
    bar = {
        "name": "bar",
        "shape": "cylinder",
        "radius": 0.005,
        "length": 1.0,
        "pose": {"xyz": [0.25, -0.16, 0.1], "rpy": [1.5708, 0, 0]},
    }
    return CollisionWorld(arm, scene_from_data({"obstacles": [bar]}))


def _around_the_bar(arm, world):
    q0 = arm.home.copy()
    q_goal = q0.copy()
    q_goal[0], q_goal[1] = -1.2, -0.6
    result = get_solver("rrt").solve(
        arm, world, _goal_segment(arm, q_goal), q0, time_budget=10.0, seed=0
    )
    assert result.status is SegmentStatus.REACHED, result.message
    np.testing.assert_allclose(result.q_final, q_goal, atol=1e-9)
    return result


def test_an_rrt_segment_around_a_bar_has_one_bell_per_goal_variable(arm):
    world = _bar_world(arm)
    result = _around_the_bar(arm, world)
    assert result.stats["smoothing"]["corridor"].startswith("A²ML path"), result.stats
    assert _peaks(arm, result.trajectory) == {"Pw": 1, "Ow": 1, "theta_sw": 1}
    report = validate_trajectory(arm, world, result.trajectory)
    assert report.ok and report.min_clearance > 0.0
    assert report.max_acceleration_ratio <= 1.0 and report.max_velocity_ratio <= 1.0


def test_without_an_a2ml_path_the_rrt_keeps_the_found_paths_spline(arm, monkeypatch):
    monkeypatch.setattr(rrt, "corridor_path", lambda *args, **kwargs: "refused by the test")
    world = _bar_world(arm)
    result = _around_the_bar(arm, world)
    smoothing = result.stats["smoothing"]
    assert smoothing["spline"] is True
    assert (
        smoothing["corridor"].startswith("the found path (") and "refused" in smoothing["corridor"]
    )
    report = validate_trajectory(arm, world, result.trajectory)
    assert report.ok and report.max_acceleration_ratio <= 1.0


def test_the_corridor_values_at_many_progresses_are_the_interpolations_one_at_a_time(arm):
    """The corridor evaluates a whole grid of s at once: each value is the one of its own
    definition — a rotation's straight value the slerp of its ends, the blended one the
    straight turned by `blend` of the corridor's deviation, θ_sw the short way round."""
    from scipy.spatial.transform import Rotation, Slerp

    corridor = Corridor(arm, _wobbly_corridor(arm))
    s = np.linspace(0.0, 1.0, 7)
    ends = Rotation.from_matrix(
        [corridor.start[StateVariable.O_W], corridor.end[StateVariable.O_W]]
    )
    slerp = Slerp([0.0, 1.0], ends)(s).as_matrix()
    straight = corridor.straight(StateVariable.O_W, s)
    np.testing.assert_allclose(straight, slerp, atol=1e-9)
    own = corridor.value(StateVariable.O_W, s)
    assert own.shape == (7, 3, 3)
    np.testing.assert_allclose(corridor.blended(StateVariable.O_W, s, 0.0), straight)
    half = corridor.blended(StateVariable.O_W, s, 0.5)
    for j in range(len(s)):
        deviation = Rotation.from_matrix(straight[j].T @ own[j]).as_rotvec()
        expected = straight[j] @ Rotation.from_rotvec(0.5 * deviation).as_matrix()
        np.testing.assert_allclose(half[j], expected, atol=1e-9)
        # half way in angle: the blended frame is as far from the straight as from the own
        a = Rotation.from_matrix(straight[j].T @ half[j]).magnitude()
        b = Rotation.from_matrix(half[j].T @ own[j]).magnitude()
        assert a == pytest.approx(b, abs=1e-9)
    swivel = corridor.straight(StateVariable.THETA_SW, s)
    a, b = (
        float(corridor.start[StateVariable.THETA_SW]),
        float(corridor.end[StateVariable.THETA_SW]),
    )
    change = np.remainder(b - a + np.pi, 2.0 * np.pi) - np.pi
    np.testing.assert_allclose(swivel, a + s * change, atol=1e-12)
    assert abs(swivel[-1] - swivel[0]) <= np.pi
    blended = corridor.blended(StateVariable.THETA_SW, s, 0.5)
    own_swivel = corridor.value(StateVariable.THETA_SW, s)
    difference = np.remainder(own_swivel - swivel + np.pi, 2.0 * np.pi) - np.pi
    np.testing.assert_allclose(blended, swivel + 0.5 * difference, atol=1e-12)


def test_a_path_the_duration_test_refuses_is_never_state_checked(arm):
    radii = CollisionWorld(arm, Scene()).motion_radii()
    corridor = Corridor(arm, _wobbly_corridor(arm))
    checked = []

    def valid(q):
        checked.append(q)
        return True

    seen = []

    def refuse(spline):
        seen.append(spline)
        return "too slow (the test)"

    refused = corridor_path(arm, Space.CPSA, GOALS, corridor, valid, radii, 0.005, refuse=refuse)
    assert refused == "too slow (the test)"
    assert len(seen) == 1 and not checked
    # let through, the same path is state-checked and returned, its spline the one tested
    path = corridor_path(
        arm, Space.CPSA, GOALS, corridor, valid, radii, 0.005, refuse=lambda s: seen.append(s)
    )
    assert isinstance(path, CorridorPath) and path.spline is seen[-1] and checked


def test_the_rrt_validates_each_returned_trajectory_once(arm, monkeypatch):
    """The A²ML path's trajectory is validated when it is chosen; the solver's own last
    validation reuses that report (the same trajectory) instead of validating it again."""
    counts: dict[int, int] = {}
    kept = []

    def counting(arm_, world_, trajectory, **kwargs):
        kept.append(trajectory)  # no id is reused while the test runs
        counts[id(trajectory)] = counts.get(id(trajectory), 0) + 1
        return validate_trajectory(arm_, world_, trajectory, **kwargs)

    monkeypatch.setattr(rrt, "validate_trajectory", counting)
    world = _bar_world(arm)
    result = _around_the_bar(arm, world)
    assert result.stats["smoothing"]["corridor"].startswith("A²ML path"), result.stats
    assert counts[id(result.trajectory)] == 1
    assert (
        result.stats["validation"] == validate_trajectory(arm, world, result.trajectory).to_data()
    )


def test_the_a2ml_path_ends_where_the_found_paths_spline_ends_bit_for_bit(arm, monkeypatch):
    """The next segment starts where this one ends: the A²ML path's trajectory starts at the
    segment's start and ends at the very configuration the spline's would (a last-bit
    difference there changes every later segment's search)."""
    world = _bar_world(arm)
    chosen = _around_the_bar(arm, world)
    assert chosen.stats["smoothing"]["corridor"].startswith("A²ML path"), chosen.stats
    monkeypatch.setattr(rrt, "corridor_path", lambda *args, **kwargs: "refused by the test")
    spline = _around_the_bar(arm, world)
    assert np.array_equal(chosen.trajectory.q[0], arm.home)
    assert np.array_equal(chosen.trajectory.q[-1], spline.trajectory.q[-1])
    assert np.array_equal(chosen.q_final, spline.q_final)


def test_a_corridor_keeps_its_last_configuration_when_the_path_ends_at_rest(arm):
    """Configurations that do not move are dropped; of the last few, the path's own last
    one stays (bit for bit: the segment ends there), not the first of them."""
    q = _wobbly_corridor(arm)
    last = q[-1] + 1e-14  # a hair from the one before: far below the 1e-12 share of travel
    corridor = Corridor(arm, np.vstack([q, last]))
    assert not np.array_equal(last, q[-1])
    assert np.array_equal(corridor.q[0], q[0]) and np.array_equal(corridor.q[-1], last)
    assert len(corridor.q) == len(q)
    assert corridor.s[-1] == 1.0 and np.all(np.diff(corridor.s) > 0.0)


def test_a_corridor_path_past_its_deadline_is_refused(arm):
    import time

    radii = CollisionWorld(arm, Scene()).motion_radii()
    corridor = Corridor(arm, _wobbly_corridor(arm))
    late = corridor_path(
        arm,
        Space.CPSA,
        GOALS,
        corridor,
        arm.within_limits,
        radii,
        0.005,
        deadline=time.perf_counter() - 1.0,
    )
    assert late == "the time budget ran out at s = 0.000"


@pytest.mark.slow  # an RRT run to its deadline
def test_the_rrt_tries_no_more_a2ml_paths_once_the_segments_budget_is_spent(arm, monkeypatch):
    """The A²ML path is a refinement: past the segment's time budget the RRT stops trying
    and keeps the spline's trajectory (ready, validated) with the reason."""
    import time

    calls = []

    def slow(*args, **kwargs):
        calls.append(args)
        deadline = args[-1]
        while time.perf_counter() <= deadline:
            time.sleep(0.01)
        return "refused by the test, late"

    monkeypatch.setattr(rrt, "corridor_path", slow)
    world = _bar_world(arm)
    q_goal = arm.home.copy()
    q_goal[0], q_goal[1] = -1.2, -0.6
    result = get_solver("rrt").solve(
        arm, world, _goal_segment(arm, q_goal), arm.home.copy(), time_budget=3.0, seed=0
    )
    assert result.status is SegmentStatus.REACHED, result.message
    assert len(calls) == 1
    corridor = result.stats["smoothing"]["corridor"]
    assert "refused by the test, late" in corridor and "time budget is spent" in corridor
    assert result.stats["smoothing"]["spline"] is True
    assert validate_trajectory(arm, world, result.trajectory).ok


def test_tries_that_build_the_same_path_are_run_once(arm, monkeypatch):
    from a2ml_tamp.backends.rrt.corridor_path import acting_options

    P_W, O_S, SW = StateVariable.P_W, StateVariable.O_S, StateVariable.THETA_SW
    # without a goal orientation, neither the orientation's own rate nor the wrist joints act
    assert acting_options(Space.CPSA, [P_W, SW], 0.0, False, True) == (0.0, False, False)
    assert acting_options(Space.CPSA, [P_W, SW], 0.0, True, False) == (0.0, False, False)
    assert acting_options(Space.CPSA, [P_W, SW], 0.5, False, True) == (0.5, False, False)
    # with one, they do; the own rate takes precedence over the wrist joints
    assert acting_options(Space.CPSA, GOALS, 0.0, False, True) == (0.0, False, True)
    assert acting_options(Space.CPSA, GOALS, 0.0, True, False) == (0.0, True, False)
    assert acting_options(Space.CPSA, GOALS, 0.0, True, True) == (0.0, False, True)
    assert acting_options(Space.HAT, [O_S], 0.0, True, False) == (0.0, False, False)
    # only P_w to a goal: nothing to blend
    assert acting_options(Space.CPSA, [P_W], 0.5, False, False) == (0.0, False, False)

    calls = []

    def refuse(*args, **kwargs):
        if args[3].knots == PATH_POINTS:  # a try over the whole corridor, not a via part
            calls.append(args[7:10])
        return "refused by the test"

    monkeypatch.setattr(rrt, "corridor_path", refuse)
    monkeypatch.setattr(
        rrt, "CORRIDOR_TRIES", ((0.0, False, True), (0.0, True, True), (0.0, True, False))
    )
    monkeypatch.setattr(rrt, "OTHER_SEARCHES", 0)  # one search's corridor, its tries once each
    result = _around_the_bar(arm, _bar_world(arm))
    corridor = result.stats["smoothing"]["corridor"]
    # once with the clearance margin, once collision-free only: each distinct try once a pass
    assert "; collision-free only: " in corridor
    assert calls == [(0.0, False, True), (0.0, True, False)] * 2
    assert corridor.count("the same path as blend 0, orientations at their own rate") == 2


def test_a_corridor_no_a2ml_path_passes_is_searched_again_with_the_next_seeds(monkeypatch):
    """Where no A²ML path through the found corridor passes, OTHER_SEARCHES more searches
    (the next seeds) are made and their corridors tried; with none passing either, the
    first search's trajectory is kept, every search's peaks in its stats."""
    arm = load_arm("coman_right_arm")
    seeds = []
    search = rrt.RrtSolver._search

    def counted(self, problem, space, seed, *args):
        seeds.append(seed)
        return search(self, problem, space, seed, *args)

    monkeypatch.setattr(rrt.RrtSolver, "_search", counted)
    monkeypatch.setattr(rrt, "corridor_path", lambda *args, **kwargs: "refused by the test")
    monkeypatch.setattr(rrt, "via_path", lambda *args, **kwargs: "refused by the test")
    result = _around_the_bar(arm, _bar_world(arm))
    assert result.status is SegmentStatus.REACHED
    assert seeds == [seeds[0] + k for k in range(1 + rrt.OTHER_SEARCHES)]
    other = result.stats["smoothing"]["other_searches"]
    assert [entry.split(":")[0] for entry in other] == [f"seed {s}" for s in seeds]
    assert result.stats["smoothing"]["corridor"].startswith("the found path")


def test_a_spline_whose_bell_is_one_per_goal_variable_is_kept_without_a_corridor(arm, monkeypatch):
    """In free space the found path is a straight joint motion: its spline's bell gives
    every goal variable one peak already (by the rule an A²ML path must pass, and by the
    likeness rule on the trajectory), and no A²ML path is built."""
    calls = []
    monkeypatch.setattr(
        rrt, "corridor_path", lambda *args, **kwargs: calls.append(args) or "unused"
    )
    world = CollisionWorld(arm, Scene())
    q0 = arm.home.copy()
    q_goal = q0 + np.array([-0.3, -0.2, 0.1, -0.2, 0.1, 0.05, -0.1])
    result = get_solver("rrt").solve(
        arm, world, _goal_segment(arm, q_goal), q0, time_budget=10.0, seed=0
    )
    assert result.status is SegmentStatus.REACHED, result.message
    smoothing = result.stats["smoothing"]
    assert smoothing["corridor"].startswith("not needed"), smoothing
    assert all(p <= 1 for p in smoothing["goal_peaks"].values()), smoothing
    assert not calls
    assert max(_peaks(arm, result.trajectory).values()) == 1
    assert validate_trajectory(arm, world, result.trajectory).ok


def _corridor_from_a_wrist_limit(arm):
    """A straight joint path whose wrist joint q6 starts at its upper limit and leaves it:
    the straight O_w (slerp) from its start needs q6 beyond the limit."""
    q0 = np.array([-0.358, -0.552, 0.373, -1.247, 0.266, arm.upper[5], 0.356])
    q1 = np.array([-0.045, -0.072, 0.070, -1.270, 0.152, 0.394, 0.106])
    u = np.linspace(0.0, 1.0, 200)[:, None]
    return q0 + u * (q1 - q0)


def test_a_straight_state_beyond_a_joint_limit_is_tracked_within_the_limits(arm):
    world = CollisionWorld(arm, Scene())
    radii = world.motion_radii()
    q = _corridor_from_a_wrist_limit(arm)
    corridor = Corridor(arm, q)
    walked = corridor_path(arm, Space.CPSA, GOALS, corridor, arm.within_limits, radii, 0.005)
    assert isinstance(walked, str) and "no IK within the limits" in walked, walked

    path = corridor_path(
        arm, Space.CPSA, GOALS, corridor, arm.within_limits, radii, 0.005, tracked=True
    )
    assert isinstance(path, CorridorPath) and path.tracked, path
    assert path.peaks == {"Pw": 1, "Ow": 1, "theta_sw": 1}
    samples = path.spline(np.linspace(0.0, 1.0, 2001))
    assert all(arm.within_limits(x) for x in samples)
    np.testing.assert_allclose(path.spline(np.array([0.0, 1.0])), q[[0, -1]], atol=1e-12)
    trajectory = progress_timed(arm, path.spline, 1.0, 0.01, 0.9, (q[0], q[-1])).trajectory
    assert _peaks(arm, trajectory) == {"Pw": 1, "Ow": 1, "theta_sw": 1}
    assert validate_trajectory(arm, world, trajectory).ok


def test_a_tracked_path_that_fails_the_state_check_is_refused(arm):
    radii = CollisionWorld(arm, Scene()).motion_radii()
    corridor = Corridor(arm, _corridor_from_a_wrist_limit(arm))
    refused = corridor_path(
        arm, Space.CPSA, GOALS, corridor, lambda x: False, radii, 0.005, tracked=True
    )
    assert isinstance(refused, str) and "fails the state check" in refused, refused
