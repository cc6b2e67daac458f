"""The A²ML path through a corridor in movements rest to rest through via states
(a2ml_tamp.backends.rrt.via_path): where the straight path over the whole corridor leaves
it, each part's path is one bell per goal variable, the parts meet at rest at corridor
configurations, and the recursion stays within its bound."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.rrt import via_path as via
from a2ml_tamp.backends.rrt.corridor_path import Corridor, CorridorPath, corridor_path
from a2ml_tamp.language import Space, StateVariable
from a2ml_tamp.outputs.likeness import segment_likeness
from a2ml_tamp.scene import CollisionWorld, Scene, validate_trajectory

GOALS = [StateVariable.P_W, StateVariable.O_W, StateVariable.THETA_SW]
SYMBOLS = [v.symbol for v in GOALS]


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def _swinging_corridor(arm):
    """A joint path whose hand and elbow swing far out and back on the way."""
    q0 = np.array(arm.home)
    q1 = q0 + np.array([-0.5, -0.3, 0.2, -0.4, 0.2, 0.1, -0.2])
    bump = np.array([0.0, 0.0, 0.8, 0.0, 0.9, 0.0, 0.8])
    u = np.linspace(0.0, 1.0, 200)[:, None]
    return q0 + u * (q1 - q0) + np.sin(np.pi * u) * bump


def _tube(arm, q, width):
    """A state check that stands for the obstacles: within `width` [rad] of the corridor."""

    def valid(x):
        return arm.within_limits(x) and float(np.min(np.linalg.norm(q - x, axis=1))) <= width

    return valid


@pytest.mark.parametrize("width", [0.1, 0.2])
def test_a_swing_out_and_back_gets_one_bell_per_variable_in_each_movement(arm, width):
    world = CollisionWorld(arm, Scene())
    radii = world.motion_radii()
    q = _swinging_corridor(arm)
    valid = _tube(arm, q, width)
    found = Corridor(arm, q)
    whole = corridor_path(arm, Space.CPSA, GOALS, found, valid, radii, 0.005)
    assert isinstance(whole, str) and "state check" in whole  # straight leaves the tube

    def build(part):
        return corridor_path(arm, Space.CPSA, GOALS, part, valid, radii, 0.005)

    path = via.via_path(arm, found, build, whole)
    assert isinstance(path, via.ViaPath), path
    assert 2 <= path.movements <= via.MAX_MOVEMENTS
    trajectory, times = via.via_trajectory(arm, found, path, 0.01, 0.9)
    # exact at the ends and at the via states, which are the corridor's own configurations
    np.testing.assert_array_equal(trajectory.q[[0, -1]], q[[0, -1]])
    for (first, _, _), t in zip(path.parts[1:], times, strict=True):
        k = int(np.argmin(np.abs(trajectory.t - t)))
        assert trajectory.t[k] == pytest.approx(t)
        np.testing.assert_array_equal(trajectory.q[k], found.q[first])
        np.testing.assert_array_equal(trajectory.qd[k], 0.0)  # at rest: C¹ through the via
    assert all(valid(x) for x in trajectory.q)
    report = validate_trajectory(arm, world, trajectory)
    assert report.ok, report
    assert report.max_acceleration_ratio <= 1.0 and report.max_velocity_ratio <= 1.0
    likeness = segment_likeness(arm, trajectory, SYMBOLS)
    assert likeness["movements"] == path.movements
    for symbol in SYMBOLS:
        assert likeness["variables"][symbol]["movement_peaks"] == [1] * path.movements
    assert likeness["wrist"]["movement_peaks"] == [1] * path.movements


def test_a_joint_limit_the_whole_path_leaves_is_kept_by_its_parts(arm):
    """A corridor that runs along a joint's limit and back: the straight states of the
    whole corridor leave the limit (no IK within it, or the check refuses them); the
    parts, split where it turns, stay within."""
    world = CollisionWorld(arm, Scene())
    radii = world.motion_radii()
    q = _swinging_corridor(arm)
    upper = float(np.max(q[:, 2])) - 0.05  # joint 3 may not swing quite as far

    def valid(x):
        return arm.within_limits(x) and x[2] <= upper + 0.3 and _tube(arm, q, 0.12)(x)

    found = Corridor(arm, q)
    whole = corridor_path(arm, Space.CPSA, GOALS, found, valid, radii, 0.005)
    assert isinstance(whole, str)
    path = via.via_path(
        arm, found, lambda p: corridor_path(arm, Space.CPSA, GOALS, p, valid, radii, 0.005), whole
    )
    assert isinstance(path, via.ViaPath), path
    trajectory, _ = via.via_trajectory(arm, found, path, 0.01, 0.9)
    assert validate_trajectory(arm, world, trajectory).ok
    assert all(valid(x) for x in trajectory.q)


def test_the_recursion_never_builds_more_parts_than_allowed(arm):
    found = Corridor(arm, _swinging_corridor(arm))
    built = []

    def refuse(part):
        built.append(len(part.s))
        return "it fails the state check near s = 0.500"

    for allowed in (1, 2, 4, 6):
        built.clear()
        assert isinstance(via.via_path(arm, found, refuse, "peaks", allowed), str)
        # a split into n parts builds at most 2 (n − 1) of them
        assert len(built) <= max(0, 2 * (allowed - 1))
        assert all(n >= via.MIN_PART_POINTS for n in built)


def test_parts_are_split_where_the_ik_walk_failed_else_at_the_turn(arm):
    found = Corridor(arm, _swinging_corridor(arm))
    at = via.split_index(found, 0, "blend 0: the IK branch jumps at s = 0.300")
    assert abs(found.s[at] - 0.3) < 0.02
    turn = via.split_index(found, 0, "it fails the state check near s = 0.040")
    assert 80 <= turn <= 120  # the swing's turning point, not the named s
    short = Corridor(arm, _swinging_corridor(arm)[: 2 * via.MIN_PART_POINTS - 1])
    assert via.split_index(short, 0, "peaks") is None


def test_an_accepted_part_is_one_movement(arm):
    found = Corridor(arm, _swinging_corridor(arm))
    radii = CollisionWorld(arm, Scene()).motion_radii()
    calls = []

    def build(part):
        calls.append(part)
        path = corridor_path(arm, Space.CPSA, GOALS, part, lambda x: True, radii, 0.005)
        assert isinstance(path, CorridorPath)
        return path

    path = via.via_path(arm, found, build, "peaks {'Ow': 2}")
    assert isinstance(path, via.ViaPath) and path.movements == 2 and len(calls) == 2


def test_the_rrt_takes_a_via_path_where_no_whole_corridor_path_passes(arm, monkeypatch):
    """Every try over the whole corridor refused (as where the corridor changes IK branch):
    the RRT splits the corridor at via states; the segment's trajectory is the movements
    rest to rest, validated, one bell per goal variable in each, described in its stats
    and its message."""
    from a2ml_tamp.backends.base import SegmentStatus
    from a2ml_tamp.backends.registry import get_solver
    from a2ml_tamp.backends.rrt import solver as rrt
    from a2ml_tamp.backends.rrt.corridor_path import PATH_POINTS
    from tests.backends.test_corridor_path import _bar_world, _goal_segment

    real = rrt.corridor_path

    def whole_refused(arm_, space, goals, corridor, *args, **kwargs):
        if corridor.knots == PATH_POINTS:  # the whole corridor, not a part of it
            return "the IK branch jumps at s = 0.500 (refused by the test)"
        return real(arm_, space, goals, corridor, *args, **kwargs)

    monkeypatch.setattr(rrt, "corridor_path", whole_refused)
    world = _bar_world(arm)
    q0 = arm.home.copy()
    q_goal = q0.copy()
    q_goal[0], q_goal[1] = -1.2, -0.6
    result = get_solver("rrt").solve(
        arm, world, _goal_segment(arm, q_goal), q0, time_budget=10.0, seed=0
    )
    assert result.status is SegmentStatus.REACHED, result.message
    smoothing = result.stats["smoothing"]
    via_stats = smoothing["via"]
    count = via_stats["movements"]
    assert 2 <= count <= via.MAX_MOVEMENTS
    assert len(via_stats["times"]) == len(via_stats["s"]) == count - 1
    assert f"A²ML path in {count} movements through {count - 1} via states" in result.message
    np.testing.assert_allclose(result.q_final, q_goal, atol=1e-9)
    trajectory = result.trajectory
    for t in via_stats["times"]:
        k = int(np.argmin(np.abs(trajectory.t - trajectory.t[0] - t)))
        np.testing.assert_array_equal(trajectory.qd[k], 0.0)
    report = validate_trajectory(arm, world, trajectory)
    assert report.ok and report.min_clearance > 0.0
    assert report.max_acceleration_ratio <= 1.0 and report.max_velocity_ratio <= 1.0
    likeness = segment_likeness(arm, trajectory, SYMBOLS)
    assert likeness["movements"] == count
    assert all(v["movement_peaks"] == [1] * count for v in likeness["variables"].values())


def test_a_via_path_is_split_at_the_turn_where_tracking_passed_the_walk_failure():
    """The first split: where the IK walk failed, unless a try tracked past the failure by
    differential IK failed by its peaks only (then at the corridor's turn: `split_index`
    of a peaks reason); with `at_turn` False always where the walk failed."""
    from a2ml_tamp.backends.rrt.solver import _split_reason

    walk = "blend 0: no IK within the limits at s = 0.023"
    tracked = "blend 0, tracked by differential IK: peaks {'theta_sw': 1, 'Pw': 2}"
    assert _split_reason([walk, tracked], True) == "peaks {'theta_sw': 1, 'Pw': 2}"
    assert _split_reason([walk, tracked], False) == walk
    ended = "blend 0, tracked by differential IK: the tracked path ends 2.95 rad from the end"
    assert _split_reason([walk, ended], True) == walk  # tracking did not pass it
    assert _split_reason(["blend 0: peaks {'Ow': 2}"], True) == "blend 0: peaks {'Ow': 2}"


def test_a_part_whose_wrist_crosses_the_singularity_is_split_at_the_crossing(arm):
    """q6 passes the arm's singular q6 along the corridor (q5, q7 flip by π between the
    wrist's IK branches on either side; COMAN's at π/2, where axes 5 and 7 lie in line): a
    walk that ended on the other branch, or peaks, split where q6 is nearest it, so each
    part keeps to one branch; an IK failure's named s still comes first; a q6 that only
    nears it and turns back is no crossing (the turn is taken)."""
    singular = arm.wrist_singular_q6
    assert singular == pytest.approx(math.pi / 2)
    q = _swinging_corridor(arm)
    crossing = q.copy()
    crossing[:, 5] = singular + np.linspace(0.6, -0.4, len(q))  # through it at 60 %
    found = Corridor(arm, crossing)
    at = via.split_index(found, 0, "it ends 3.14 rad from the corridor's end configuration")
    offset = np.abs(crossing[:, 5] - singular)
    assert offset[at] == pytest.approx(float(np.min(offset)))
    assert 110 <= at <= 130
    assert via.split_index(found, 0, "peaks {'Ow': 1, 'Pw': 2}") == at
    named = via.split_index(found, 0, "blend 0: the IK branch jumps at s = 0.300")
    assert abs(found.s[named] - 0.3) < 0.02
    # a state check names a detour, not a branch: at the turn, unless every part splits
    # at its crossing (`AT_CROSSINGS`)
    checked = "it fails the state check near s = 0.040"
    assert via.split_index(found, 0, checked) == via._farthest_from_chord(found.q) != at
    assert via.split_index(found, 0, checked, crossings=True) == at
    touching = q.copy()
    touching[:, 5] = singular + 0.02 + 0.5 * np.abs(np.linspace(-1.0, 1.0, len(q)))  # turns
    near = Corridor(arm, touching)
    assert via._wrist_crossing(near.q, singular) is None
    turn = via.split_index(near, 0, "it ends 3.14 rad from the corridor's end configuration")
    assert turn == via._farthest_from_chord(near.q) and 80 <= turn <= 120


def test_a_via_path_refused_where_the_walk_failed_is_tried_once_more_at_the_turn():
    """The split tries: at the turn or where the walk failed (`_split_reason`), then, if
    those are refused, by a reason that names no s (`via_path` splits at the wrist's
    crossing of the singularity, else at the corridor's turn)."""
    from a2ml_tamp.backends.rrt.solver import _split_reasons

    walk = "blend 0: the IK branch jumps at s = 0.256"
    reasons = _split_reasons([walk, "blend 0, tracked by differential IK: it fails the check"])
    assert [r for _, r in reasons] == [walk, walk, via.AT_CROSSINGS]
    assert via._FAILING_S.search(via.AT_CROSSINGS) is None
    arm = load_arm("coman_right_arm")
    found = Corridor(arm, _swinging_corridor(arm))
    assert via._wrist_crossing(found.q, arm.wrist_singular_q6) is None
    assert 80 <= via.split_index(found, 0, via.AT_CROSSINGS) <= 120


def test_a_part_is_judged_by_its_peaks_when_timed_as_its_movement(arm):
    """`timed_peaks` times a part's A²ML path as `via_trajectory` times its movement and
    counts each variable's peaks by the likeness rule: one each along a straight path, two
    where the path halts halfway (dq/ds = 0 at s = 0.5)."""
    from scipy.interpolate import CubicSpline

    found = Corridor(arm, _swinging_corridor(arm)[:100])  # out to the swing's turn
    radii = CollisionWorld(arm, Scene()).motion_radii()
    straight = corridor_path(arm, Space.CPSA, GOALS, found, lambda x: True, radii, 0.005)
    assert isinstance(straight, CorridorPath)
    peaks = via.timed_peaks(arm, found, straight, [*SYMBOLS, "Pw"], 0.01, 0.9)
    assert peaks == {"Pw": 1, "Ow": 1, "theta_sw": 1}
    s = np.linspace(0.0, 1.0, 101)
    halting = s + np.sin(2.0 * np.pi * s) / (2.0 * np.pi)  # at rest in s at s = 0.5
    q0, q1 = found.q[0], found.q[-1]
    spline = CubicSpline(s, q0 + np.outer(halting, q1 - q0), axis=0)
    halted = CorridorPath(spline, 0.0, False, False, {})
    assert via.timed_peaks(arm, found, halted, ["Pw"], 0.01, 0.9) == {"Pw": 2}


def test_a_part_too_short_to_split_is_built_again_at_twice_the_knots(arm):
    """A part whose spline has more peaks between its knots than at them, and too few
    configurations to split, is built once more at twice the knots; other refusals are
    not retried."""
    found = Corridor(arm, _swinging_corridor(arm)[:40], knots=20)  # its parts at the floor
    radii = CollisionWorld(arm, Scene()).motion_radii()
    knots = []

    def build(part):
        knots.append(part.knots)
        if part.knots <= via.MIN_PART_KNOTS:  # as a spline too coarse between its knots
            return f"{via.BETWEEN} {{'Pw': 2}}"
        return corridor_path(arm, Space.CPSA, GOALS, part, lambda x: True, radii, 0.005)

    path = via.via_path(arm, found, build, "peaks {'Pw': 2}")
    assert isinstance(path, via.ViaPath) and path.movements == 2, path
    assert knots == [via.MIN_PART_KNOTS, 2 * via.MIN_PART_KNOTS] * 2
    assert all(part.spline.x.size >= 2 * via.MIN_PART_KNOTS for _, _, part in path.parts)
    knots.clear()
    refused = via.via_path(arm, found, lambda p: knots.append(p.knots) or "it fails", "peaks")
    assert isinstance(refused, str) and knots == [via.MIN_PART_KNOTS]


def test_the_wrist_crossing_is_where_the_arm_s_wrist_is_singular(arm):
    """Where axes 5 and 7 lie in line (J_tr's least singular value 0): q6 = 0 or π for
    Centauro and the Panda (the Panda's π within its limits, 0 just outside), ±π/2 for
    COMAN; a q6 through 0 is a crossing for Centauro, none for COMAN, and a q6 through π is
    the Panda's."""
    panda, centauro = load_arm("panda_arm"), load_arm("centauro_right_arm")
    for each, singular in ((arm, math.pi / 2), (panda, 0.0), (centauro, 0.0)):
        assert each.wrist_singular_q6 == pytest.approx(singular)
        low, high = np.asarray(each.lower), np.asarray(each.upper)
        q = low + np.array([0.37, 0.61, 0.29, 0.55, 0.42, 0.0, 0.66]) * (high - low)  # generic
        for q6, in_line in ((singular, True), (singular + math.pi, True), (singular + 0.8, False)):
            q[5] = q6
            least = float(np.linalg.svd(each.jacobian_hat(q), compute_uv=False)[-1])
            assert (least < 1e-9) is in_line
    through_zero = np.zeros((50, 7))
    through_zero[:, 5] = np.linspace(0.4, -0.4, 50)
    assert via._wrist_crossing(through_zero, arm.wrist_singular_q6) is None
    assert via._wrist_crossing(through_zero, centauro.wrist_singular_q6) in (24, 25)
    through_pi = through_zero.copy()
    through_pi[:, 5] += math.pi
    assert via._wrist_crossing(through_pi, panda.wrist_singular_q6) in (24, 25)
