"""The local state variables as plain values, and their bridge to the arm: the values at a
configuration, a goal primitive's values, the CPSA or HAT state of one space's values, the
distance between two values of a variable, and a value moved along its path. Shared by the
optimisers (Opt1/Opt2), the RRT's constrained spaces and the solvers' residuals.
"""

from __future__ import annotations

import math

import numpy as np

from a2ml_tamp.arm import Arm, CpsaState, HatState
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import (
    BasicPrimitive,
    Orientation,
    Position,
    Primitive,
    Space,
    StateVariable,
)
from a2ml_tamp.rotations import axis_angle_matrix

Values = dict[StateVariable, object]  # P_w: (3,), O_*: (3, 3), angles: float


def state_values(arm: Arm, q: np.ndarray) -> Values:
    """All five local state variables at q (both spaces share O_w)."""
    cpsa, hat = arm.states(q)
    return {
        StateVariable.P_W: np.array(cpsa.P_w),
        StateVariable.O_W: np.array(cpsa.O_w),
        StateVariable.THETA_SW: float(cpsa.theta_sw),
        StateVariable.O_S: np.array(hat.O_s),
        StateVariable.THETA_E: float(hat.alpha),
    }


def goal_value(goal: object) -> object:
    """A grounded goal G as an array (P_w), a rotation matrix (O_w, O_s) or a float."""
    if isinstance(goal, Position):
        return goal.array
    if isinstance(goal, Orientation):
        return goal.matrix
    if isinstance(goal, int | float) and not isinstance(goal, bool):
        return float(goal)
    raise A2mlError(f"a goal value is not known yet ({goal!r})")


def goal_values(primitive: Primitive) -> Values:
    """The goal values G of a goal-directed primitive, as arrays and floats."""
    return {basic.variable: goal_value(basic.goal) for basic in primitive.basics}


def moved_value(
    variable: StateVariable, start: object, unit: np.ndarray | None, amount: float
) -> object:
    """`start` moved by `amount` along its path (`language.features.path_unit` gives `unit`):
    P_w + amount·unit [m], the frame turned by `amount` [rad] about the axis unit, an angle
    plus `amount` [rad]."""
    if variable is StateVariable.P_W:
        assert unit is not None, "a moving P_w is a linear path with its direction"
        return np.asarray(start) + amount * unit
    if variable in (StateVariable.O_W, StateVariable.O_S):
        assert unit is not None, "a moving orientation turns about its axis"
        return axis_angle_matrix(unit, amount) @ np.asarray(start)
    return float(start) + amount  # type: ignore[arg-type]


def goal_primitive(values: Values) -> Primitive:
    """Values as the goal-directed primitive that reaches them (T left unknown)."""
    basics = []
    for variable, value in values.items():
        if variable is StateVariable.P_W:
            goal: Position | Orientation | float = Position(
                tuple(np.asarray(value, dtype=float).tolist())
            )
        elif variable in (StateVariable.O_W, StateVariable.O_S):
            goal = Orientation.from_matrix(np.asarray(value, dtype=float))
        else:
            goal = float(value)  # type: ignore[arg-type]
        basics.append(BasicPrimitive.goal_directed(variable, goal))
    return Primitive(tuple(basics))


def state_of(space: Space, values: Values, *, trusted: bool = True) -> CpsaState | HatState:
    """The CPSA or HAT state of a complete set of one space's values. `trusted`: computed
    values (orthonormal rotations by construction), not validated again — the search loops;
    else the states' own checks run (values that come from a user's text)."""
    if space is Space.CPSA:
        make = CpsaState.trusted if trusted else CpsaState
        return make(
            np.asarray(values[StateVariable.P_W], dtype=float),
            np.asarray(values[StateVariable.O_W], dtype=float),
            float(values[StateVariable.THETA_SW]),  # type: ignore[arg-type]
        )
    make_hat = HatState.trusted_frames if trusted else HatState.from_frames
    return make_hat(
        np.asarray(values[StateVariable.O_S], dtype=float),
        float(values[StateVariable.THETA_E]),  # type: ignore[arg-type]
        np.asarray(values[StateVariable.O_W], dtype=float),
    )


def variable_error(variable: StateVariable, a: object, b: object) -> float:
    """The distance between two values of one variable [m or rad]: |ΔP_w|, the rotation
    angle between two frames, |Δθ| (wrapped for the full-circle θ_sw)."""
    if variable is StateVariable.P_W:
        return float(np.linalg.norm(np.asarray(a) - np.asarray(b)))
    if variable in (StateVariable.O_W, StateVariable.O_S):
        relative = np.asarray(a) @ np.asarray(b).T
        cosine = (float(np.trace(relative)) - 1.0) / 2.0
        return math.acos(min(1.0, max(-1.0, cosine)))
    difference = float(a) - float(b)  # type: ignore[arg-type]
    if variable is StateVariable.THETA_SW:
        difference = math.remainder(difference, 2.0 * math.pi)
    return abs(difference)


def residuals(target: Values, achieved: Values) -> dict[str, float]:
    """Per target variable (ASCII name) its distance from the achieved value."""
    return {v.symbol: variable_error(v, achieved[v], value) for v, value in target.items()}


REACH_TOLERANCE = 1e-6  # [m] on |P_w| against the arm triangle's bounds


def goal_domain_faults(arm: Arm, primitives: tuple[Primitive | None, ...]) -> list[str]:
    """Goal values outside their variable's domain, each said with its value: θ_e outside
    (0, π] (the arm triangle's angle at the elbow), |P_w| outside [|l_u − l_f|, l_u + l_f]
    (no elbow angle reaches it). Empty when every known goal value is in its domain."""
    faults: list[str] = []
    reach = (abs(arm.l_u - arm.l_f), arm.l_u + arm.l_f)
    for primitive in primitives:
        if primitive is None:
            continue
        for basic in primitive.basics:
            goal = basic.goal
            angle = float(goal) if isinstance(goal, int | float) else None
            elbow = basic.variable is StateVariable.THETA_E and angle is not None
            if elbow and not 0.0 < angle <= math.pi:  # type: ignore[operator]
                faults.append(
                    f"theta_e goal {angle:.4g} rad is outside its domain (0, pi] "
                    "(the elbow angle of the arm triangle)"
                )
            if basic.variable is StateVariable.P_W and isinstance(goal, Position):
                distance = float(np.linalg.norm(goal.array))
                if not reach[0] - REACH_TOLERANCE <= distance <= reach[1] + REACH_TOLERANCE:
                    faults.append(
                        f"Pw goal {np.round(goal.array, 4).tolist()} m is {distance:.4f} m from "
                        f"the shoulder centre, outside the arm's reach "
                        f"[{reach[0]:.4f}, {reach[1]:.4f}] m (|l_u - l_f|, l_u + l_f)"
                    )
    return faults
