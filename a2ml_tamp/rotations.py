"""Rotation matrices from axis–angle and rotation vectors (Rodrigues' formula), for loops that
build one per call: a scalar formula is much cheaper than a `scipy.spatial.transform.Rotation`
call on small inputs, whose array-API dispatch dominates there."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


def axis_angle_matrix(axis: np.ndarray | Sequence[float], angle: float) -> np.ndarray:
    """e^{[w]× angle} for a unit axis w (3,) and an angle [rad]: the 3×3 rotation."""
    x, y, z = (float(v) for v in axis)
    c, s = math.cos(angle), math.sin(angle)
    v = 1.0 - c
    return np.array(
        [
            [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
        ]
    )


def rotvec_matrix(rotvec: np.ndarray | list[float]) -> np.ndarray:
    """The rotation of rotation vector r (3,): about r / |r| by |r| [rad] (identity at 0)."""
    x, y, z = (float(v) for v in rotvec)
    angle = math.sqrt(x * x + y * y + z * z)
    if angle < 1e-12:  # e^{[r]×} = I + [r]× to first order
        return np.array([[1.0, -z, y], [z, 1.0, -x], [-y, x, 1.0]])
    return axis_angle_matrix((x / angle, y / angle, z / angle), angle)
