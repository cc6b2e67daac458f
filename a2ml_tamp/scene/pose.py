"""A rigid pose (position + rotation) in the arm's base frame: the scene's one frame type.

A `Pose` stores its position [m] and its unit quaternion [x, y, z, w] (scalar last) as
tuples of floats, so it is hashable, compares exactly and round-trips through its data
form `{"xyz": [...], "quat_xyzw": [...]}` without drift. The rotation matrix, the 4×4
homogeneous matrix and roll/pitch/yaw are derived on request.

Conventions: `rpy` = [roll, pitch, yaw] about the fixed axes x, y, z in that order,
R = R_z(yaw) R_y(pitch) R_x(roll) (URDF/ROS); a pose maps points of its own frame to the
frame it is expressed in: p_base = R p_local + position.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from a2ml_tamp.errors import InputError

UNIT_TOLERANCE = 1e-6
"""How far a quaternion's norm may be from 1 (it is then normalised) and a rotation matrix
from orthonormal, before it is refused."""

_EXACT = 1e-14  # a norm this close to 1 is kept as given (so data round-trips exactly)

Vector3 = tuple[float, float, float]
Quaternion = tuple[float, float, float, float]


def _floats(value: Any, length: int, what: str) -> tuple[float, ...]:
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise InputError(f"{what} must be a list of {length} numbers, got {value!r}")
    array = np.asarray(value)
    if array.shape != (length,) or array.dtype == bool or not np.issubdtype(array.dtype, np.number):
        raise InputError(f"{what} must be a list of {length} numbers, got {value!r}")
    array = array.astype(float)
    if not np.all(np.isfinite(array)):
        raise InputError(f"{what} must be finite, got {value!r}")
    return tuple(float(v) for v in array)


def unit_quaternion(xyzw: Any) -> Quaternion:
    """`xyzw` as a unit quaternion with w >= 0; a norm off 1 by more than UNIT_TOLERANCE is
    refused (an InputError), a smaller deviation is normalised away."""
    x, y, z, w = _floats(xyzw, 4, "a quaternion [x, y, z, w]")
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise InputError(
            f"a quaternion must have unit norm (within {UNIT_TOLERANCE}), norm {norm:.9g}"
        )
    if abs(norm - 1.0) > _EXACT:
        x, y, z, w = x / norm, y / norm, z / norm, w / norm
    if w < 0.0 or (w == 0.0 and (x, y, z) < (0.0, 0.0, 0.0)):
        x, y, z, w = -x, -y, -z, -w
    return (x + 0.0, y + 0.0, z + 0.0, w + 0.0)  # + 0.0 turns -0.0 into 0.0


def quaternion_to_matrix(q: Quaternion) -> np.ndarray:
    """The 3×3 rotation of a unit quaternion [x, y, z, w]."""
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quaternion(rotation: Any) -> Quaternion:
    """The unit quaternion [x, y, z, w] (w >= 0) of a rotation matrix.

    Refuses (InputError) a matrix that is not a rotation within UNIT_TOLERANCE
    (|RᵀR − I| or a negative determinant)."""
    r = np.asarray(rotation, dtype=float)
    if r.shape != (3, 3) or not np.all(np.isfinite(r)):
        raise InputError(f"a rotation must be a finite 3x3 matrix, got shape {r.shape}")
    error = float(np.max(np.abs(r.T @ r - np.eye(3))))
    if error > UNIT_TOLERANCE or np.linalg.det(r) <= 0.0:
        raise InputError(
            f"not a rotation matrix (|RᵀR − I| = {error:.3g}, det = {np.linalg.det(r):.6g})"
        )
    # Shepperd's method: divide by the largest of the four candidate magnitudes
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    candidates = (trace, r[0, 0], r[1, 1], r[2, 2])
    k = int(np.argmax(candidates))
    if k == 0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = ((r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s)
    elif k == 1:
        s = 2.0 * math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        q = (0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s)
    elif k == 2:
        s = 2.0 * math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2])
        q = ((r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1])
        q = ((r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s, (r[1, 0] - r[0, 1]) / s)
    x, y, z, w = (float(v) for v in q)
    norm = math.sqrt(x * x + y * y + z * z + w * w)
    return unit_quaternion((x / norm, y / norm, z / norm, w / norm))


def rpy_to_quaternion(roll: float, pitch: float, yaw: float) -> Quaternion:
    """The quaternion of R = R_z(yaw) R_y(pitch) R_x(roll) [rad]."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return unit_quaternion(
        (
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy,
        )
    )


