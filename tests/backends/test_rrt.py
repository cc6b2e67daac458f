"""The RRT backend (sec. 5.3.2): constrained sampling keeps the path at every state, joint-space
search goes around obstacles, failures are results, runs are reproducible."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.backends.rrt.ompl_adapter import RealInterval, SamplingProblem, plan, planner_names
from a2ml_tamp.errors import UnknownNameError
from a2ml_tamp.execution import plan_action
from a2ml_tamp.language import parse
from a2ml_tamp.scene import CollisionWorld, scene_from_data, validate_trajectory


def _goal_segment(arm, q_goal, T=2.0):
    g = arm.cpsa(q_goal)
    text = (
        f"Pw Ow theta_sw^g(Pw={g.P_w.tolist()}, Ow=(f={g.f.tolist()}, p={g.p.tolist()}), "
        f"theta_sw={g.theta_sw!r}, T={T})"
    )
    return parse(text, start="segment")


def test_adapter_plans_around_a_thin_wall_and_reproduces():
    wall = lambda x: not (abs(x[0]) < 0.01 and x[1] < 0.8)  # noqa: E731  a 2 cm wall up to y = 0.8

    def motion(a, b):
        n = int(np.ceil(np.linalg.norm(b - a) / 0.005)) + 1
        return all(wall(a + (b - a) * t) for t in np.linspace(0, 1, n))

    problem = SamplingProblem(
        [RealInterval([-1, -1], [1, 1])],
        np.array([-0.5, 0.0]),
        [np.array([0.5, 0.0])],
        wall,
        motion,
    )
    for name in ("rrtconnect", "rrt", "rrtstar"):
        result = plan(problem, planner=name, seed=1, time_budget=0.5)
        assert result.found, name
        assert max(x[1] for x in result.path) >= 0.8  # over the wall's end
        assert all(motion(a, b) for a, b in zip(result.path, result.path[1:], strict=False))
    first, second = plan(problem, seed=3, time_budget=0.5), plan(problem, seed=3, time_budget=0.5)
    assert len(first.path) == len(second.path)
    assert all(np.array_equal(a, b) for a, b in zip(first.path, second.path, strict=True))
    assert set(planner_names()) >= {"rrtconnect", "rrt", "rrtstar", "informedrrtstar"}
    with pytest.raises(UnknownNameError, match="rrtconnect"):
        plan(problem, planner="astar")


@pytest.mark.slow
def test_the_simplified_path_does_not_depend_on_the_machines_speed():
    """The found path is simplified by whole rounds of OMPL's simplifier, not for a time:
    with the checks made slower once the search is done (a machine that got busy: here
    from the second simplification, `before_simplifying`), the same seed gives the same
    path. (Simplified for a time, as before, the slow run's path had other states.)"""
    import dataclasses
    import time

    def free(x):  # three 2 cm walls: a path that zig-zags
        return not (
            (abs(x[0]) < 0.01 and x[1] < 0.8) or (abs(abs(x[0]) - 0.25) < 0.01 and x[1] > -0.8)
        )

    def problem(pause):
        slow = [False]

        def motion(a, b):
            if slow[0]:
                time.sleep(pause)
            n = int(np.ceil(np.linalg.norm(b - a) / 0.005)) + 1
            return all(free(a + (b - a) * t) for t in np.linspace(0, 1, n))

        box = [RealInterval([-1, -1], [1, 1])]
        base = SamplingProblem(box, np.array([-0.5, 0.0]), [np.array([0.5, 0.0])], free, motion)
        return dataclasses.replace(base, before_simplifying=lambda: slow.__setitem__(0, True))

    fast = plan(problem(0.0), seed=5, time_budget=10.0)
    slow = plan(problem(4e-3), seed=5, time_budget=10.0)
    assert fast.found and slow.found
    assert slow.simplification_time > 2 * fast.simplification_time
    assert len(fast.path) == len(slow.path)
    assert all(np.array_equal(a, b) for a, b in zip(fast.path, slow.path, strict=True))


def test_no_simplification_round_begins_past_the_budget():
    """A round is whole, but none begins once the plan's budget is spent: the found path
    comes back as the search left it (a later deadline shortens it)."""
    from ompl import geometric as og

    from a2ml_tamp.backends.rrt import ompl_adapter

    free = lambda x: not (abs(x[0]) < 0.01 and x[1] < 0.8)  # noqa: E731  a 2 cm wall

    def motion(a, b):
        n = int(np.ceil(np.linalg.norm(b - a) / 0.005)) + 1
        return all(free(a + (b - a) * t) for t in np.linspace(0, 1, n))

    box = [RealInterval([-1, -1], [1, 1])]
    problem = SamplingProblem(box, np.array([-0.5, 0.0]), [np.array([0.5, 0.0])], free, motion)
    run = ompl_adapter._Run(problem, 2)
    run.set_ends([np.array([0.5, 0.0])])
    run.set_planner("rrt")
    assert str(run.setup.solve(2.0)) == "Exact solution"
    found = run.setup.getSolutionPath()
    late, spent = og.PathGeometric(found), og.PathGeometric(found)
    ompl_adapter.simplified(run.setup.getPathSimplifier(), spent, deadline=0.0)
    assert [list(x) for x in run.states(spent)] == [list(x) for x in run.states(found)]
    ompl_adapter.simplified(run.setup.getPathSimplifier(), late, deadline=float("inf"))
    assert late.length() < found.length()


def test_adapter_reports_exhaustion_within_budget():
    blocked = SamplingProblem(
        [RealInterval([-1, -1], [1, 1])],
        np.array([-0.5, 0.0]),
        [np.array([0.5, 0.0])],
        lambda x: abs(x[0]) > 0.01,
        lambda a, b: a[0] * b[0] > 0,
    )
    result = plan(blocked, time_budget=0.3)
    assert not result.found and result.status in ("approximate", "not_found")
    assert result.planning_time < 0.5 and result.invalid_motions > 0


@pytest.mark.parametrize("name", ["coman_right_arm", "centauro_right_arm", "human_right_arm"])
def test_constrained_segment_keeps_the_wrist_on_its_line(name):
    """P_w^p(linear, up 8 cm) with an O_w θ_sw goal: every sample of the trajectory has the
    wrist centre on the line through its start (sec. 5.3.2: the constraint holds by
    construction), and the result passes the validator."""
    arm = load_arm(name)
    q0 = arm.home
    c0 = arm.cpsa(q0)
    segment = parse(
        f"Pw^p(linear, d=[0,0,1], S=0.08, T=2) +Pa Ow theta_sw^g(Ow=(f={c0.f.tolist()}, "
        f"p={c0.p.tolist()}), theta_sw={c0.theta_sw + 0.4!r}, T=2)",
        start="segment",
    )
    world = CollisionWorld(arm)
    result = get_solver("rrt").solve(arm, world, segment, q0, time_budget=10.0, seed=0)
    assert result.status is SegmentStatus.REACHED, result.message
    offsets = np.array([arm.cpsa(q).P_w - c0.P_w for q in result.trajectory.q])
    sideways = np.linalg.norm(offsets[:, :2], axis=1)
    assert np.max(sideways) < 1e-6
    assert offsets[-1, 2] == pytest.approx(0.08, abs=1e-6)
    assert arm.cpsa(result.q_final).theta_sw == pytest.approx(c0.theta_sw + 0.4, abs=1e-6)
    assert validate_trajectory(arm, world, result.trajectory).ok
    speed = np.abs(result.trajectory.qd) / arm.velocity_limit
    assert np.max(speed) <= 0.9 + 1e-9


def test_joint_space_search_goes_around_a_bar_and_the_validator_agrees():
    arm = load_arm("coman_right_arm")
    q0 = arm.home.copy()
    q_goal = q0.copy()
    q_goal[0], q_goal[1] = -1.2, -0.6
    bar = {
        "name": "bar",
        "shape": "cylinder",
        "radius": 0.005,
        "length": 1.0,
        "pose": {"xyz": [0.25, -0.16, 0.1], "rpy": [1.5708, 0, 0]},
    }
    world = CollisionWorld(arm, scene_from_data({"obstacles": [bar]}))
    result = get_solver("rrt").solve(
        arm, world, _goal_segment(arm, q_goal), q0, time_budget=10.0, seed=2
    )
    assert result.status is SegmentStatus.REACHED, result.message
    np.testing.assert_allclose(result.q_final, q_goal, atol=1e-9)
    report = validate_trajectory(arm, world, result.trajectory)
    assert report.ok and report.min_clearance > 0.0
    assert result.stats["mode"] == "joint space"


def test_failures_are_results_with_reasons():
    arm = load_arm("coman_right_arm")
    q0 = arm.home
    # a goal inside a box that fills the space in front of the robot: every goal IK collides
    q_goal = q0.copy()
    q_goal[0] = -1.0
    goal_wrist = arm.pose(q_goal).wrist
    box = {
        "name": "block",
        "shape": "box",
        "size": [0.2, 0.2, 0.2],
        "pose": {"xyz": goal_wrist.tolist()},
    }
    world = CollisionWorld(arm, scene_from_data({"obstacles": [box]}))
    result = get_solver("rrt").solve(arm, world, _goal_segment(arm, q_goal), q0, time_budget=2.0)
    assert result.status is SegmentStatus.NO_VALID_GOAL
    assert "collide" in result.message and "pair " in result.message and "–block" in result.message
    assert " mm" in result.message  # the pair and its distance, as the QP's stall says it
    # the whole action: the RRT, then the QP, both reasons in full in the failure's message
    action = plan_action(arm, world, q0, _goal_segment(arm, q_goal))
    assert not action.ok
    assert action.message.startswith("segment 1: rrt: no_valid_goal (no valid goal")
    assert "; then qp: " in action.message
    reasons = [reason for _, _, reason in action.segments[0].attempts]
    assert len(reasons) == 2 and all(reason in action.message for reason in reasons)
    # a goal beyond the arm's reach
    far = parse(
        "Pw Ow theta_sw^g(Pw=[0.6, 0, 0], Ow=(f=[1,0,0], p=[0,1,0]), theta_sw=0, T=1)",
        start="segment",
    )
    result = get_solver("rrt").solve(arm, CollisionWorld(arm), far, q0, time_budget=2.0)
    assert result.status is SegmentStatus.NO_VALID_GOAL and "spans" in result.message


def test_time_parameterisation_bounds_the_rate_between_samples_as_the_validator_does():
    """_max_rates measures the cubic Hermite curve the validator checks: at the samples, at
    each interval's extremum of the (quadratic) rate, and by finite differences — checked
    against the curve evaluated densely. A trajectory whose sample velocities are within
    the limits can exceed them between samples; the RRT scales its duration by this
    measure, so its trajectories pass the validator's velocity check."""
    from a2ml_tamp.backends.rrt.solver import _max_rates
    from a2ml_tamp.trajectory import JointTrajectory

    rng = np.random.default_rng(4)
    t = np.cumsum(rng.uniform(0.01, 0.05, 40))
    t -= t[0]
    q = np.cumsum(rng.normal(0.0, 0.05, (40, 7)), axis=0)
    qd = rng.normal(0.0, 1.0, (40, 7))
    trajectory = JointTrajectory(t, q, qd)
    dense = []
    for k in range(len(t) - 1):
        h = t[k + 1] - t[k]
        s = np.linspace(0.0, 1.0, 2001)[:, None]
        # d/dt of the Hermite basis on [t_k, t_k+1]
        rate = (
            (6 * s**2 - 6 * s) * (q[k] - q[k + 1]) / h
            + (3 * s**2 - 4 * s + 1) * qd[k]
            + (3 * s**2 - 2 * s) * qd[k + 1]
        )
        dense.append(np.max(np.abs(rate), axis=0))
    expected = np.maximum(
        np.max(dense, axis=0), np.max(np.abs(np.diff(q, axis=0)) / np.diff(t)[:, None], axis=0)
    )
    np.testing.assert_allclose(_max_rates(trajectory), expected, rtol=1e-5)
    assert np.all(_max_rates(trajectory) >= np.max(np.abs(qd), axis=0))


def test_plain_ompl_motion_check_misses_a_thin_wall_that_ours_sees():
    """`motion_is_valid=None` leaves OMPL's own discrete motion check (is_valid every 1 % of
    the space's extent, here 0.01 × 2√2 = 0.028) — what the benchmark compares with. A
    4 mm wall falls between two of its checks on the direct motion (x = −0.5 + 0.028 k
    steps from −0.019 to +0.009), so plain OMPL connects start and goal straight through
    it; our 5 mm-dense check cannot."""
    wall = lambda x: not (abs(x[0]) < 0.002 and x[1] < 0.8)  # noqa: E731

    def dense(a, b):
        n = int(np.ceil(np.linalg.norm(b - a) / 0.001)) + 1
        return all(wall(a + (b - a) * t) for t in np.linspace(0, 1, n))

    def problem(motion):
        return SamplingProblem(
            [RealInterval([-1, -1], [1, 1])],
            np.array([-0.5, 0.0]),
            [np.array([0.5, 0.0])],
            wall,
            motion,
        )

    plain = plan(problem(None), seed=0, time_budget=0.5)
    assert plain.found and plain.motions_checked == 0  # OMPL's validator, not ours
    assert not all(dense(a, b) for a, b in zip(plain.path, plain.path[1:], strict=False))
    ours = plan(problem(dense), seed=0, time_budget=0.5)
    assert ours.found and all(dense(a, b) for a, b in zip(ours.path, ours.path[1:], strict=False))


def test_the_simplifier_keeps_a_margin_made_stricter_after_the_search():
    """`before_simplifying` makes the checks stricter between the search and the
    simplification: the result's path (simplified again from the search's) keeps 5 cm from
    the wall's tip at every vertex and along every motion; `tight_path`, simplified with
    the search's own checks, is pulled closer."""
    margin = [0.0]

    def clear(x):  # distance to the 2 cm wall x ∈ [−0.01, 0.01], y ≤ 0.8, beyond the margin
        dx = max(abs(x[0]) - 0.01, 0.0)
        dy = max(x[1] - 0.8, 0.0)
        return float(np.hypot(dx, dy)) > margin[0] if (dx or dy) else False

    def motion(a, b):
        n = int(np.ceil(np.linalg.norm(b - a) / 0.002)) + 1
        return all(clear(a + (b - a) * t) for t in np.linspace(0, 1, n))

    def stricter():
        margin[0] = 0.05

    problem = SamplingProblem(
        [RealInterval([-1, -1], [1, 1])],
        np.array([-0.5, 0.0]),
        [np.array([0.5, 0.0])],
        clear,
        motion,
        before_simplifying=stricter,
    )
    result = plan(problem, seed=1, time_budget=1.0)
    assert result.found and result.tight_path is not None
    assert margin[0] == 0.05
    assert all(motion(a, b) for a, b in zip(result.path, result.path[1:], strict=False))

    def closest(path):
        tip = np.array([0.0, 0.8])
        return min(
            float(np.linalg.norm(a + (b - a) * t - tip))
            for a, b in itertools.pairwise(path)
            for t in np.linspace(0, 1, 200)
        )

    assert closest(result.path) > 0.05
    assert closest(result.tight_path) < closest(result.path)


def test_goal_configurations_with_room_from_the_limits_come_first():
    """The nearest goal configuration first, unless it lies within GOAL_ROOM of a joint
    limit and another does not (Centauro's second reach of shelf_pick_place/swap: j_arm2_1
    0.14 rad from its limit, the other branch 0.55 rad clear)."""
    from a2ml_tamp.backends.rrt.solver import GOAL_ROOM, _room_first

    arm = load_arm("centauro_right_arm")
    start = 0.5 * (arm.lower + arm.upper)
    tight = np.array([1.46, -1.29, -2.31, -1.10, -1.84, 0.96, 0.42])
    roomy = np.array([-1.68, -2.20, 0.84, -1.10, -1.84, 0.96, 0.42])
    assert arm.upper[0] - tight[0] < GOAL_ROOM
    ordered = _room_first(arm, [tight, roomy], start)
    assert [q is roomy for q in ordered] == [True, False]
    also_roomy = roomy + 0.01
    assert [q is roomy for q in _room_first(arm, [roomy, also_roomy], start)] == [True, False]


def test_a_joint_the_start_holds_near_its_limit_has_room_at_the_goal_as_far_from_it():
    """A goal as close to a limit as the start (within ROOM_SLACK) keeps its place: the
    action did not bring the joint there (the Panda's raise-hand after push_box's drop,
    panda_joint7 0.084 rad from its limit at the start, 0.083 at the nearest goal; the roomy
    goal turned panda_joint5 and panda_joint7 by π each). Closer than that, it goes last."""
    from a2ml_tamp.backends.rrt.solver import ROOM_SLACK, _room_first

    arm = load_arm("panda_arm")
    start = np.array([0.272, -1.757, -1.872, -3.065, 0.546, 3.459, 2.813])
    near = np.array([1.534, -1.026, -0.870, -1.485, 0.5445, 3.460, 2.8144])
    turned = np.array([1.534, -1.026, -0.870, -1.485, -2.597, 2.823, -0.327])
    assert [q is near for q in _room_first(arm, [near, turned], start)] == [True, False]
    closer = near.copy()
    closer[6] = start[6] + 2 * ROOM_SLACK  # nearer its upper limit than the start
    assert [q is closer for q in _room_first(arm, [closer, turned], start)] == [False, True]


def test_a_swivel_goal_beyond_pi_is_a_coordinate_within_the_angle_bounds():
    """Opt1 gives θ_sw goals such as 3.237 rad; OMPL's SO(2) takes [-π, π] and never
    accepted the goal state: the constrained search checked its start and then waited out
    its whole budget for a goal (Centauro's point-at of the lift: 1 state in 8 s)."""
    import math

    from a2ml_tamp.backends.rrt.space import ConstrainedSpace

    arm = load_arm("centauro_right_arm")
    q = np.array([0.69, -0.96, -1.37, -1.50, 0.0, 0.77, 0.74])
    segment = parse("Ow Pw^p(void, T=1) +Pa Ow Pw^-g(G=3.2371918157482154, T=1)")
    space = ConstrainedSpace(arm, segment, q)
    found = space.goal()
    assert found is not None
    goal_x, _ = found
    assert -math.pi <= goal_x[-1] <= math.pi
    assert goal_x[-1] == pytest.approx(3.2371918157482154 - 2 * math.pi)
