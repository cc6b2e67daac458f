"""The A²ML path's target states tracked by differential IK: the joints of `corridor_path`'s
states where the analytic IK walk has none (a straight state outside the joint limits) or
jumps between its branches.

The targets x_k (k = 0 … n − 1, at the progresses s_k of the path's grid) are the A²ML
path's states in the segment's space: P_w and the variables without a goal on the
corridor, every other goal variable straight (eq. 9's interpolation). From the corridor's
first configuration q_0, each knot's joints are those of the one before moved by a few
steps δq of the small QP

    min ½ |W (J δq − e)|² + ½ μ |q + δq − q_c(s_k)|² + ½ λ |δq|²
    s.t. max(q_min − q, −δ_max) ≤ δq ≤ min(q_max − q, δ_max),

with J the space's Jacobian (eq. 8: J_cs or J_tr) at q, e the state error x_k − x(q) in the
velocity layout of eq. 7, W the weights per row (`TRACK_WEIGHTS`; the arm triangle's
variables θ_sw, θ_e and O_s the weight a; the corridor's variables `CORRIDOR_WEIGHT`),
q_c(s) the corridor's own configuration at s (a pull of weight μ: it keeps the corridor's
IK branch where the straight states pass near a singular state, where J alone does not tell
which branch goes on), and λ = `DAMPING`. A weak pull tracks the straight states closely but
may keep the start's branch where the corridor changes it; a strong one bends them towards
the corridor (`TRACK_VARIANT` holds the (μ, a) taken). The joints are seeded continuously,
so they do not jump between branches, and the joint limits are the QP's bounds: where one
binds, the straight variables deviate from straight until the limit lets
go (the caller checks that each still has one bell). The last knot's target is the
corridor's end state and its pull the end configuration: the tracked joints must come
within `END_TOLERANCE` of it.
"""

from __future__ import annotations

import ctypes
import math
import time
from collections.abc import Callable, Sequence

import daqp
import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.language import Space, StateVariable

Values = dict[StateVariable, object]

TRACK_WEIGHTS = {StateVariable.P_W: 10.0, StateVariable.O_W: 1.0}
"""Weights of the rows of P_w [1/m] and O_w [1/rad] in W: 1 cm of the wrist as much as 0.1
rad of the hand (the wrist keeps the corridor's detour around the bodies)."""
TRIANGLE_VARIABLES = (StateVariable.THETA_SW, StateVariable.O_S, StateVariable.THETA_E)
"""The variables of the arm triangle, weighted by a [1/rad] (`TRACK_VARIANT`)."""
CORRIDOR_WEIGHT = 10.0
"""The weight of a variable the segment does not send to a goal (its path constraint)."""
TRACK_VARIANT = (0.1, 3.0)
"""(μ, a) of the tracked path, measured on the corridors of the shipped problems where the
walk fails: with μ = 0.1 the tracked path reaches the corridor's end configuration in most
(with 0.01 a third end in another branch); a = 3 keeps the swivel angle straighter than the
hand where a wrist joint binds. Larger P_w weights, other (μ, a), a second pass towards
each variable's tracked path at a constant rate, or the corridor's states restored where a
piece fails the state check made no more segments one bell each."""
DAMPING = 1e-4
"""λ: the damping of the joint step."""
MAX_STEP = 0.05
"""[rad] δ_max: the largest change of a joint in one QP step."""
STEPS = 6
"""QP steps per knot (fewer once the step is below `CONVERGED`)."""
END_STEPS = 60
"""QP steps at the last knot, to reach the corridor's end configuration."""
CONVERGED = 1e-7
"""[rad] a step this small ends a knot's steps."""
END_TOLERANCE = 1e-4
"""[rad] how close the tracked end must come to the corridor's end configuration."""
LIMIT_MARGIN = 1e-3
"""[rad] how far inside its limits the QP keeps the joints of every knot but the last (one
closer, as at a start on its limit, is moved in by the first step): the cubic spline
through knots that rest on a bound overshoots it by some µrad where they leave it."""
_LAYOUT = {
    Space.CPSA: ((StateVariable.P_W, 3), (StateVariable.O_W, 3), (StateVariable.THETA_SW, 1)),
    Space.HAT: ((StateVariable.O_S, 3), (StateVariable.THETA_E, 1), (StateVariable.O_W, 3)),
}
"""The variables of a space's rows in the velocity layout of eq. 7, with their row counts."""


def flat_state(space: Space, values: Values) -> list[float]:
    """A state's values in the arm evaluator's flat layout (`a2ml_tamp.arm.evaluator`):
    CPSA P_w, O_w row-major, θ_sw; HAT O_s row-major, θ_e, O_w row-major."""
    out: list[float] = []
    for variable, _ in _LAYOUT[space]:
        out.extend(np.asarray(values[variable], dtype=float).reshape(-1).tolist())
    return out


def row_weights(
    space: Space, straight: Sequence[StateVariable], triangle_weight: float
) -> np.ndarray:
    """W's diagonal (7,): `TRACK_WEIGHTS` for P_w and a straight O_w, `triangle_weight` for a
    straight angle of the arm triangle, `CORRIDOR_WEIGHT` for a variable the segment holds on
    its path constraint."""
    weights = []
    for variable, rows in _LAYOUT[space]:
        if variable is not StateVariable.P_W and variable not in straight:
            weight = CORRIDOR_WEIGHT
        elif variable in TRIANGLE_VARIABLES:
            weight = triangle_weight
        else:
            weight = TRACK_WEIGHTS[variable]
        weights.extend([weight] * rows)
    return np.asarray(weights)


