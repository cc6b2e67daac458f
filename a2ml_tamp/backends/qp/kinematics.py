"""What the QP loop adds to the arm's evaluator (`a2ml_tamp.arm.evaluator`): which entries
of the 7-vector state error belong to which variable, the residuals per variable, and a
segment's reference evaluated once on the control grid, in the evaluator's flat layout.
"""

from __future__ import annotations

import math

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.arm.evaluator import SpaceEvaluator
from a2ml_tamp.language import SegmentReference, Space, StateVariable

RESIDUAL_BLOCKS = {
    Space.CPSA: (
        (StateVariable.P_W, slice(0, 3)),
        (StateVariable.O_W, slice(3, 6)),
        (StateVariable.THETA_SW, slice(6, 7)),
    ),
    Space.HAT: (
        (StateVariable.O_S, slice(0, 3)),
        (StateVariable.THETA_E, slice(3, 4)),
        (StateVariable.O_W, slice(4, 7)),
    ),
}
"""Which entries of the 7-vector error belong to which variable (the layout of eq. 7)."""


def space_kinematics(arm: Arm, space: Space, jacobian: np.ndarray | None = None) -> SpaceEvaluator:
    """The arm's evaluator for a language space (see `a2ml_tamp.arm.evaluator`)."""
    return arm.evaluator(SPACE_NAMES[space], jacobian)


SPACE_NAMES = {Space.CPSA: "cpsa", Space.HAT: "hat"}


def residuals(space: Space, error: list[float]) -> dict[str, float]:
    """Per variable (ASCII name) the size of its error: |ΔP_w| [m], the rotation angle of an
    orientation error [rad], |Δθ| [rad]."""
    return {
        variable.symbol: math.sqrt(sum(value * value for value in error[rows]))
        for variable, rows in RESIDUAL_BLOCKS[space]
    }


def reference_on_grid(
    reference: SegmentReference, times: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """A segment's reference evaluated once on the control grid: flat states (n, 13 or 19)
    in this module's layout and V_ref (n, 7) in the layout of eq. 7, at `times` [s] (clamped
    to [0, T] by eq. 9's profile)."""
    state = reference.state(times)
    count = np.asarray(times).reshape(-1).shape[0]
    parts: tuple[object, ...]
    if reference.space is Space.CPSA:
        parts = (state.P_w, state.O_w, state.theta_sw)
    else:
        parts = (state.O_s, state.theta_e, state.O_w)
    flat = np.concatenate([np.asarray(p, dtype=float).reshape(count, -1) for p in parts], axis=1)
    return flat, reference.velocity(times).reshape(count, 7)
