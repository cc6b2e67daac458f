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


STRAIGHT_MARGIN = 0.05
"""[rad] How far from the straight arm (α = π) the QP keeps the elbow, unless the segment
starts or ends closer to it: Δ|P_w| ≈ l_u l_f δ² / (2 (l_u + l_f)), a fraction of a mm."""


def elbow_off_straight(arm: Arm, q4: float, end_alpha: float) -> tuple[float, float]:
    """[low, high] [rad] of q4 that keep a bent elbow from passing the straight arm,
    `STRAIGHT_MARGIN` from it (less if the start q4 or the reference's end elbow angle
    `end_alpha` lies closer); the caller intersects them with the joint limits. "Bent" is
    the side of the straight arm that holds the middle of q4's range; an elbow that starts
    hyperextended (the other side) is not bounded, so that it can come back.

    On an arm whose triangle is ⟂ the elbow axis, α = |ψ|, ψ = ψ0 + q4, and the arm-plane
    normal l = sign(sin ψ) z_4 flips where the arm passes straight (ψ = ±π): O_s turns by π
    about r and θ_sw jumps, and the joints would chase the flip; past it the elbow is
    hyperextended, which the robots' ranges allow but a human arm does not do. So the
    straight arm is a limit of q4 on the start's side (the QP brakes before it as before
    any joint limit). A tilted triangle (`arm.elbow`) has a smooth l: no bound."""
    triangle = arm._ik.triangle
    if not triangle.flat:
        return -math.inf, math.inf
    psi = triangle.psi(q4)
    bent = triangle.psi(0.5 * (float(arm.lower[3]) + float(arm.upper[3])))
    if (psi >= 0.0) != (bent >= 0.0):
        return -math.inf, math.inf
    margin = max(0.0, min(STRAIGHT_MARGIN, math.pi - abs(psi), math.pi - end_alpha))
    if psi >= 0.0:
        return -math.inf, q4 + (math.pi - margin - psi)
    return q4 + (-math.pi + margin - psi), math.inf


def end_elbow_angle(arm: Arm, space: Space, end_state: list[float]) -> float:
    """α [rad] of a flat reference end state of `space` (the layout of `reference_on_grid`):
    θ_e in HAT, from |P_w| by the arm triangle in CPSA."""
    if space is Space.HAT:
        return float(end_state[9])
    reach = math.sqrt(sum(x * x for x in end_state[0:3]))
    cosine = (arm.l_u**2 + arm.l_f**2 - reach * reach) / (2.0 * arm.l_u * arm.l_f)
    return math.acos(max(-1.0, min(1.0, cosine)))
