"""Recognition: the A²ML primitives that describe each movement segment of a recording.

For a segment (a `Window` of the state series) every state variable is fitted by the
features of eq. 3 / sec. 4.2, in this order:

- void: the variable stays within `VOID_POSITION` [m] / `VOID_ANGLE` [rad] of its start
  value (MPB^p(t, void, 0, T));
- a path: P_w along a straight line (d the chord's direction, S its length); O_s or O_w
  turning about a fixed axis — r or l of the segment's initial HAT state, z_b, or else the
  fitted axis of the whole turn (S its angle); θ_sw or θ_e changing monotonically (S the
  change). Accepted when the fit error is within the tolerance
  `POSITION_TOLERANCE + RELATIVE_TOLERANCE·|S|` (angles: `ANGLE_TOLERANCE + …`);
- else goal-directed: MPB^g(t, G, T) with G the value at the segment's end; its "fit
  error" is the largest distance of the recorded path from the shortest path to G (what a
  goal-directed primitive is executed as, sec. 5.3.1): how much the path is left free.

A goal-directed primitive executed along its shortest path (a straight line, a turn about
one axis: what the QP does with a goal) leaves the same record as a path-constrained one,
and is described as the path.

The fit error of a feature is the largest distance (m, or rad of the relative rotation)
of a recorded sample from the feature's model path between the start and end values: the
segment [P0, P1] for a line, exp(φ a) R0 with φ between 0 and S for a turn, the running
extreme for a monotonic angle (how far the angle goes back, over or short).

The segment's space (CPSA or HAT, eq. 4 lines 12-16) is the one that describes it with the
fewest goal-directed primitives, then the most held (void) ones, then the fewest turns
about a fitted (unnamed) axis, then the smallest sum of fit errors over tolerances: the
simplest description of the same motion. The primitives are MP (the path-constrained
ones) +Pa MP^- (the goal-directed ones).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation as _Rotation

from a2ml_tamp.language import (
    Axis,
    BasicPrimitive,
    Kind,
    Linear,
    Monotonic,
    Orientation,
    Position,
    Primitive,
    Rotation,
    Segment,
    Space,
    StateVariable,
    complete_variables,
)
from a2ml_tamp.transfer.segmentation import Window
from a2ml_tamp.transfer.series import StateSeries

VOID_POSITION = 0.004  # [m]
VOID_ANGLE = 0.03  # [rad]
POSITION_TOLERANCE = 0.004  # [m]
ANGLE_TOLERANCE = 0.03  # [rad]
RELATIVE_TOLERANCE = 0.05  # of |S|
AXIS_SNAP = np.radians(10.0)  # a fitted axis this close to r, l or z_b is named as that axis
DIGITS = 5  # positions, angles, S and T are written rounded to 1e-5 (m, rad, s)


@dataclass(frozen=True)
class PrimitiveFit:
    """One variable of a segment: its basic primitive, the fit error [m or rad] and the
    tolerance it was held to, and what was fitted (`feature`: void, linear, rotation about
    …, monotonic, or goal)."""

    basic: BasicPrimitive
    error: float
    tolerance: float
    feature: str

    @property
    def variable(self) -> StateVariable:
        return self.basic.variable

    @property
    def unit(self) -> str:
        return "m" if self.variable is StateVariable.P_W else "rad"

    def describe(self) -> str:
        if self.unit == "m":
            return f"{self.variable.symbol} {self.feature} {self.error * 1000:.1f} mm"
        return f"{self.variable.symbol} {self.feature} {np.degrees(self.error):.2f} deg"


@dataclass(frozen=True)
class SegmentFit:
    """A recognised segment: the window, the segment (MP +Pa MP^-), the fit of each of its
    variables, and the fits of the other space (for the record)."""

    window: Window
    segment: Segment
    fits: tuple[PrimitiveFit, ...]
    t_start: float
    t_end: float

    @property
    def space(self) -> Space:
        return self.segment.space

    @property
    def max_error(self) -> float:
        return max(f.error / f.tolerance for f in self.fits)


def _tolerance(base: float, size: float) -> float:
    return base + RELATIVE_TOLERANCE * abs(size)


def _round(value: float) -> float:
    return round(float(value), DIGITS) + 0.0


def _vector(values: np.ndarray) -> tuple[float, float, float]:
    return (_round(values[0]), _round(values[1]), _round(values[2]))


def fit_position(P: np.ndarray, duration: float) -> PrimitiveFit:
    """P_w over a segment (n×3 [m]): void, linear or a goal (module docstring)."""
    variable = StateVariable.P_W
    offsets = P - P[0]
    wander = float(np.max(np.linalg.norm(offsets, axis=1)))
    chord = P[-1] - P[0]
    length = float(np.linalg.norm(chord))
    if wander <= VOID_POSITION:
        return PrimitiveFit(BasicPrimitive.held(variable, duration), wander, VOID_POSITION, "void")
    direction = chord / length if length > 0 else offsets[int(np.argmax(wander))] / wander
    along = np.clip(offsets @ direction, 0.0, length)
    error = float(np.max(np.linalg.norm(offsets - along[:, None] * direction, axis=1)))
    tolerance = _tolerance(POSITION_TOLERANCE, length)
    if error <= tolerance and length > 0:
        basic = BasicPrimitive.path_constrained(
            variable, Linear(_vector(direction)), _round(length), duration
        )
        return PrimitiveFit(basic, error, tolerance, "linear")
    basic = BasicPrimitive.goal_directed(variable, Position(_vector(P[-1])), duration)
    return PrimitiveFit(basic, error, tolerance, "goal")


def _turn_error(relative: _Rotation, axis: np.ndarray, size: float) -> float:
    """The largest angle between the relative rotations and exp(φ axis), φ their projection
    on axis clipped to [0, S] (or [S, 0])."""
    rotvecs = relative.as_rotvec()
    phi = np.clip(rotvecs @ axis, min(0.0, size), max(0.0, size))
    model = _Rotation.from_rotvec(phi[:, None] * axis[None, :])
    return float(np.max((model.inv() * relative).magnitude()))


def fit_orientation(
    R: np.ndarray, variable: StateVariable, shoulder: np.ndarray, duration: float
) -> PrimitiveFit:
    """O_s or O_w over a segment (n×3×3): void, a turn about r, l, z_b or a fitted axis
    (r, l: columns of the initial O_s `shoulder`), or a goal (module docstring)."""
    relative = _Rotation.from_matrix(R) * _Rotation.from_matrix(R[0]).inv()
    wander = float(np.max(relative.magnitude()))
    if wander <= VOID_ANGLE:
        return PrimitiveFit(BasicPrimitive.held(variable, duration), wander, VOID_ANGLE, "void")
    total = relative[-1].as_rotvec()
    angle = float(np.linalg.norm(total))
    fitted = total / angle if angle > 1e-9 else np.array([0.0, 0.0, 1.0])
    tolerance = _tolerance(ANGLE_TOLERANCE, angle)
    candidates: list[tuple[float, Axis | tuple[float, float, float], float, str]] = []
    named = {Axis.R: shoulder[:, 0], Axis.L: shoulder[:, 1], Axis.Z_B: np.array([0.0, 0.0, 1.0])}
    for name, vector in named.items():
        if abs(float(fitted @ vector)) >= np.cos(AXIS_SNAP):
            size = float(total @ vector)
            error = _turn_error(relative, vector, size)
            candidates.append((error, name, size, f"rotation about {name.value}"))
    named_fit = min(candidates, key=lambda c: c[0]) if candidates else None
    if named_fit is not None and named_fit[0] <= tolerance:
        error, axis, size, feature = named_fit
    else:
        error = _turn_error(relative, fitted, angle)
        axis, size, feature = _vector(fitted), angle, "rotation about a fitted axis"
    if error <= tolerance:
        basic = BasicPrimitive.path_constrained(variable, Rotation(axis), _round(size), duration)
        return PrimitiveFit(basic, error, tolerance, feature)
    goal = Orientation.from_matrix(R[-1])
    return PrimitiveFit(
        BasicPrimitive.goal_directed(variable, goal, duration), error, tolerance, "goal"
    )


def fit_angle(theta: np.ndarray, variable: StateVariable, duration: float) -> PrimitiveFit:
    """θ_sw (unwrapped) or θ_e over a segment: void, monotonic or a goal."""
    change = theta - theta[0]
    wander = float(np.max(np.abs(change)))
    if wander <= VOID_ANGLE:
        return PrimitiveFit(BasicPrimitive.held(variable, duration), wander, VOID_ANGLE, "void")
    size = float(change[-1])
    y = np.sign(size) * change if size != 0 else change
    error = float(max(np.max(np.maximum.accumulate(y) - y), np.max(y) - abs(size), -np.min(y), 0.0))
    tolerance = _tolerance(ANGLE_TOLERANCE, size)
    if error <= tolerance and size != 0:
        basic = BasicPrimitive.path_constrained(variable, Monotonic(), _round(size), duration)
        return PrimitiveFit(basic, error, tolerance, "monotonic")
    goal = float(theta[-1])
    if variable is StateVariable.THETA_SW:
        goal = float(np.angle(np.exp(1j * goal)))
    return PrimitiveFit(
        BasicPrimitive.goal_directed(variable, _round(goal), duration), error, tolerance, "goal"
    )


def fit_variables(
    series: StateSeries, window: Window, duration: float
) -> dict[StateVariable, PrimitiveFit]:
    """Every state variable of both spaces fitted over `window`, with T = `duration`."""
    part = slice(window.start, window.stop + 1)
    shoulder = series.O_s[window.start]
    return {
        StateVariable.P_W: fit_position(series.P_w[part], duration),
        StateVariable.O_W: fit_orientation(series.O_w[part], StateVariable.O_W, shoulder, duration),
        StateVariable.THETA_SW: fit_angle(series.theta_sw[part], StateVariable.THETA_SW, duration),
        StateVariable.O_S: fit_orientation(series.O_s[part], StateVariable.O_S, shoulder, duration),
        StateVariable.THETA_E: fit_angle(series.theta_e[part], StateVariable.THETA_E, duration),
    }


def _score(fits: list[PrimitiveFit]) -> tuple[int, int, int, float]:
    goals = sum(f.basic.kind is Kind.GOAL for f in fits)
    voids = sum(f.feature == "void" for f in fits)
    fitted = sum(f.feature == "rotation about a fitted axis" for f in fits)
    return goals, -voids, fitted, sum(f.error / f.tolerance for f in fits)


def recognise_segment(series: StateSeries, window: Window) -> SegmentFit:
    """The segment of `window` in its simpler space (module docstring)."""
    duration = _round(window.duration)
    fits = fit_variables(series, window, duration)
    best: tuple[tuple[int, int, int, float], Space] | None = None
    for space in (Space.CPSA, Space.HAT):
        score = _score([fits[v] for v in complete_variables(space)])
        if best is None or score < best[0]:
            best = (score, space)
    assert best is not None
    chosen = [fits[v] for v in complete_variables(best[1])]
    paths = tuple(f.basic for f in chosen if f.basic.kind is Kind.PATH)
    goals = tuple(f.basic for f in chosen if f.basic.kind is Kind.GOAL)
    if paths and goals:
        segment = Segment(Primitive(paths), Primitive(goals))
    else:
        segment = Segment(Primitive(paths or goals))
    return SegmentFit(
        window,
        segment,
        tuple(chosen),
        float(series.t[window.start]),
        float(series.t[window.stop]),
    )
