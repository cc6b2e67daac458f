"""Reference motions of primitives and segments: the cosine speed profile of eq. 9.

Every basic primitive moves its variable by a distance D in its duration T with the speed
s'(t) = (s'_max / 2)(1 − cos(2πt / T)),  D = |s'_max| T / 2  (eq. 9, Rule 5),
that is along the normalised progress σ(t) = t/T − sin(2πt/T)/(2π) ∈ [0, 1] with
σ'(t) = (1 − cos(2πt/T)) / T: zero speed at both ends, the peak 2D/T at T/2.

Which way it moves (sec. 5.3.1, the "shortest-distance" default reference):
- P_w^g: the straight line to G;  P_w^p(linear, d, S): along d by S [m];
- O^g (O_s, O_w): the shortest rotation from R0 to G (axis-angle of G R0ᵀ, angle in [0, π]);
  O^p(rotation, a, S): about the fixed base-frame axis a by S [rad] (r, l: of the initial O_s);
- θ_sw^g: the shortest signed difference, wrapped to (−π, π];  θ_e^g: G − θ_e0 (no wrap: the
  elbow angle α lies in [0, π]);  θ^p(monotonic, S): by S;  void: constant.
Angular velocities are in the base frame: Ṙ = [ω]× R. Times t are from the segment's start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation as _Rotation

from a2ml_tamp.errors import A2mlError, InputError
from a2ml_tamp.language.features import Linear, Monotonic, Rotation, Void, path_unit
from a2ml_tamp.language.primitives import BasicPrimitive
from a2ml_tamp.language.structure import Segment
from a2ml_tamp.language.values import Orientation, Position
from a2ml_tamp.language.variables import (
    VELOCITY_SIZE,
    Kind,
    Space,
    StateVariable,
    ValueKind,
    velocity_rows,
)

_ROTATION_TOLERANCE = 1e-6


def progress(t: ArrayLike, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """σ(t) and σ'(t) [1/s] of eq. 9's cosine profile over [0, T]; constant outside it."""
    if not duration > 0.0:
        raise A2mlError(f"the duration must be positive, got {duration!r}")
    clipped = np.clip(np.asarray(t, dtype=float), 0.0, duration)
    phase = (2.0 * math.pi / duration) * clipped
    sigma = clipped / duration - np.sin(phase) / (2.0 * math.pi)
    rate = (1.0 - np.cos(phase)) / duration
    return sigma, rate


class CpsaLike(Protocol):
    """A CPSA state: P_w (3,) [m], O_w (3, 3), theta_sw [rad] (read-only is enough)."""

    @property
    def P_w(self) -> np.ndarray: ...
    @property
    def O_w(self) -> np.ndarray: ...
    @property
    def theta_sw(self) -> float: ...


class HatLike(Protocol):
    """A HAT state: O_s (3, 3), theta_e [rad], O_w (3, 3) (read-only is enough)."""

    @property
    def O_s(self) -> np.ndarray: ...
    @property
    def theta_e(self) -> float: ...
    @property
    def O_w(self) -> np.ndarray: ...


@dataclass(frozen=True, eq=False)
class SpaceState:
    """Plain values of the local state variables, base frame, SI units and rad; each may be
    missing. P_w (…, 3) [m]; O_w = [f, p, f×p] and O_s = [r, l, r×l] (…, 3, 3); θ_sw, θ_e (…).
    A leading axis holds one state per time when the state comes from an array of times."""

    P_w: np.ndarray | None = None
    O_w: np.ndarray | None = None
    theta_sw: np.ndarray | float | None = None
    O_s: np.ndarray | None = None
    theta_e: np.ndarray | float | None = None

    def __post_init__(self) -> None:
        for variable, trailing in _TRAILING_SHAPES.items():
            value = getattr(self, _FIELDS[variable])
            if value is None:
                continue
            array = np.asarray(value, dtype=float)
            shape_ok = array.shape[array.ndim - len(trailing) :] == trailing
            if not (shape_ok and np.all(np.isfinite(array))):
                shape = ", ".join(("…", *map(str, trailing)))
                raise InputError(f"{_FIELDS[variable]} must be finite with shape ({shape})")
            object.__setattr__(self, _FIELDS[variable], float(array) if array.ndim == 0 else array)

    @classmethod
    def from_states(cls, cpsa: CpsaLike | None = None, hat: HatLike | None = None) -> SpaceState:
        """From a CPSA state (P_w, O_w, theta_sw) and/or a HAT state (O_s, theta_e, O_w), such
        as the arm's `arm.cpsa(q)` and `arm.hat(q)`."""
        return cls(
            P_w=cpsa.P_w if cpsa is not None else None,
            O_w=cpsa.O_w if cpsa is not None else (hat.O_w if hat is not None else None),
            theta_sw=cpsa.theta_sw if cpsa is not None else None,
            O_s=hat.O_s if hat is not None else None,
            theta_e=hat.theta_e if hat is not None else None,
        )

    def value(self, variable: StateVariable) -> np.ndarray | float:
        value = getattr(self, _FIELDS[variable])
        if value is None:
            raise InputError(f"the state has no {variable.symbol}")
        return value


