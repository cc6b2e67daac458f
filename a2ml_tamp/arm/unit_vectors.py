"""Direction fields of a descriptor: unit vectors read leniently, and the base frame's up.

Hand-written descriptors give directions to a few digits (`[0, 0.7071, -0.7071]`). A vector
whose norm is within `UNIT_LENIENCY` (1e-3) of 1 is normalised, with a note saying so (the
note reaches `ArmDescriptor.notes`); a larger deviation is refused with the norm. Two
directions that must be perpendicular (finger and palm axes) within 1e-3 have the second
made exactly perpendicular to the first, with a note; past that they are refused.
"""

from __future__ import annotations

import math

import numpy as np

from a2ml_tamp.config_file import FieldReader

UNIT_LENIENCY = 1e-3
UP_TOLERANCE_DEG = 10.0  # how far a base frame's z may be from the URDF root's z without `up:`


def unit_vector(fields: FieldReader, key: str, notes: list[str]) -> np.ndarray:
    """The 3-vector field `key`, normalised if its norm is within 1e-3 of 1."""
    vector = fields.vector(key, 3)
    norm = float(np.linalg.norm(vector))
    if abs(norm - 1.0) > UNIT_LENIENCY:
        raise fields.error(
            key,
            f"must be a unit vector (norm {norm:.6g}; within {UNIT_LENIENCY:g} it is normalised)",
        )
    if norm != 1.0:
        where = ".".join(str(p) for p in (*fields.path, key))
        notes.append(f"{where}: normalised (norm was {norm:.9g})")
    return vector / norm


def perpendicular_to(
    fields: FieldReader, key: str, vector: np.ndarray, reference: np.ndarray, notes: list[str]
) -> np.ndarray:
    """`vector` (unit) made exactly perpendicular to the unit `reference` if |dot| ≤ 1e-3."""
    dot = float(vector @ reference)
    if abs(dot) > UNIT_LENIENCY:
        raise fields.error(key, f"must be perpendicular to finger_axis (dot {dot:.3g})")
    if dot != 0.0:
        fixed = vector - dot * reference
        where = ".".join(str(p) for p in (*fields.path, key))
        notes.append(f"{where}: made perpendicular to finger_axis (dot was {dot:.3g})")
        return fixed / float(np.linalg.norm(fixed))
    return vector


def up_rotation(up: np.ndarray) -> np.ndarray:
    """The smallest rotation R (columns: the planning frame's axes in base-frame coordinates)
    whose z column is the unit vector `up`."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(z, up)
    sine = float(np.linalg.norm(axis))
    cosine = float(z @ up)
    if sine < 1e-12:
        return np.eye(3) if cosine > 0 else np.diag([1.0, -1.0, -1.0])
    axis /= sine
    angle = math.atan2(sine, cosine)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)
