"""Every shipped problem solves on COMAN with its own scene file, replanning exactly where its
README says it must (the facts each replan adds are the domain's failure rules). About 30 s
in all here (the flagship's runs are in test_flagship.py)."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp.facade import solve

pytestmark = pytest.mark.slow  # every test here takes seconds (a full solve or a server)

EXPECTED = {
    # problem: the facts of each replan, in order
    "push_box/one_box": [],
    "push_box/boxes_swapped": [],
    "shelf_pick_place/cup_to_shelf": [],
    "shelf_pick_place/swap": [("(out-of-reach shelf-high)",)],
    "wave_and_point/one_visitor": [],
    "wave_and_point/two_visitors": [("(hidden stairs)",)],
}


@pytest.mark.parametrize("problem", sorted(EXPECTED))
def test_a_shipped_problem_solves_on_coman(problem) -> None:
    domain = problem.split("/")[0]
    result = solve(domain, problem, robot="coman_right_arm", timeout_s=120)
    assert result.status == "solved", result.message
    assert [r.facts_added for r in result.replans] == EXPECTED[problem]
    assert all(r.replanned_from == "initial state" for r in result.replans)
    verification = result.verification
    assert verification["ok"] is True
    assert verification["max_limit_violation"] < 1e-9
    assert verification["min_clearance"] is None or verification["min_clearance"] > 0.0
    moving = [step for step in result.steps if step.result is not None]
    assert moving and all(step.result.validation.ok for step in moving)
    if problem == "wave_and_point/two_visitors":
        actions = [str(step.action) for step in result.steps]
        assert "(point-at ada lift)" in actions and "(describe-way ada stairs)" in actions


def test_cup_to_shelf_solves_on_centauro() -> None:
    """The transfer's RRT plans to the IK branch nearest the start first: a tree grown
    towards every branch reached one 4.7 rad away (straight) instead of 1.05 rad, and the
    retreat from the shelf then failed on every decomposition."""
    result = solve(
        "shelf_pick_place",
        "shelf_pick_place/cup_to_shelf",
        robot="centauro_right_arm",
        timeout_s=120,
    )
    assert result.status == "solved", result.message
    assert result.verification["ok"] is True
    rrt = [
        record
        for step in result.steps
        if step.result is not None
        for record in step.result.segments
        if record.backend == "rrt"
    ]
    assert rrt and all(r.result.stats.get("goal_choice") in (None, "nearest") for r in rrt)
    for record in rrt:  # no segment travels far beyond its straight joint distance
        own = record.result.trajectory
        straight = float(np.linalg.norm(own.q[-1] - own.q[0]))
        assert straight < 3.0, record.text


def test_one_visitor_solves_on_centauro_within_its_budget() -> None:
    """raise-hand's MS1 (the hand up, the swivel soft-held) stalls in the QP on j_arm2_1's
    upper limit 10 mm short of the goal; the QP is tried again with the soft hold given way
    at the completion nearest the decomposition's predicted end, and ends on its branch
    (j_arm2_1 0.54, j_arm2_2 -0.97). The RRT, planning to the completion nearest the start, reached
    the other branch (-2.60, -2.52), as far from the start, where point-at stalled on
    j_arm2_1 and lower-hand on j_arm2_2: 60-75 s to a geometric failure; now ~3.5 s."""
    result = solve(
        "wave_and_point", "wave_and_point/one_visitor", robot="centauro_right_arm", timeout_s=60
    )
    assert result.status == "solved", result.message
    assert result.replans == ()
    assert result.timings["total_s"] < 20.0
    assert result.verification["ok"] is True
    raise_hand = result.steps[0].result
    assert [r.backend for r in raise_hand.segments] == ["qp", "qp"]
    assert [a[1] for a in raise_hand.segments[0].attempts] == ["stalled", "reached"]
    assert raise_hand.q_final[0] > 0.0  # j_arm2_1: the QP's branch, not the one at -2.6
    actions = [str(step.action) for step in result.steps]
    assert actions == ["(raise-hand)", "(wave visitor)", "(point-at visitor exit)", "(lower-hand)"]


def test_swap_solves_on_centauro_within_its_budget() -> None:
    """Two causes stood in the way: the second reach of the cup on shelf-high ended on the
    IK branch nearest the start, j_arm2_1 0.14 rad from its limit, where lifting it 8 cm
    stalled (the RRT now plans to a goal with room from the limits first); and the
    transfer's Opt2 gave θ_e 3.898 rad, outside (0, π], on every seed (the searches now keep
    θ_e in its domain). Was a geometric failure (13 s); now ~10 s, no replan."""
    result = solve(
        "shelf_pick_place", "shelf_pick_place/swap", robot="centauro_right_arm", timeout_s=60
    )
    assert result.status == "solved", result.message
    assert result.timings["total_s"] < 30.0
    assert result.verification["ok"] is True
    actions = [str(step.action) for step in result.steps]
    assert actions.count("(lift cup shelf-high)") == 1


def test_two_visitors_solves_on_the_human_arm_within_its_budget() -> None:
    """Three causes stood in the way. Two waves in a row take the human wrist past
    wrist_deviation's limit (0.6 rad): the loop refutes the second, and a purely symbolic
    action (describe-way) no longer lifts that refutation, nor does a fact learnt at the
    failure state (hidden stairs) restart the plan without it — each had the same wave
    fail again and the loop stop. Pointing at the lift puts the upper arm into the torso:
    point-at's `collision => (hidden ?t)` makes the lift described in words. And show-palm's
    palm straight ahead needed 90 deg of forearm pronation (the human arm has 80); it now
    faces the visitor, 10 deg towards the midline. Was a geometric failure in 0.7 s."""
    result = solve(
        "wave_and_point", "wave_and_point/two_visitors", robot="human_right_arm", timeout_s=60
    )
    assert result.status == "solved", result.message
    assert result.timings["total_s"] < 20.0
    assert result.verification["ok"] is True
    facts = {fact for replan in result.replans for fact in replan.facts_added}
    assert {"(hidden stairs)", "(hidden lift)"} <= facts
    actions = [str(step.action) for step in result.steps]
    assert actions.index("(wave bob)") > actions.index("(wave ada)") + 1  # not in a row
    assert "(show-palm bob)" in actions and actions[-1] == "(lower-hand)"


def test_two_visitors_on_centauro_points_at_the_lift() -> None:
    """Point-at's MS3 holds G1 and turns the swivel to G4; G4 lay on another IK branch than
    the arm (θ_sw 3.237 rad exists only on the other shoulder branch there), which MS3 cannot
    reach: the QP stalled on j_arm2_3, the RRT found no way, and the lift was described in
    words. G4 is now sought on the start's branch first."""
    result = solve(
        "wave_and_point", "wave_and_point/two_visitors", robot="centauro_right_arm", timeout_s=60
    )
    assert result.status == "solved", result.message
    assert result.timings["total_s"] < 30.0
    actions = [str(step.action) for step in result.steps]
    assert "(point-at ada lift)" in actions and "(describe-way ada lift)" not in actions
