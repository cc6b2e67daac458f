"""The A²ML path's states tracked by differential IK (a2ml_tamp.backends.rrt.tracked_path):
the flat layout is the arm evaluator's, the tracked joints keep the joint limits where the
straight states leave them, and a tracked path that misses the corridor's end is refused."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.rrt.corridor_path import Corridor, _PathBuilder
from a2ml_tamp.backends.rrt.tracked_path import (
    TRACK_VARIANT,
    flat_state,
    row_weights,
    tracked_knots,
)
from a2ml_tamp.language import Space, StateVariable
from a2ml_tamp.motion.state_values import state_values

STRAIGHT = [StateVariable.O_W, StateVariable.THETA_SW]


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


@pytest.mark.parametrize("space", [Space.CPSA, Space.HAT])
def test_the_flat_state_is_the_evaluators(arm, space):
    evaluator = arm.evaluator("cpsa" if space is Space.CPSA else "hat")
    for q in (arm.home, arm.lower + 0.3 * (arm.upper - arm.lower)):
        evaluator.update(np.asarray(q, dtype=float))
        flat = flat_state(space, state_values(arm, np.asarray(q, dtype=float)))
        np.testing.assert_allclose(flat, evaluator.state, atol=1e-12)


def test_the_rows_are_weighted_by_variable(arm):
    np.testing.assert_array_equal(
        row_weights(Space.CPSA, STRAIGHT, 3.0), [10, 10, 10, 1, 1, 1, 3]
    )  # P_w, O_w, θ_sw
    held = row_weights(Space.CPSA, [StateVariable.THETA_SW], 3.0)  # O_w on its path
    np.testing.assert_array_equal(held, [10, 10, 10, 10, 10, 10, 3])


def _straight_targets(arm):
    """The A²ML path's states of a corridor whose q6 starts at its upper limit (the straight
    O_w needs q6 beyond it), with the corridor's configurations on the same grid."""
    q0 = np.array([-0.358, -0.552, 0.373, -1.247, 0.266, arm.upper[5], 0.356])
    q1 = np.array([-0.045, -0.072, 0.070, -1.270, 0.152, 0.394, 0.106])
    u = np.linspace(0.0, 1.0, 200)[:, None]
    corridor = Corridor(arm, q0 + u * (q1 - q0))
    builder = _PathBuilder(arm, Space.CPSA, STRAIGHT, corridor, 0.0, False, False)
    grid = builder.grid
    postures = np.column_stack([np.interp(grid, corridor.s, corridor.q[:, k]) for k in range(7)])
    postures[0], postures[-1] = corridor.q[0], corridor.q[-1]
    return [builder.on_grid[s] for s in grid.tolist()], postures


def test_the_tracked_joints_keep_the_limits_the_straight_states_leave(arm):
    targets, postures = _straight_targets(arm)
    q = tracked_knots(arm, Space.CPSA, STRAIGHT, targets, postures, TRACK_VARIANT)
    assert isinstance(q, np.ndarray), q
    assert q.shape == postures.shape
    assert np.all(q >= arm.lower) and np.all(q <= arm.upper)
    np.testing.assert_array_equal(q[[0, -1]], postures[[0, -1]])
    assert float(np.max(np.abs(np.diff(q, axis=0)))) < 0.1  # no branch jump
    # q6 rests on its limit a while (the straight O_w would need it beyond)
    assert np.sum(q[:, 5] >= arm.upper[5] - 2e-3) > 3
    # elsewhere the straight states are tracked closely
    tracked = [state_values(arm, x)[StateVariable.THETA_SW] for x in q]
    wanted = [t[StateVariable.THETA_SW] for t in targets]
    assert float(np.median(np.abs(np.subtract(tracked, wanted)))) < 0.02


def test_a_tracked_path_that_misses_the_corridors_end_is_refused(arm):
    targets, postures = _straight_targets(arm)
    postures = postures.copy()
    postures[-1] = arm.home  # not a configuration of the last target state
    refused = tracked_knots(arm, Space.CPSA, STRAIGHT, targets, postures, TRACK_VARIANT)
    assert isinstance(refused, str) and "ends" in refused, refused
