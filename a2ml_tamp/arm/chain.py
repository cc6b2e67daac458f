"""Reading the shoulder–elbow–wrist structure off a 7-joint pinocchio model.

At q = 0 the joint axes are lines in the base frame; `a2ml_tamp.arm.centres` places the
centres S (on axis 3, fixed in link 3), E (on axis 4, fixed in link 3) and W (on axis 5,
fixed in link 4) where the axes come closest, and `a2ml_tamp.arm.arm_class` classifies the
arm (anthropomorphic: the axes meet within the descriptor's tolerance; near: they miss by
the offsets it reports) or refuses it with the numbers. l_u = |E − S| and l_f = |W − E|
hold for every q; the triangle's shape depends on q4 alone (`a2ml_tamp.arm.elbow`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm.arm_class import ArmClass, classify
from a2ml_tamp.arm.centres import AxisLine, Centres, find_centres, line_distance
from a2ml_tamp.errors import NotAnthropomorphicError

__all__ = ["ArmGeometry", "AxisLine", "analyse_chain", "line_distance"]


@dataclass(frozen=True, eq=False)
class ArmGeometry:
    """Constant geometry of an anthropomorphic arm (base frame; 'in link k' = joint k's frame)."""

    shoulder_centre: np.ndarray  # S at q = 0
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
    shoulder_in_link3: np.ndarray  # S (fixed in link 3; it moves with q1, q2 if axes miss)
    wrist_distance_from_elbow_axis: float  # b⊥ [m]
    tilt: float  # h [m]: W's height along z_4 above E (0: triangle ⟂ the elbow axis)
    centres: Centres
    arm_class: ArmClass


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


def analyse_chain(
    model: pin.Model, hand_frame_id: int, tolerance: float, source: str = "<arm>"
) -> ArmGeometry:
    """The ArmGeometry of a 7-revolute-joint serial chain, or NotAnthropomorphicError."""
    data = model.createData()
    lines = _joint_lines(model, data)
    centres = find_centres(lines)
    shoulder, elbow, wrist = centres.shoulder, centres.elbow, centres.wrist
    z4 = lines[3].direction
    l_u = float(np.linalg.norm(elbow - shoulder))
    l_f = float(np.linalg.norm(wrist - elbow))
    arm_class = classify(centres, l_u, l_f, tolerance)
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
    tilt = float(to_wrist @ elbow_axis_in_3)
    if abs(tilt) <= 1e-12:
        tilt = 0.0  # an ideal arm: the triangle is ⟂ z_4 (to rounding)
    to_wrist_flat = to_wrist - elbow_axis_in_3 * float(to_wrist @ elbow_axis_in_3)
    offset = math.atan2(
        float(elbow_axis_in_3 @ np.cross(to_shoulder, to_wrist_flat)),
        float(to_shoulder @ to_wrist_flat),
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
        shoulder_in_link3=rotation3.T @ (shoulder - data.oMi[3].translation),
        wrist_distance_from_elbow_axis=float(np.linalg.norm(to_wrist_flat)),
        tilt=tilt,
        centres=centres,
        arm_class=arm_class,
    )
