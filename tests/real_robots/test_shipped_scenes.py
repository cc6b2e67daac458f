"""The shipped problems on the real robots of the robots extra, from the scenes' own `scale:`
and `initial_q:` entries: example-robot-data's human model (strictly anthropomorphic: its
axes meet) runs the flagship, TALOS (near-anthropomorphic: shoulder axis 1 misses S by
137 mm) a push and a wave, the Franka Panda (a cobot: wrist axis 7 misses W by 88 mm) the
pushes and the waves with the layout raised by its `offset:` (its workspace is around and
above its shoulder). Each start is COMAN's start wrist state scaled, found by IK,
inside the limits with margin and collision-free (checked here, fast); the solves take
seconds each (marked slow)."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.facade import solve, start_state
from a2ml_tamp.resources import shipped_dir
from a2ml_tamp.scene import load_scene
from a2ml_tamp.tamp.world import WorldState
from tests.pddl.helpers import PAPER_A1_A7

# (robot, problem): the least joint margin [rad] of its start, the θ_sw offset from COMAN's
ENTRIES = {
    ("human_model_right_arm", "push_box/paper_task"): (0.78, 0.0),
    ("human_model_right_arm", "push_box/one_box"): (0.78, 0.0),
    ("human_model_right_arm", "push_box/boxes_swapped"): (0.78, 0.0),
    ("human_model_right_arm", "shelf_pick_place/cup_to_shelf"): (0.53, 0.0),
    ("human_model_right_arm", "shelf_pick_place/swap"): (0.53, 0.0),
    ("talos_right_arm", "push_box/one_box"): (0.55, 0.0),
    ("talos_right_arm", "push_box/boxes_swapped"): (0.55, 0.0),
    ("talos_right_arm", "wave_and_point/one_visitor"): (0.686, np.radians(30.0)),
    ("panda_arm", "push_box/one_box"): (1.086, np.radians(75.0)),
    ("panda_arm", "push_box/paper_task"): (1.086, np.radians(75.0)),
    ("panda_arm", "push_box/boxes_swapped"): (1.086, np.radians(75.0)),
    ("panda_arm", "wave_and_point/one_visitor"): (0.398, np.radians(90.0)),
    ("panda_arm", "wave_and_point/two_visitors"): (0.398, np.radians(90.0)),
}


@pytest.mark.parametrize(("robot", "problem"), sorted(ENTRIES), ids=lambda v: str(v))
def test_a_start_is_comans_wrist_state_scaled_inside_the_limits_and_clear(robot, problem):
    scene_file = shipped_dir("problems") / f"{problem}.scene.yaml"
    scene = load_scene(scene_file)
    arm, based, q = start_state(scene, robot)
    assert scene.start_configuration(robot) is not None  # its own entry, not the home
    margin, theta_offset = ENTRIES[(robot, problem)]
    assert float(np.min(np.minimum(q - arm.lower, arm.upper - q))) >= margin - 1e-3
    world = WorldState.initial(arm, based, q).collision_world(arm)
    if world.pairs:
        assert world.clearance(q) > 0.01  # the planner's safety distance
    coman = load_arm("coman_right_arm")
    wanted = coman.cpsa(np.asarray(scene.start_configuration("coman_right_arm")))
    got = arm.cpsa(q)
    k = scene.scale_for(robot)
    assert k != 1.0
    offset = np.asarray(scene.offset_for(robot))  # the layout's placement, after the scale
    np.testing.assert_allclose(got.P_w, k * wanted.P_w + offset, atol=2e-3)  # q to 1 mrad
    np.testing.assert_allclose(got.O_w, wanted.O_w, atol=5e-3)
    turn = (got.theta_sw - wanted.theta_sw - theta_offset + np.pi) % (2 * np.pi) - np.pi
    assert abs(turn) < 5e-3


@pytest.fixture(scope="module")
def flagship():
    return solve("push_box", "push_box/paper_task", robot="human_model_right_arm", timeout_s=120)


@pytest.mark.slow
def test_the_flagship_solves_on_the_human_model(flagship) -> None:
    """One replan names box B (A pushed into it), then the paper's A1-A7, validated."""
    result = flagship
    assert result.arm.arm_class.kind == "anthropomorphic"
    assert result.status == "solved", result.message
    assert "(obstructs box-b box-a)" in result.replans[0].facts_added
    assert [str(step.action) for step in result.steps] == PAPER_A1_A7
    verification = result.verification
    assert verification["ok"] is True
    assert verification["max_limit_violation"] < 1e-9
    assert verification["max_acceleration_ratio"] <= 1.0 + 1e-9
    np.testing.assert_allclose(result.trajectory.q[0], result.q_start)
    push = result.steps[-1].result.trajectory.q  # A7: 15 cm of P_w leftwards (+y)
    moved = result.arm.cpsa(push[-1]).P_w - result.arm.cpsa(push[0]).P_w
    np.testing.assert_allclose(moved, [0.0, 0.15, 0.0], atol=1e-3)
    box_a = np.array(result.steps[-1].objects_after["box-a"].position)
    start_a = np.array(result.scene.object("box-a").pose.position)
    np.testing.assert_allclose(box_a - start_a, moved, atol=1e-3)  # the hand is rigid on W