@dataclass(frozen=True)
class Pose:
    """A frame's pose: `position` [m] and unit quaternion `quat_xyzw` (w >= 0).

    Build it with `Pose(position, quat_xyzw)`, `Pose.from_xyz_rpy`, `Pose.from_matrix`,
    `Pose.from_rotation` or `Pose.identity()`. Equality is exact on the stored numbers.
    """

    position: Vector3 = (0.0, 0.0, 0.0)
    quat_xyzw: Quaternion = (0.0, 0.0, 0.0, 1.0)

    def __post_init__(self) -> None:
        position = _floats(self.position, 3, "a position [x, y, z]")
        object.__setattr__(self, "position", tuple(v + 0.0 for v in position))
        object.__setattr__(self, "quat_xyzw", unit_quaternion(self.quat_xyzw))

    # ------------------------------------------------------------------ constructors
    @classmethod
    def identity(cls) -> Pose:
        return cls()

    @classmethod
    def from_xyz_rpy(cls, xyz: Any = (0.0, 0.0, 0.0), rpy: Any = (0.0, 0.0, 0.0)) -> Pose:
        """From a position [m] and roll, pitch, yaw [rad] (R = R_z R_y R_x)."""
        roll, pitch, yaw = _floats(rpy, 3, "rpy [roll, pitch, yaw]")
        return cls(xyz, rpy_to_quaternion(roll, pitch, yaw))

    @classmethod
    def from_rotation(cls, position: Any, rotation: Any) -> Pose:
        """From a position [m] and a 3×3 rotation matrix."""
        return cls(position, matrix_to_quaternion(rotation))

    @classmethod
    def from_matrix(cls, matrix: Any) -> Pose:
        """From a 4×4 homogeneous matrix [[R, p], [0, 0, 0, 1]]."""
        m = np.asarray(matrix, dtype=float)
        if m.shape != (4, 4) or not np.allclose(m[3], (0.0, 0.0, 0.0, 1.0)):
            raise InputError("a homogeneous matrix must be 4x4 with last row [0, 0, 0, 1]")
        return cls.from_rotation(m[0:3, 3], m[0:3, 0:3])

    # ------------------------------------------------------------------ derived forms
    @property
    def translation(self) -> np.ndarray:
        """A new (3,) array of the position [m]."""
        return np.array(self.position)

    @property
    def rotation(self) -> np.ndarray:
        """A new 3×3 rotation matrix (columns: the frame's axes in the outer frame)."""
        return quaternion_to_matrix(self.quat_xyzw)

    @property
    def matrix(self) -> np.ndarray:
        """A new 4×4 homogeneous matrix."""
        m = np.eye(4)
        m[0:3, 0:3] = self.rotation
        m[0:3, 3] = self.position
        return m

    @property
    def rpy(self) -> Vector3:
        """[roll, pitch, yaw] [rad] with R = R_z(yaw) R_y(pitch) R_x(roll); pitch in [−π/2, π/2]."""
        r = self.rotation
        pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
        if abs(r[2, 0]) < 1.0 - 1e-12:
            roll = math.atan2(r[2, 1], r[2, 2])
            yaw = math.atan2(r[1, 0], r[0, 0])
        else:  # gimbal lock: roll and yaw share one axis; put it all in yaw
            roll = 0.0
            yaw = math.atan2(-r[0, 1], r[1, 1])
        return (roll, pitch, yaw)

    # ------------------------------------------------------------------ algebra
    def __matmul__(self, other: Pose) -> Pose:
        """The composition self ∘ other (other expressed in self's frame)."""
        if not isinstance(other, Pose):
            return NotImplemented
        r = self.rotation
        return Pose.from_rotation(
            r @ np.array(other.position) + np.array(self.position), r @ other.rotation
        )

    def inverse(self) -> Pose:
        r = self.rotation
        return Pose.from_rotation(-(r.T @ np.array(self.position)), r.T)

    def transform_point(self, point: Any) -> np.ndarray:
        """The point [m] given in this pose's frame, expressed in the outer frame."""
        return self.rotation @ np.asarray(point, dtype=float) + np.array(self.position)

    def isclose(self, other: Pose, tolerance: float = 1e-9) -> bool:
        """Same pose within `tolerance` in position [m] and rotation (matrix entries)."""
        return bool(
            np.max(np.abs(np.subtract(self.position, other.position))) <= tolerance
            and np.max(np.abs(self.rotation - other.rotation)) <= tolerance
        )

    # ------------------------------------------------------------------ data form
    def to_data(self) -> dict[str, list[float]]:
        """{"xyz": [x, y, z], "quat_xyzw": [x, y, z, w]} (the plan result's pose form)."""
        return {"xyz": list(self.position), "quat_xyzw": list(self.quat_xyzw)}
