"""Goal values G of goal-directed primitives (eq. 3): a position, an orientation or an angle.

P_w: a 3-vector [m] in the base frame, from the shoulder centre. O_w and O_s: a frame written
by its first two axes (O_w = [f, p, f×p], O_s = [r, l, r×l], sec. 4.2). θ_sw, θ_e: a float
[rad]. Values keep the numbers they were given, so that printing and parsing them again gives
the same floats; derived quantities (the third axis, the matrix) are computed when asked.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation as _Rotation

from a2ml_tamp.errors import InputError
from a2ml_tamp.language.variables import StateVariable, ValueKind

UNIT_TOLERANCE = 1e-6
"""How far an axis may be from unit length, and two axes from perpendicular (as a dot)."""

Vector3 = tuple[float, float, float]


def as_float(value: object, what: str) -> float:
    """`value` as a finite float, or an InputError naming `what`."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError(f"{what} must be a number, got {_describe(value)}")
    number = float(value)
    if not math.isfinite(number):
        raise InputError(f"{what} must be finite, got {number!r}")
    return number


def as_vector3(value: object, what: str) -> Vector3:
    """`value` (a sequence or array of 3 numbers) as a tuple of 3 finite floats."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise InputError(f"{what} must be a vector of 3 numbers, got {_describe(value)}")
    array = np.asarray(value)
    if array.shape != (3,):
        raise InputError(f"{what} must be a vector of 3 numbers, got shape {array.shape}")
    x, y, z = (as_float(item, what) for item in array.tolist())
    return (x, y, z)


def direction(vector: Vector3 | np.ndarray) -> np.ndarray:
    """The unit vector along `vector` (scaled first, so huge or tiny entries do not overflow)."""
    array = np.asarray(vector, dtype=float)
    scale = float(np.max(np.abs(array)))
    if scale == 0.0:
        raise InputError("a direction must not be the zero vector")
    array = array / scale
    return array / float(np.linalg.norm(array))


def _describe(value: object) -> str:
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    return f"{type(value).__name__} {value!r}"


@dataclass(frozen=True)
class Position:
    """A wrist-centre position P_w [m]: base frame, from the shoulder centre (goal of P_w^g)."""

    xyz: Vector3

    def __post_init__(self) -> None:
        object.__setattr__(self, "xyz", as_vector3(self.xyz, "a position"))

    @property
    def array(self) -> np.ndarray:
        """A new (3,) array of the position."""
        return np.array(self.xyz)


@dataclass(frozen=True)
class Orientation:
    """A frame by its first two axes x, y (unit, perpendicular); its matrix is [x, y, x×y].

    O_w is written by f (x) and p (y), O_s by r (x) and l (y) (sec. 4.2). The given axes are
    kept as they are; `matrix` is the exact rotation nearest to them that keeps x's direction.
    """

    x: Vector3
    y: Vector3

    def __post_init__(self) -> None:
        x = as_vector3(self.x, "an orientation's first axis")
        y = as_vector3(self.y, "an orientation's second axis")
        for name, axis in (("first", x), ("second", y)):
            norm = math.sqrt(sum(c * c for c in axis))
            if abs(norm - 1.0) > UNIT_TOLERANCE:
                raise InputError(
                    f"an orientation's {name} axis must be a unit vector (norm {norm:.9g})"
                )
        dot = sum(a * b for a, b in zip(x, y, strict=True))
        if abs(dot) > UNIT_TOLERANCE:
            raise InputError(f"an orientation's two axes must be perpendicular (dot {dot:.3g})")
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "y", y)

    @property
    def matrix(self) -> np.ndarray:
        """The rotation [x, y, x×y] (columns), made exactly orthonormal (Gram-Schmidt from x)."""
        x = np.array(self.x) / np.linalg.norm(self.x)
        y = np.array(self.y) - float(np.dot(self.y, x)) * x
        y /= np.linalg.norm(y)
        return np.column_stack([x, y, np.cross(x, y)])

    @classmethod
    def from_matrix(cls, matrix: object) -> Orientation:
        """From a right-handed rotation matrix (its first two columns are kept as given)."""
        array = np.asarray(matrix, dtype=float)
        if array.shape != (3, 3) or not np.all(np.isfinite(array)):
            raise InputError(
                f"a rotation matrix must be a finite 3x3 array, got shape {array.shape}"
            )
        orientation = cls(tuple(array[:, 0].tolist()), tuple(array[:, 1].tolist()))
        third = np.cross(array[:, 0], array[:, 1])
        if np.max(np.abs(third - array[:, 2])) > 10 * UNIT_TOLERANCE:
            raise InputError(
                "the matrix is not a right-handed rotation (column 2 ≠ column 0 × column 1)"
            )
        return orientation

    @classmethod
    def from_rpy(cls, roll: float, pitch: float, yaw: float) -> Orientation:
        """From roll, pitch, yaw [rad] about the fixed base axes x, y, z in that order:
        R = R_z(yaw) R_y(pitch) R_x(roll) (the URDF/ROS convention)."""
        angles = [as_float(a, name) for a, name in ((roll, "roll"), (pitch, "pitch"), (yaw, "yaw"))]
        return cls.from_matrix(_Rotation.from_euler("xyz", angles).as_matrix())

    @classmethod
    def from_quaternion(cls, xyzw: object) -> Orientation:
        """From a quaternion [x, y, z, w] (scalar last; normalised here)."""
        array = np.asarray(xyzw, dtype=float)
        if array.shape != (4,) or not np.all(np.isfinite(array)) or not np.any(array):
            raise InputError("a quaternion must be 4 finite numbers [x, y, z, w], not all zero")
        return cls.from_matrix(_Rotation.from_quat(array).as_matrix())


AXIS_NAMES = {StateVariable.O_W: ("f", "p"), StateVariable.O_S: ("r", "l")}
"""How an orientation's two axes are named: O_w = [f, p, f×p], O_s = [r, l, r×l]."""

Goal = Position | Orientation | float
"""A goal value G: Position for P_w, Orientation for O_s and O_w, a float [rad] for angles."""


def as_goal(variable: StateVariable, value: object) -> Goal:
    """`value` as a goal of `variable`: a Position (or 3 numbers) for P_w, an Orientation (or a
    rotation matrix) for O_s and O_w, a number [rad] for θ_sw and θ_e."""
    kind = variable.value_kind
    what = f"the goal of {variable.symbol}"
    if kind is ValueKind.VECTOR3:
        return value if isinstance(value, Position) else Position(as_vector3(value, what))
    if kind is ValueKind.ROTATION:
        if isinstance(value, Orientation):
            return value
        if isinstance(value, (Sequence, np.ndarray)) and np.shape(value) == (3, 3):
            return Orientation.from_matrix(value)
        raise InputError(
            f"{what} must be an orientation or a 3x3 rotation matrix, got {_describe(value)}"
        )
    return as_float(value, what)