@pytest.mark.slow
def test_a_push_solves_on_talos() -> None:
    """one_box on TALOS at scale 1.6 with its gripper as the hand: drop, retract, raise,
    approach and push, validated (its 17 cm wide gripper does not fit paper_task's gap)."""
    result = solve("push_box", "push_box/one_box", robot="talos_right_arm", timeout_s=120)
    assert result.arm.arm_class.kind == "near"
    assert result.status == "solved", result.message
    assert [str(step.action) for step in result.steps][-1] == "(push box-a)"
    verification = result.verification
    assert verification["ok"] is True
    assert verification["max_limit_violation"] < 1e-9
    assert verification["min_clearance"] > 0.0
    assert verification["max_acceleration_ratio"] <= 1.0 + 1e-9
    moving = [step for step in result.steps if step.result is not None]
    assert moving and all(step.result.validation.ok for step in moving)


PANDA_SOLVES = [
    ("push_box", "push_box/one_box"),
    ("push_box", "push_box/paper_task"),
    ("push_box", "push_box/boxes_swapped"),
    ("wave_and_point", "wave_and_point/one_visitor"),
    ("wave_and_point", "wave_and_point/two_visitors"),
]


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "problem"), PANDA_SOLVES, ids=lambda v: str(v))
def test_the_panda_solves_from_its_raised_layout(domain, problem) -> None:
    """Each Panda pair at scale 1.9 with the layout raised (push_box 0.4 m, wave_and_point
    0.35 m): solved and validated, within the limits, clear, within the acceleration limits."""
    result = solve(domain, problem, robot="panda_arm", timeout_s=120)
    assert result.arm.arm_class.kind == "near"
    assert result.status == "solved", result.message
    verification = result.verification
    assert verification["ok"] is True
    assert verification["max_limit_violation"] < 1e-9
    assert verification["min_clearance"] > 0.0
    assert verification["max_acceleration_ratio"] <= 1.0 + 1e-9
    np.testing.assert_allclose(result.trajectory.q[0], result.q_start)
    moving = [step for step in result.steps if step.result is not None]
    assert moving and all(step.result.validation.ok for step in moving)
    if domain == "push_box":
        assert [str(step.action) for step in result.steps][-1] == "(push box-a)"


G1_SOLVES = [
    ("push_box", "push_box/paper_task"),
    ("push_box", "push_box/one_box"),
    ("wave_and_point", "wave_and_point/one_visitor"),
]


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "problem"), G1_SOLVES, ids=lambda v: str(v))
def test_the_g1_solves_the_layout_at_coman_scale(domain, problem) -> None:
    """Unitree G1's right arm (axes that miss by up to 23 mm; scale 1): solved, validated."""
    result = solve(domain, problem, robot="g1_right_arm", timeout_s=120)
    assert result.arm.arm_class.kind == "near"
    assert result.status == "solved", result.message
    assert result.verification["ok"] is True
    assert result.verification["max_acceleration_ratio"] <= 1.0 + 1e-9


@pytest.mark.slow
def test_the_panda_drops_through_its_wrist_singularity_in_joint_space() -> None:
    """The Panda's drop of push_box: its first QP stalls against the trash-can, and the
    soft holds give way at the completion nearest the predicted end, on the other wrist
    branch (past q6 = π): the RRT, not the QP, retries it (the QP went round the
    singularity: 6.93 rad of joints for 2.31 straight, O_w 8 peaks), and each movement of
    the segment has one bell per goal variable and of the wrist."""
    from a2ml_tamp.execution.qp_as_corridor import peaks

    result = solve("push_box", "push_box/one_box", robot="panda_arm", timeout_s=120)
    assert result.status == "solved", result.message
    drop = next(step for step in result.steps if str(step.action) == "(drop thing)")
    assert drop.result is not None
    first = drop.result.segments[0]
    assert [(name, status) for name, status, _ in first.attempts] == [
        ("qp", "stalled"),
        ("rrt", "reached"),
    ]
    q = np.asarray(first.result.trajectory.q)
    assert result.arm.branch_of(q[0]) != result.arm.branch_of(q[-1])
    counts = peaks(result.arm, first.result.trajectory, first.segment)
    assert counts and all(n == 1 for n in counts.values()), counts


@pytest.mark.slow
def test_the_panda_raises_its_hand_after_the_drop_without_turning_its_wrist() -> None:
    """The Panda's raise-hand of push_box starts with panda_joint7 0.084 rad from its
    limit: its RRT segment goes to the goal configuration that keeps the wrist, as close to
    the limit as the start (the roomy one turned panda_joint5 and panda_joint7 by π each,
    and θ_sw had two bells), and each movement has one bell per goal variable and of the
    wrist."""
    from a2ml_tamp.execution.qp_as_corridor import peaks

    result = solve("push_box", "push_box/one_box", robot="panda_arm", timeout_s=120)
    assert result.status == "solved", result.message
    raise_hand = next(step for step in result.steps if str(step.action) == "(raise-hand)")
    assert raise_hand.result is not None
    sampled = [rec for rec in raise_hand.result.segments if rec.result.backend == "rrt"]
    assert sampled, [rec.result.backend for rec in raise_hand.result.segments]
    for record in sampled:
        q = np.asarray(record.result.trajectory.q)
        assert np.max(np.abs(q[-1, [4, 6]] - q[0, [4, 6]])) < 0.5, q[[0, -1]]
        counts = peaks(result.arm, record.result.trajectory, record.segment)
        assert counts and all(n == 1 for n in counts.values()), counts
