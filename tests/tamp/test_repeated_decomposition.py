"""A failing action fails fast: a decomposition whose segment, where an earlier one failed,
is that segment again (the same goal values) is not refined again (`action_planner`).

The case is Centauro's point-at of wave_and_point/one_visitor from where raise-hand and wave
leave the arm: G4 (the swivel of MS3, Opt1's optimum over a single angle) is the same for every
seed, and MS3 stalls on j_arm2_1's lower limit and the RRT spends its 8 s budget; three
decompositions took 25.9 s, two with the repeat stopped take ~9 s."""

from __future__ import annotations

import time

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.execution import plan_action
from a2ml_tamp.execution.action_planner import _NUMBER, _rounded
from a2ml_tamp.scene import CollisionWorld, Scene

POINT_AT_EXIT = (
    "{Ow Pw^g(Ow=(f=[0.8320502943378436, -0.5547001962252291, 0], p=[0, 0, -1]), "
    "Pw=[0.3641339493215623, -0.2427559662143748, 0]) // "
    "Os^g(r=[0.8320502943378436, -0.5547001962252291, 0], l=[0, 0, 1])}"
)
AFTER_THE_WAVE = [-2.52525, -2.53298, 1.46220, -2.32793, 1.20428, 0.55400, -0.81327]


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
        np.array(AFTER_THE_WAVE),
        goal=POINT_AT_EXIT,
        path="{Os^p(rotation, axis=-z_b), soft}",
        seed=2,
        safety_distance=0.005,
    )
    seconds = time.perf_counter() - began
    assert not result.ok
    assert "decomposition 2 (seed 7921): segment 3 as in decomposition 1" in result.message
    assert result.timings["decompositions"] == 2.0
    assert seconds < 16.0  # one refinement (its RRT's 8 s budget), not three (25.9 s)
