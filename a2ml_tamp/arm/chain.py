"""Reading the anthropomorphic structure off a 7-joint pinocchio model.

At q = 0 the joint axes are lines in the base frame. The shoulder centre S is the common
point of axes 1–3 and the wrist centre W that of axes 5–7 (least squares, then checked:
each axis must pass within the descriptor's tolerance). The elbow centre E is the foot,
on the elbow axis (4), of the common perpendicular between axes 3 and 4. S and E are
fixed in link 3 and W in link 4, so l_u = |E − S| and l_f = |W − E| hold for every q.

The arm triangle S, E, W must be perpendicular to the elbow axis (as for both of the
paper's arms: l · z_4 = ±1, section 5.3.1); then the triangle angle changes exactly
with the elbow joint and l = ±z_4. A chain that misses any of these is refused with the
numbers that miss.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from a2ml_tamp.errors import NotAnthropomorphicError

_PARALLEL_SINE = 1e-6


@dataclass(frozen=True, eq=False)
class AxisLine:
    """A joint axis as a line: a point on it and a unit direction (base frame, q = 0)."""

    origin: np.ndarray
    direction: np.ndarray

    def distance_to_point(self, point: np.ndarray) -> float:
        offset = point - self.origin
        return float(np.linalg.norm(offset - self.direction * float(offset @ self.direction)))


def line_distance(a: AxisLine, b: AxisLine) -> float:
    """Shortest distance between two infinite lines."""
    normal = np.cross(a.direction, b.direction)
    size = float(np.linalg.norm(normal))
    offset = b.origin - a.origin
    if size < _PARALLEL_SINE:
        return float(np.linalg.norm(np.cross(offset, a.direction)))
    return abs(float(offset @ normal)) / size


def _angle_deg(a: AxisLine, b: AxisLine) -> float:
    return math.degrees(math.acos(min(1.0, abs(float(a.direction @ b.direction)))))


def common_point(lines: list[AxisLine]) -> np.ndarray:
    """The point nearest to all lines in the least-squares sense."""
    system = np.zeros((3, 3))
    rhs = np.zeros(3)
    for line in lines:
        projector = np.eye(3) - np.outer(line.direction, line.direction)
        system += projector
        rhs += projector @ line.origin
    return np.linalg.solve(system, rhs)


def closest_point_on_second(first: AxisLine, second: AxisLine) -> np.ndarray:
    """The foot, on `second`, of the common perpendicular of two non-parallel lines."""
    d1, d2 = first.direction, second.direction
    w0 = first.origin - second.origin
    b = float(d1 @ d2)
    d, e = float(d1 @ w0), float(d2 @ w0)
    denominator = 1.0 - b * b
    t2 = (e - b * d) / denominator
    return second.origin + t2 * d2


@dataclass(frozen=True, eq=False)
class ArmGeometry:
    """Constant geometry of an anthropomorphic arm (base frame; 'in link k' = joint k's frame)."""

    shoulder_centre: np.ndarray  # S
    shoulder_axes_zero: np.ndarray  # (3, 3) columns: axes 1–3 at q = 0
    link3_rotation_zero: np.ndarray  # R_3(0)
    elbow_in_link3: np.ndarray  # E
    upper_arm_in_link3: np.ndarray  # r, unit
    elbow_axis_in_link3: np.ndarray  # z_4, unit
    elbow_angle_offset: float  # ψ0: signed angle (about z_4) from E→S to E→W at q4 = 0
    link4_in_link3_zero: np.ndarray  # R_3(0)ᵀ R_4(0)
    wrist_in_link4: np.ndarray  # W
    wrist_axes_in_link4: np.ndarray  # (3, 3) columns: axes 5–7 in link 4, q5..7 = 0
    hand_in_link4_zero: np.ndarray  # R_4(0)ᵀ R_hand(0)
    l_u: float
    l_f: float


def _joint_lines(model: pin.Model, data: pin.Data) -> list[AxisLine]:
    q0 = pin.neutral(model)
    pin.computeJointJacobians(model, data, q0)
    jacobian = pin.getJointJacobian(model, data, 7, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    lines = []
    for joint_id in range(1, 8):
        direction = jacobian[3:6, joint_id - 1].copy()
        direction /= np.linalg.norm(direction)
        lines.append(AxisLine(data.oMi[joint_id].translation.copy(), direction))
    return lines


def _check_meet(lines: list[AxisLine], first: int, what: str, tolerance: float) -> np.ndarray:
    group = lines[first - 1 : first + 2]
    for i in range(2):  # consecutive axes must differ; the outer two may align (a singularity)
        sine = float(np.linalg.norm(np.cross(group[i].direction, group[i + 1].direction)))
        if sine < 1e-3:
            raise NotAnthropomorphicError(
                f"{what} axes {first + i} and {first + i + 1} are parallel "
                f"({_angle_deg(group[i], group[i + 1]):.3f}°); a spherical {what} needs three "
                "independent axes"
            )
    centre = common_point(group)
    misses = [(first + k, group[k].distance_to_point(centre)) for k in range(3)]
    worst = max(distance for _, distance in misses)
    if worst > tolerance:
        pairs = ", ".join(
            f"{first + i}-{first + j}: {line_distance(group[i], group[j]):.6f} m"
            for i in range(3)
            for j in range(i + 1, 3)
        )
        raise NotAnthropomorphicError(
            f"{what} axes {first}-{first + 2} do not meet in one point (tolerance "
            f"{tolerance:g} m): distances between axes {pairs}"
        )
    return centre


def analyse_chain(
    model: pin.Model, hand_frame_id: int, tolerance: float, source: str = "<arm>"
) -> ArmGeometry:
    """The ArmGeometry of a 7-revolute-joint serial chain, or NotAnthropomorphicError."""
    data = model.createData()
    lines = _joint_lines(model, data)
    shoulder = _check_meet(lines, 1, "shoulder", tolerance)
    wrist = _check_meet(lines, 5, "wrist", tolerance)
    upper_axis, elbow_axis = lines[2], lines[3]
    if float(np.linalg.norm(np.cross(upper_axis.direction, elbow_axis.direction))) < 1e-3:
        raise NotAnthropomorphicError("the elbow axis (4) is parallel to the upper-arm axis (3)")
    elbow = closest_point_on_second(upper_axis, elbow_axis)
    z4 = elbow_axis.direction
    l_u = float(np.linalg.norm(elbow - shoulder))
    l_f = float(np.linalg.norm(wrist - elbow))
    if l_u < 10 * tolerance or l_f < 10 * tolerance:
        raise NotAnthropomorphicError(
            f"degenerate arm triangle: upper arm {l_u:.6f} m, forearm {l_f:.6f} m"
        )
    along_s = float((shoulder - elbow) @ z4)
    along_w = float((wrist - elbow) @ z4)
    if abs(along_s) > tolerance or abs(along_w) > tolerance:
        raise NotAnthropomorphicError(
            "the arm triangle S, E, W is not perpendicular to the elbow axis: along axis 4 "
            f"the shoulder centre lies {along_s:+.6f} m and the wrist centre {along_w:+.6f} m "
            f"from the elbow centre (tolerance {tolerance:g} m)"
        )
    if model.frames[hand_frame_id].parentJoint != 7:
        raise NotAnthropomorphicError(
            f"the hand frame {model.frames[hand_frame_id].name!r} is not moved by the last joint"
        )
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    rotation3 = data.oMi[3].rotation.copy()
    rotation4 = data.oMi[4].rotation.copy()
    hand_rotation = data.oMf[hand_frame_id].rotation.copy()
    upper_in_3 = rotation3.T @ ((elbow - shoulder) / l_u)
    elbow_axis_in_3 = rotation3.T @ z4
    to_shoulder = rotation3.T @ (shoulder - elbow)
    to_wrist = rotation3.T @ (wrist - elbow)
    offset = math.atan2(
        float(elbow_axis_in_3 @ np.cross(to_shoulder, to_wrist)), float(to_shoulder @ to_wrist)
    )
    wrist_axes = np.column_stack([rotation4.T @ lines[k].direction for k in (4, 5, 6)])
    return ArmGeometry(
        shoulder_centre=shoulder,
        shoulder_axes_zero=np.column_stack([lines[k].direction for k in (0, 1, 2)]),
        link3_rotation_zero=rotation3,
        elbow_in_link3=rotation3.T @ (elbow - data.oMi[3].translation),
        upper_arm_in_link3=upper_in_3,
        elbow_axis_in_link3=elbow_axis_in_3,
        elbow_angle_offset=offset,
        link4_in_link3_zero=rotation3.T @ rotation4,
        wrist_in_link4=rotation4.T @ (wrist - data.oMi[4].translation),
        wrist_axes_in_link4=wrist_axes,
        hand_in_link4_zero=rotation4.T @ hand_rotation,
        l_u=l_u,
        l_f=l_f,
    )
