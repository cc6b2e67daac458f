"""The flagship task of sec. 6.4 (push_box/paper_task) end to end, with geometric replanning.

The problem does not tell the planner that box B is in A's way (README.md of the problems):
the first plan pushes A directly; the push's goal configuration puts A 1.5 cm (Centauro:
scaled gap 13.5 cm < the 15 cm push) to 6 cm (COMAN: gap 9 cm) into B, the failure rule adds
(obstructs box-b box-a) (path-blocked box-a), and the next plan is the paper's A1-A7: B moved
away first. Each solve takes seconds, so each runs once (a module-scoped fixture).
Unitree G1's right arm (near-anthropomorphic: shoulder axes 6-14 mm apart, wrist 46 mm)
runs it too, as the robots extra ships it (example-robot-data's URDF, its meshes as hulls).
"""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp.facade import solve
from tests.pddl.helpers import PAPER_A1_A7

pytestmark = pytest.mark.slow  # every test here takes seconds (a full solve or a server)

PUSH = 0.15  # [m] the push of A7 (domain annotation), leftwards (+y)


@pytest.fixture(
    scope="module",
    params=[
        ("coman_right_arm", "pyperplan"),
        ("coman_right_arm", "fast-downward"),
        ("centauro_right_arm", "pyperplan"),
        ("g1_right_arm", "pyperplan"),
    ],
    ids=lambda p: f"{p[0]}-{p[1]}",
)
def flagship(request):
    robot, planner = request.param
    return solve("push_box", "push_box/paper_task", robot=robot, planner=planner, timeout_s=120)


def test_it_is_solved_after_a_replan_that_names_box_b(flagship) -> None:
    result = flagship
    assert result.status == "solved", result.message
    assert len(result.replans) >= 1
    first = result.replans[0]
    assert first.failed_action == "(push box-a)"
    assert "(obstructs box-b box-a)" in first.facts_added
    assert first.replanned_from == "initial state"
    assert result.plans[0][-2:] == ("(approach-to-push box-a)", "(push box-a)")


def test_the_final_plan_moves_b_before_pushing_a(flagship) -> None:
    actions = [str(step.action) for step in flagship.steps]
    assert actions == PAPER_A1_A7
    types = [step.result.decomposition.type.value for step in flagship.steps]
    assert types == ["III", "IV", "V", "II", "I", "V", "I"]  # the paper's A1-A7


def test_the_trajectory_validates(flagship) -> None:
    verification = flagship.verification
    assert verification["ok"] is True
    assert verification["max_limit_violation"] < 1e-9  # inside the limits (up to rounding)
    assert verification["min_clearance"] > 0.0
    trajectory = flagship.trajectory
    assert trajectory.duration > 10.0
    np.testing.assert_allclose(trajectory.q[0], flagship.q_start)


def test_box_a_ends_pushed_leftwards_and_b_out_of_its_way(flagship) -> None:
    scene = flagship.scene
    last = flagship.steps[-1].objects_after
    a0, a1 = np.array(scene.object("box-a").pose.position), np.array(last["box-a"].position)
    push = flagship.steps[-1].result.trajectory.q
    arm = flagship.arm
    # the push is 15 cm of P_w = W − S (the language's wrist centre)
    moved = arm.cpsa(push[-1]).P_w - arm.cpsa(push[0]).P_w
    np.testing.assert_allclose(moved, [0.0, PUSH, 0.0], atol=1e-3)
    if arm.arm_class.kind == "anthropomorphic":  # the hand is rigid on W, S is fixed
        np.testing.assert_allclose(a1 - a0, [0.0, PUSH, 0.0], atol=1e-3)
    else:  # G1: S moves with q1, q2 and the hand is 23 mm off W's wrist axes, so the
        # box (carried by the hand frame) goes 15 cm ± those offsets
        hand = arm.pose(push[-1]).hand_position - arm.pose(push[0]).hand_position
        np.testing.assert_allclose(a1[0:2] - a0[0:2], hand[0:2], atol=1e-3)
        assert np.linalg.norm(a1 - a0 - moved) < 0.02
    b0, b1 = np.array(scene.object("box-b").pose.position), np.array(last["box-b"].position)
    assert b1[2] == pytest.approx(b0[2], abs=1e-9)  # slid on the table, not lifted
    assert b1[1] > b0[1] + 0.03 and b1[0] < b0[0] - 0.03  # swept left and back
    assert "thing" not in last  # dropped into the can
    assert flagship.timings["total_s"] > 0.0


def test_a_budget_that_runs_out_mid_action_is_a_timeout_not_a_lesson() -> None:
    """0.5 s is spent before the first action is refined: the result says timeout, and no
    replan is recorded (a refinement cut short proves nothing about the geometry)."""
    import time

    began = time.perf_counter()
    result = solve("push_box", "push_box/paper_task", robot="coman_right_arm", timeout_s=0.5)
    assert time.perf_counter() - began < 3.0  # the budget, loading included, is kept
    assert result.status == "timeout"
    assert result.replans == ()
    assert "time budget" in result.message


def test_a_push_blocked_by_the_table_is_refuted_and_tried_again_elsewhere() -> None:
    """one_box on G1 (paper_task's start, scale 1): the first push's goal configuration hits
    the table, a static obstacle the push's failure rule (?other) cannot name. The rule
    teaches nothing; the push is refuted where it failed (it used to end the task, and before
    that to escape as an error of the domain's rule), and the plan from there withdraws the
    hand, approaches A again and pushes it from where the second approach ends."""
    result = solve("push_box", "push_box/one_box", robot="g1_right_arm", timeout_s=120)
    first = result.replans[0]
    assert first.failed_action == "(push box-a)" and "blocked by table" in first.reason
    assert first.facts_added == ("(a2ml-refuted-push box-a)",)
    assert first.replanned_from == "failure state"
    assert result.status == "solved", result.message
    actions = [str(step.action) for step in result.steps]
    assert actions[-3:] == ["(withdraw box-a)", "(approach-to-push box-a)", "(push box-a)"]
    assert result.verification["ok"] is True