class _Tracker:
    """The QP steps of the module docstring for one arm and space."""

    def __init__(self, arm: Arm, space: Space, weights: np.ndarray, posture: float) -> None:
        self.evaluator = arm.evaluator("cpsa" if space is Space.CPSA else "hat")
        self.weights, self.posture = weights, posture
        self._weight_list = weights.tolist()
        self.lower = arm.lower
        self.upper = arm.upper
        self._no_rows = np.zeros((0, 7))
        self._sense = np.zeros(7, dtype=ctypes.c_int)

    def step(
        self, q: np.ndarray, target: list[float], posture: np.ndarray, margin: float
    ) -> np.ndarray:
        """One QP step δq from q towards the flat `target` state, pulled to `posture`, to
        within `margin` of the joint limits."""
        evaluator = self.evaluator
        evaluator.update(q, self._weight_list)
        jacobian = evaluator.jacobian  # W J
        error = self.weights * np.asarray(evaluator.error(target))
        hessian = jacobian.T @ jacobian + (self.posture + DAMPING) * np.eye(7)
        gradient = -(jacobian.T @ error) - self.posture * (posture - q)
        low = self.lower + margin - q
        high = self.upper - margin - q
        step, _, exitflag, _ = daqp.solve(
            hessian,
            gradient,
            self._no_rows,
            np.minimum(high, MAX_STEP),
            np.maximum(low, -MAX_STEP),
            self._sense,
        )
        if exitflag <= 0:  # a box of positive width is never infeasible: a solver failure
            return np.zeros(7)
        return np.asarray(step, dtype=float)

    def settle(
        self, q: np.ndarray, target: list[float], posture: np.ndarray, last: bool
    ) -> np.ndarray:
        """q after up to `STEPS` QP steps towards `target` (fewer once they converge), at the
        `last` knot `END_STEPS` with the joint limits themselves as bounds."""
        margin = 0.0 if last else LIMIT_MARGIN
        for _ in range(END_STEPS if last else STEPS):
            step = self.step(q, target, posture, margin)
            q = q + step
            if float(np.max(np.abs(step))) < CONVERGED:
                break
        return q


def tracked_knots(
    arm: Arm,
    space: Space,
    straight: Sequence[StateVariable],
    targets: Sequence[Values],
    postures: np.ndarray,
    variant: tuple[float, float],
    deadline: float | None = None,
    state_is_valid: Callable[[np.ndarray], bool] | None = None,
) -> np.ndarray | str:
    """The joints (n, 7) tracking the n `targets` (module docstring) from `postures[0]`, the
    corridor's configurations at the same progresses (its first and last the corridor's
    own), the last exactly `postures[-1]`, with the pull μ and triangle weight a of
    `variant`; or why not: past `deadline` (perf_counter), an inner knot's joints fail
    `state_is_valid` (checked as each is found: a path through them fails the state check
    there, so the knots after it are not tracked), or the tracked end more than
    `END_TOLERANCE` from the corridor's end configuration."""
    posture, triangle_weight = variant
    tracker = _Tracker(arm, space, row_weights(space, straight, triangle_weight), posture)
    points = [np.asarray(postures[0], dtype=float)]
    last = len(targets) - 1
    for k in range(1, last + 1):
        if deadline is not None and k % 16 == 0 and time.perf_counter() > deadline:
            return f"the time budget ran out tracking at knot {k} of {last}"
        target = flat_state(space, targets[k])
        points.append(tracker.settle(points[-1], target, postures[k], k == last))
        if state_is_valid is not None and k < last and not state_is_valid(points[-1]):
            return f"it fails the state check at its knot {k} of {last}"
    miss = float(np.max(np.abs(points[-1] - postures[-1])))
    if miss > END_TOLERANCE:
        return f"the tracked path ends {miss:.3g} rad from the corridor's end configuration"
    points[-1] = np.asarray(postures[-1], dtype=float)
    return np.asarray(points)


def path_length(variable: StateVariable, values: Sequence[Values]) -> np.ndarray:
    """The cumulative path length of one variable along states [m or rad]: the wrist's
    distance, a rotation's angle, an angle's change (θ_sw the short way round)."""
    return column_length(variable, np.asarray([v[variable] for v in values], dtype=float))


def column_length(variable: StateVariable, column: np.ndarray) -> np.ndarray:
    """`path_length` of one variable's values in order: (n, 3) points, (n, 3, 3) rotations
    or (n,) angles."""
    if len(column) < 2:
        return np.zeros(len(column))
    if variable is StateVariable.P_W:
        steps = np.linalg.norm(np.diff(column, axis=0), axis=1)
    elif variable in (StateVariable.O_W, StateVariable.O_S):
        # the angle of R_aᵀ R_b: its trace is the sum of the elementwise products
        trace = np.einsum("nij,nij->n", column[:-1], column[1:])
        steps = np.arccos(np.clip(0.5 * (trace - 1.0), -1.0, 1.0))
    else:
        steps = np.diff(column)
        if variable is StateVariable.THETA_SW:  # math.remainder's: to the nearest turn
            steps = steps - 2.0 * math.pi * np.round(steps / (2.0 * math.pi))
        steps = np.abs(steps)
    return np.concatenate([[0.0], np.cumsum(steps)])
