"""The weight schedule of sec. 5.3.1: path weights constant, goal weights dipping mid-motion."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp.backends.qp.weights import WeightSchedule
from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.language import parse

# sec. 6.2's segment: P_w along a line (path), O_w and θ_sw to a goal
SEGMENT = parse(
    "Pw^p(linear, d=[0.356, 0, 0.935], S=0.2, T=2) +Pa Pw^-g(Ow=(rpy=[0, 0, 1]), theta_sw=1, T=2)"
)


def test_defaults_are_the_papers_section_6_2_weights():
    weights = WeightSchedule().weights(SEGMENT, np.array([0.0, 1.0, 2.0, 3.0]))
    # CPSA rows: P_w' 0:3, O_w' 3:6, θ_sw' 6
    np.testing.assert_allclose(weights[:, 0:3], 10.0)
    np.testing.assert_allclose(weights[[0, 2, 3], 3:7], 1.0)  # goals: 1 at start, end, after
    np.testing.assert_allclose(weights[1, 3:7], 0.1)  # and 1·(1 − 0.9) at T/2


def test_goal_weights_dip_smoothly_and_symmetrically():
    schedule = WeightSchedule(path=4.0, goal=2.0, dip=0.5)
    times = np.linspace(0.0, 2.0, 201)
    goal = schedule.weights(SEGMENT, times)[:, 6]
    np.testing.assert_allclose(goal, 2.0 * (1.0 - 0.5 * np.sin(np.pi * times / 2.0) ** 2))
    np.testing.assert_allclose(goal, goal[::-1])
    assert goal.min() == pytest.approx(1.0)
    assert np.all(schedule.weights(SEGMENT, times)[:, 0:3] == 4.0)
    assert np.all(WeightSchedule(dip=0.0).weights(SEGMENT, times)[:, 3:7] == 1.0)


def test_per_variable_overrides():
    schedule = WeightSchedule(variables={"Pw": 3.0, "theta_sw": 5.0})
    assert schedule.variables == (("Pw", 3.0), ("theta_sw", 5.0))
    weights = schedule.weights(SEGMENT, np.array([0.0, 1.0]))
    assert weights[0].tolist() == [3.0, 3.0, 3.0, 1.0, 1.0, 1.0, 5.0]
    assert weights[1, 6] == pytest.approx(0.5)  # an overridden goal still dips


@pytest.mark.parametrize(
    "options",
    [{"path": 0.0}, {"goal": -1.0}, {"dip": 1.0}, {"dip": -0.1}, {"variables": {"Pw": 0.0}}],
)
def test_bad_weights_are_refused(options):
    with pytest.raises(A2mlError):
        WeightSchedule(**options)


def test_an_unknown_variable_is_named():
    with pytest.raises(UnknownNameError, match="theta_sw"):
        WeightSchedule(variables={"Px": 1.0})
