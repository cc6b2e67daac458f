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
