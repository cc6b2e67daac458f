"""The optimisers' joint-limit margin from a start that already lies within it.

An executed segment ends within its tolerance of its goal, not exactly on it: the Panda's
drop of push_box, whose goal sat LIMIT_MARGIN from panda_joint2's lower limit, ended 2e-7 rad
closer. Its retract turns the shoulder about the vertical, which leaves panda_joint2 where it
is, so every end of that hard path kept the start's panda_joint2 and Opt2 found none "within
the limits" (whatever the margin: the drop then ended as far inside the new one).
"""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.decompose.decomposition import decompose
from a2ml_tamp.decompose.optimizers import (
    LIMIT_MARGIN,
    ROUND_OFF,
    ConfigurationSearch,
    narrowed_limits,
)
from a2ml_tamp.language import GoalConstraint, Space, StateVariable, parse
from a2ml_tamp.motion.state_values import goal_primitive, state_values

RETRACT_PATH = "{Os theta_e^p(Os=(rotation, axis=z_b), theta_e=void), hard}"
JOINT2 = 1


@pytest.fixture(scope="module")
def panda():
    return load_arm("panda_arm")


def start_near_joint2_limit(arm, inside: float) -> np.ndarray:
    """A Panda configuration like the drop's end, panda_joint2 `inside` [rad] from its
    lower limit."""
    q = np.array([0.4727, 0.0, -1.8720, -2.7024, 0.3350, 3.2115, 0.8843])
    q[JOINT2] = arm.lower[JOINT2] + inside
    return q


def test_narrowed_limits_keep_the_margin_or_the_start_whichever_is_wider(panda) -> None:
    low, high = narrowed_limits(panda, None)
    np.testing.assert_array_equal(low, panda.lower + LIMIT_MARGIN)
    np.testing.assert_array_equal(high, panda.upper - LIMIT_MARGIN)
    start = start_near_joint2_limit(panda, 0.002)
    low, high = narrowed_limits(panda, start)
    assert low[JOINT2] == pytest.approx(start[JOINT2] - ROUND_OFF, abs=1e-15)
    others = np.arange(7) != JOINT2
    np.testing.assert_array_equal(low[others], (panda.lower + LIMIT_MARGIN)[others])
    np.testing.assert_array_equal(high, panda.upper - LIMIT_MARGIN)
    beyond = start.copy()
    beyond[JOINT2] = panda.lower[JOINT2] - 0.01  # outside the limits: no further than them
    assert narrowed_limits(panda, beyond)[0][JOINT2] == panda.lower[JOINT2]


def test_a_search_from_a_start_within_the_margin_finds_the_start(panda) -> None:
    start = start_near_joint2_limit(panda, 0.5 * LIMIT_MARGIN)
    values = state_values(panda, start)
    hat = {v: values[v] for v in (StateVariable.O_S, StateVariable.THETA_E, StateVariable.O_W)}
    q, infeasibility = ConfigurationSearch(panda, None, 0.0, start, start=start).configuration(
        Space.HAT, hat
    )
    assert q is not None and infeasibility == 0.0
    np.testing.assert_allclose(q, start, atol=1e-9)
    # without the start the margin rules the arm's own configuration out
    assert ConfigurationSearch(panda, None, 0.0, start).configuration(Space.HAT, hat)[0] is None


@pytest.mark.parametrize("inside", [LIMIT_MARGIN - 2e-7, 0.5 * LIMIT_MARGIN])
def test_a_retract_from_within_panda_joint2s_margin_has_an_end(panda, inside) -> None:
    """Type IV on the Panda: the shoulder turned 0.3 rad about the vertical (θ_e held) from a
    start whose panda_joint2 lies within the margin; the goal is where panda_joint1 turned
    0.3 rad takes the hand, which that path reaches exactly without moving panda_joint2."""
    start = start_near_joint2_limit(panda, inside)
    goal_q = start.copy()
    goal_q[0] += 0.3
    state = panda.cpsa(goal_q)
    goal = GoalConstraint(
        goal_primitive({StateVariable.P_W: state.P_w, StateVariable.O_W: state.O_w})
    )
    path = parse(RETRACT_PATH, start="path_constraint")
    d = decompose(panda, goal, path, start)
    assert d.feasible, d.reasons
    end = d.predicted_q
    assert end is not None
    assert end[JOINT2] >= start[JOINT2] - ROUND_OFF  # no closer to the limit than the start
    assert np.all(end >= panda.lower + np.minimum(LIMIT_MARGIN, start - panda.lower) - ROUND_OFF)
    reached = panda.cpsa(end)
    np.testing.assert_allclose(reached.P_w, state.P_w, atol=1e-4)
    np.testing.assert_allclose(reached.O_w, state.O_w, atol=1e-3)
