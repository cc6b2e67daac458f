"""Sec. 6.3, figs. 10–12: with a column in the way, the A²ML action (fig. 9 a, MS1 by the RRT)
reaches the goal clear of it within the limits; the GPM collides on the straight wrist path
and breaks joint limits — joints 4 and 6, as in the paper — on the three semi-elliptic
detours (experiments/fig10_12.py; the set-up and its reasons are in its docstring)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.decompose.decomposition import decompose
from a2ml_tamp.execution import parse_constraints
from a2ml_tamp.language import StateVariable
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from experiments import fig10_12
from experiments.common import AXES, G1_O_W, G1_P_W, fig9_action

pytestmark = pytest.mark.slow  # the paper's experiments, each a planned motion


@pytest.fixture(scope="module")
def outcome() -> fig10_12.Fig10Result:
    return fig10_12.run(seed=0)


def test_the_column_stands_in_front_of_the_middle_of_the_straight_wrist_path(outcome):
    arm, path = outcome.arm, outcome.path
    shoulder = arm.pose(arm.home).shoulder
    offset = np.append(outcome.column_xy - shoulder[:2], 0.0) - path.middle
    assert offset @ path.normal == pytest.approx(fig10_12.COLUMN_AHEAD, abs=1e-9)
    assert abs(offset @ path.direction) < 0.02  # on the bisecting plane (up to the path's slope)
    # start and goal are clear of it
    assert outcome.world.clearance(outcome.q_start) > 0.02
    assert outcome.world.clearance(outcome.a2ml.q_final) > 0.01


def test_a2ml_action_goes_around_the_column_within_the_limits(outcome):
    arm, result = outcome.arm, outcome.a2ml
    assert result.ok, result.message
    assert result.segments[0].backend == "rrt"  # MS1 by the RRT, as in the paper
    report = validate_trajectory(arm, outcome.world, result.trajectory)
    assert report.ok and report.max_limit_violation == 0.0
    for distances in outcome.distances.values():  # fig. 11: every body stays clear
        assert np.min(distances) > 0.0
    # the joint-space RRT's path (OMPL's simplifier, the spline) keeps the safety distance:
    # the checks sample the spline every 5 mm of the arm's motion, so it may dip by that much
    for record in result.segments:
        if record.backend != "rrt" or record.result.stats["mode"] != "joint space":
            continue
        margin = record.result.stats["clearance_margin"]
        assert margin > 0.009  # 1 cm, or 90 % of an end's own clearance if that is less
        segment = record.result.trajectory
        assert validate_trajectory(arm, outcome.world, segment).min_clearance > margin - 0.005
    assert report.min_clearance > 0.009  # the whole action (0.2 mm without the margin)
    state = arm.cpsa(result.q_final)  # the fig. 9 goal: G1 …
    assert np.linalg.norm(state.P_w - G1_P_W) < 1e-3
    assert math.acos(min(1.0, (np.trace(state.O_w @ G1_O_W.T) - 1) / 2)) < 1e-2
    g4 = float(result.decomposition.optimisations[0].values[StateVariable.THETA_SW])
    assert abs(math.remainder(state.theta_sw - g4, 2 * math.pi)) < 1e-2  # … and G4


def test_fig9_parameters_would_run_into_the_column(outcome):
    """Why the action is decomposed with the column present: fig. 9 (a)'s own MS1 end, found
    in free space, is closer to the column than the 0.01 m safety distance."""
    arm = outcome.arm
    goal, path = parse_constraints(fig9_action(AXES["a"]))
    free = decompose(arm, goal, path, outcome.q_start, clearance=CollisionWorld(arm).clearance)
    assert free.feasible
    assert outcome.world.clearance(free.optimisations[1].q) < 0.01


def test_gpm_on_the_straight_wrist_path_hits_the_column(outcome):
    run = outcome.gpm_straight
    assert run.result.status is SegmentStatus.UNSAFE
    assert "RWrMot3" in run.column_collisions  # the hand sweeps through it
    assert run.report.min_clearance < -0.03  # not a graze: it passes through


def test_gpm_on_the_detours_breaks_the_limits_of_joints_4_and_6(outcome):
    arm = outcome.arm
    axis = np.append(outcome.column_xy, 0.0)
    normal = outcome.path.normal
    elbow, wrist = arm.joint_names[3], arm.joint_names[5]  # RElbj, RWrj1
    for run, plane in zip(outcome.gpm_detours, fig10_12.DETOUR_PLANES, strict=True):
        # the commanded detour's farthest point is 0.2 m from the column's axis along the
        # normal ("x direction", footnote 8): the GPM tracked it (its wrist samples)
        reach = np.max((axis - run.wrist_path) @ normal)
        assert reach == pytest.approx(fig10_12.DETOUR_DISTANCE, abs=2e-3), plane
        assert run.result.status is SegmentStatus.UNSAFE
        excess = run.limit_excess
        # the wrist's abduction (±30° on COMAN) on every plane
        assert excess.get(wrist, 0.0) > math.radians(10.0), (plane, excess)
        assert set(excess) <= {elbow, wrist, arm.joint_names[1]}, excess
    # and the elbow flexes past its stop (−135°) on the −30° (tilted up) and 0° planes; on
    # +30° (tilted down) it only just reaches it
    assert outcome.gpm_detours[0].limit_excess[elbow] > math.radians(3.0)
    assert outcome.gpm_detours[1].limit_excess[elbow] > math.radians(3.0)
    table = fig10_12.likeness(outcome)
    assert table.count("\n") == 2 + 1 + 1 + len(fig10_12.DETOUR_PLANES)
