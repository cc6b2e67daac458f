"""A failing action fails fast: a decomposition whose segment, where an earlier one failed,
is that segment again (the same goal values) is not refined again (`action_planner`).

The case is Centauro's lower-hand of wave_and_point/two_visitors from where show-palm leaves
the arm (on the plan that points at the lift; the loop then finds a detour): the type IV
decomposition (Opt2's S and Ow) is the same for every seed, its one segment stalls in the QP
with j_arm2_5 and j_arm2_7 at their limits and the RRT spends its 8 s budget. Three
decompositions would take three RRT budgets (~25 s); with the repeat stopped, ~9 s. (The
case this was first measured on, Centauro's point-at of one_visitor from the other shoulder
branch, 25.9 -> 9.3 s, now solves: its G4 is sought on the start's IK branch.)"""

from __future__ import annotations

import time

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.execution import plan_action
from a2ml_tamp.execution.action_planner import _NUMBER, _rounded
from a2ml_tamp.scene import CollisionWorld, Scene

LOWER_HAND = "{Ow Pw^g(Ow=(f=[0, 0, -1], p=[0, 1, 0]), Pw=[0.058, -0.145, -0.464])}"
AFTER_SHOW_PALM = [-0.84382, -0.05145, -0.24174, -1.50442, 0.12038, -0.80883, 1.76641]


def test_values_are_compared_to_three_decimals() -> None:
    text = "Pw^g(Pw=[0.36413394, -0.0000001, 2.7755575615628914e-17, 1e-05], G=-0.9928)"
    assert _NUMBER.sub(_rounded, text) == "Pw^g(Pw=[0.364, 0.000, 0.000, 0.000], G=-0.993)"


@pytest.mark.slow
def test_the_same_failing_segment_is_not_refined_again() -> None:
    arm = load_arm("centauro_right_arm")
    world = CollisionWorld(arm, Scene())
    began = time.perf_counter()
    result = plan_action(
        arm,
        world,
        np.array(AFTER_SHOW_PALM),
        goal=LOWER_HAND,
        path="{Os theta_e^p(Os=(rotation, axis=l), theta_e=void), hard}",
        seed=5,
        safety_distance=0.005,
    )
    seconds = time.perf_counter() - began
    assert not result.ok
    assert "decomposition 2 (seed 7924): segment 1 as in decomposition 1" in result.message
    assert result.timings["decompositions"] == 2.0
    assert seconds < 16.0  # one refinement (its RRT's 8 s budget), not three (~25 s)
