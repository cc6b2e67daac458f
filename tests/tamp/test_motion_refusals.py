"""Motions that are not "reached": goal values outside their variable's domain are refused
before any motion (a type V case on Centauro with θ_e = 4.4 rad), a thrashing segment
is not reached, and a failure keeps every solver attempt's reason in full."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.decompose.decomposition import Decomposition
from a2ml_tamp.execution import plan_action
from a2ml_tamp.execution.acceptance import not_thrashing
from a2ml_tamp.language import Action, parse
from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.scene import CollisionWorld, Scene
from a2ml_tamp.trajectory import JointTrajectory


@pytest.fixture(scope="module")
def centauro():
    return load_arm("centauro_right_arm")


ISSUE_SEGMENT = (
    "Os^p(rotation, axis=l, S=-0.99, T=2) +Pa Os^-g(theta_e={theta_e}, "
    "Ow=(f=[1, 0, 0], p=[0, 1, 0]), T=2)"
)


@pytest.mark.parametrize("theta_e", [4.3, 4.5, -0.2])
def test_a_type_v_segment_whose_elbow_goal_is_outside_its_domain_is_refused(centauro, theta_e):
    """Issue 13's case: MS1 of a type V action, Os rotating about l while θ_e goes to a value
    outside (0, π] (it came back "reached" with the joints thrashing): refused, no motion."""
    world = CollisionWorld(centauro, Scene())
    goal = parse("{Pw Ow^g(Pw=[0.3, -0.1, 0.1], Ow=(f=[1, 0, 0], p=[0, 1, 0]))}")
    path = parse("{Os^p(rotation, axis=l), soft}")
    segment = parse(ISSUE_SEGMENT.format(theta_e=theta_e))
    decomposition = Decomposition(ActionType.V, goal, path, Action((segment,)), soft_path=True)
    result = plan_action(centauro, world, centauro.home, decomposition=decomposition)
    assert result.status == "geometric_failure" and result.cause == "unreachable"
    assert result.message.startswith("refused: theta_e goal")
    assert f"{theta_e:.4g} rad is outside its domain (0, pi]" in result.message
    assert result.segments == ()  # nothing moved


def test_a_computed_goal_outside_its_domain_is_decomposed_again(centauro, monkeypatch):
    """When the decomposition computed the out-of-domain value, another seed is tried."""
    import a2ml_tamp.execution.action_planner as planner

    world = CollisionWorld(centauro, Scene())
    goal = parse("{Pw Ow^g(Pw=[0.3, -0.1, 0.1], Ow=(f=[1, 0, 0], p=[0, 1, 0]))}")
    path = parse("{Os^p(rotation, axis=l), soft}")
    seeds: list[int] = []

    def decomposition_of(arm, world, q, action, goal, path, seed, safety):
        seeds.append(seed)
        segment = parse(ISSUE_SEGMENT.format(theta_e=4.4))
        return Decomposition(ActionType.V, goal, path, Action((segment,)), soft_path=True)

    monkeypatch.setattr(planner, "decomposition_of", decomposition_of)
    result = plan_action(centauro, world, centauro.home, goal=goal, path=path)
    assert len(seeds) == 3 and len(set(seeds)) == 3
    assert result.message.startswith("after 3 decompositions: decomposition 1 (seed 0): refused")
    assert result.message.count("outside its domain") == 3


def test_a_goal_constraint_outside_its_domain_is_refused(centauro):
    world = CollisionWorld(centauro, Scene())
    goal = "{Os theta_e^g(Os=(rpy=[0, 0, 0]), theta_e=4.4)}"
    result = plan_action(centauro, world, centauro.home, goal=goal)
    assert result.status == "geometric_failure" and result.segments == ()
    assert "theta_e goal 4.4 rad is outside its domain" in result.message


def test_a_wrist_goal_beyond_reach_is_refused_with_its_distance(centauro):
    world = CollisionWorld(centauro, Scene())
    far = centauro.l_u + centauro.l_f + 0.05
    goal = f"{{Pw Ow^g(Pw=[{far}, 0, 0], Ow=(f=[1, 0, 0], p=[0, 1, 0]))}}"
    result = plan_action(centauro, world, centauro.home, goal=goal)
    assert result.status == "geometric_failure"
    assert "outside the arm's reach" in result.message and f"{far:.4f} m" in result.message


def test_a_thrashing_segment_is_not_reached(centauro):
    """The elbow swings 0.5 rad there and back four times on its way 0.5 rad on: about 4 rad
    of joint path for 0.5 rad of straight distance."""
    world = CollisionWorld(centauro, Scene())
    t = np.linspace(0.0, 4.0, 401)
    q = np.tile(centauro.home, (401, 1))
    qd = np.zeros_like(q)
    swing = 0.25 * (1 - np.cos(2 * np.pi * t))
    q[:, 3] += swing + 0.5 * t / 4.0
    qd[:, 3] = 0.5 * np.pi * np.sin(2 * np.pi * t) + 0.5 / 4.0
    trajectory = JointTrajectory(t, q, qd)
    reached = SegmentResult(SegmentStatus.REACHED, "qp", trajectory, message="reached")
    judged = not_thrashing(centauro, world, reached)
    assert judged.status is SegmentStatus.THRASHING and not judged.reached
    assert "the joints travel" in judged.message and "straight joint distance" in judged.message
    lengths = judged.stats["path_lengths"]
    variation = float(np.sum(np.abs(np.diff(q[:, 3]))))  # independent: Σ |Δq|
    assert lengths["joint_path"] == pytest.approx(variation, rel=1e-3)
    assert lengths["joint_straight"] == pytest.approx(0.5, rel=1e-6)
    steady = np.zeros_like(qd)
    steady[:, 3] = 0.5 / 4.0
    straight = JointTrajectory(t, q - swing[:, None] * np.eye(7)[3], steady)
    plain = SegmentResult(SegmentStatus.REACHED, "qp", straight, message="reached")
    assert not_thrashing(centauro, world, plain) is plain