_FIELDS = {
    StateVariable.P_W: "P_w",
    StateVariable.O_W: "O_w",
    StateVariable.THETA_SW: "theta_sw",
    StateVariable.O_S: "O_s",
    StateVariable.THETA_E: "theta_e",
}
_TRAILING_SHAPES = {
    StateVariable.P_W: (3,),
    StateVariable.O_W: (3, 3),
    StateVariable.THETA_SW: (),
    StateVariable.O_S: (3, 3),
    StateVariable.THETA_E: (),
}


def _rotation(value: object, what: str) -> np.ndarray:
    matrix = np.asarray(value, dtype=float)
    if matrix.shape != (3, 3) or not np.all(np.isfinite(matrix)):
        raise InputError(f"the initial {what} must be a finite 3x3 rotation matrix")
    if (
        np.max(np.abs(matrix.T @ matrix - np.eye(3))) > _ROTATION_TOLERANCE
        or np.linalg.det(matrix) < 0
    ):
        raise InputError(f"the initial {what} is not a rotation matrix")
    return matrix


def _skew(u: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])


def _wrap(angle: float) -> float:
    """`angle` wrapped to (−π, π]."""
    wrapped = math.remainder(angle, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


class BasicReference:
    """x_ref(t) and v_ref(t) of one complete basic primitive from the initial value x0.

    `shoulder` is the initial O_s = [r, l, r×l]: needed only for a rotation about r or l.
    Evaluation is vectorised: t may be a number or an array of times.
    """

    def __init__(
        self,
        basic: BasicPrimitive,
        initial: np.ndarray | float,
        shoulder: np.ndarray | None = None,
    ) -> None:
        if not basic.is_complete():
            raise A2mlError(
                f"{basic.variable.symbol} has unknown parameters: complete and ground it first"
            )
        assert isinstance(basic.duration, float)
        self.variable = basic.variable
        self.duration = basic.duration
        kind = basic.variable.value_kind
        if kind is ValueKind.ROTATION:
            self._rotation_setup(basic, _rotation(initial, basic.variable.symbol), shoulder)
        else:
            if kind is ValueKind.VECTOR3:
                start = np.asarray(initial, dtype=float)
                if start.shape != (3,) or not np.all(np.isfinite(start)):
                    raise InputError("the initial P_w must be a finite 3-vector")
            else:
                start = np.asarray(initial, dtype=float)
                if start.shape != () or not np.isfinite(start):
                    raise InputError(f"the initial {basic.variable.symbol} must be finite")
            self._start = start
            self._delta = self._change(basic, start)
            self.distance = float(np.linalg.norm(self._delta))

    def _change(self, basic: BasicPrimitive, start: np.ndarray) -> np.ndarray:
        """x(T) − x0 for a position or an angle."""
        if basic.kind is Kind.GOAL:
            goal = basic.goal
            if isinstance(goal, Position):
                return goal.array - start
            assert isinstance(goal, float)
            difference = goal - float(start)
            return np.asarray(
                _wrap(difference) if basic.variable is StateVariable.THETA_SW else difference
            )
        size = basic.size
        assert isinstance(size, float)
        if isinstance(basic.feature, Linear):
            unit = path_unit(basic.feature)
            assert unit is not None
            return size * unit
        if isinstance(basic.feature, Monotonic):
            return np.asarray(size)
        assert isinstance(basic.feature, Void)
        return np.zeros_like(start)

    def _rotation_setup(
        self, basic: BasicPrimitive, start: np.ndarray, shoulder: np.ndarray | None
    ) -> None:
        """R(σ) = exp(σ θ [u]×) R0 = R0 + sin(σθ) [u]× R0 + (1 − cos(σθ)) [u]×² R0 (Rodrigues,
        with the axis u and the signed angle θ fixed for the whole primitive)."""
        if basic.kind is Kind.GOAL:
            goal = basic.goal
            assert isinstance(goal, Orientation)
            rotvec = _Rotation.from_matrix(goal.matrix @ start.T).as_rotvec()
            angle = float(np.linalg.norm(rotvec))
            axis = rotvec / angle if angle > 0.0 else np.zeros(3)
        elif isinstance(basic.feature, Rotation):
            if shoulder is None and basic.variable is StateVariable.O_S:
                shoulder = start
            unit = path_unit(basic.feature, shoulder)
            assert unit is not None and isinstance(basic.size, float)
            axis = unit
            angle = basic.size
        else:
            angle, axis = 0.0, np.zeros(3)
        skew = _skew(axis)
        self._start = start
        self._angle = angle
        self._omega = angle * axis
        self._first = skew @ start
        self._second = skew @ skew @ start
        self.distance = abs(angle)

    @property
    def peak_speed(self) -> float:
        """2D/T: the speed at T/2 (eq. 9)."""
        return 2.0 * self.distance / self.duration

    def value(self, t: ArrayLike) -> np.ndarray | float:
        """x_ref(t): (…, 3) position, (…, 3, 3) rotation, or (…) angle."""
        return self._value(progress(t, self.duration)[0])

    def rate(self, t: ArrayLike) -> np.ndarray | float:
        """v_ref(t): (…, 3) linear or angular velocity (base frame), or (…) angle rate."""
        return self._rate(progress(t, self.duration)[1])

    def _value(self, sigma: np.ndarray) -> np.ndarray | float:
        if self.variable.value_kind is ValueKind.ROTATION:
            phase = sigma[..., None, None] * self._angle
            return self._start + np.sin(phase) * self._first + (1.0 - np.cos(phase)) * self._second
        if self.variable.value_kind is ValueKind.VECTOR3:
            return self._start + sigma[..., None] * self._delta
        value = self._start + sigma * self._delta
        return float(value) if value.ndim == 0 else value

    def _rate(self, speed: np.ndarray) -> np.ndarray | float:
        if self.variable.value_kind is ValueKind.ROTATION:
            return speed[..., None] * self._omega
        if self.variable.value_kind is ValueKind.VECTOR3:
            return speed[..., None] * self._delta
        rate = speed * self._delta
        return float(rate) if rate.ndim == 0 else rate


class SegmentReference:
    """The reference of a complete segment: every variable of its space from an initial state,
    and the 7-vector V_ref in the layout of eq. 7 (see variables.velocity_rows)."""

    def __init__(self, segment: Segment, initial: SpaceState) -> None:
        if not segment.is_complete():
            raise A2mlError("the segment has unknown parameters: complete and ground it first")
        self.segment = segment
        self.space: Space = segment.space
        duration = segment.duration
        assert isinstance(duration, float)
        self.duration = duration
        self.references = {
            b.variable: BasicReference(b, initial.value(b.variable), initial.O_s)
            for b in segment.basics
        }
        self._rows = [(velocity_rows(self.space, v), r) for v, r in self.references.items()]

    def state(self, t: ArrayLike) -> SpaceState:
        """x_ref(t) of every variable of the segment's space."""
        sigma = progress(t, self.duration)[0]
        values: dict[str, Any] = {_FIELDS[v]: r._value(sigma) for v, r in self.references.items()}
        return SpaceState(**values)

    def velocity(self, t: ArrayLike) -> np.ndarray:
        """V_ref(t): (…, 7), [P_w', O_w', θ_sw'] in CPSA or [O_s', θ_e', O_w'] in HAT."""
        speed = progress(t, self.duration)[1]
        result = np.empty((*speed.shape, VELOCITY_SIZE))
        for rows, reference in self._rows:
            rate = np.asarray(reference._rate(speed))
            result[..., rows] = rate if rate.ndim > speed.ndim else rate[..., None]
        return result
