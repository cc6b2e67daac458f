"""Helpers of the scene tests: where the arm's collision shapes are, from pinocchio directly."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin


@dataclass(frozen=True)
class CapsuleAt:
    """An arm capsule at a configuration: its link name, joint, centre, axes (columns), radius
    and half-length, all in the base frame [m]."""

    link: str
    joint: int
    centre: np.ndarray
    axes: np.ndarray
    radius: float
    half_length: float

    @property
    def axis(self) -> np.ndarray:
        return self.axes[:, 2]

    def surface_points(self, count: int, rng: np.random.Generator) -> np.ndarray:
        """`count` points on the capsule's surface."""
        directions = rng.normal(size=(count, 3))
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        along = rng.uniform(-self.half_length, self.half_length, size=count)
        return self.centre + along[:, None] * self.axis + self.radius * directions


def arm_capsules(arm, q) -> list[CapsuleAt]:
    """The capsules of the arm's links at q (the torso box is left out)."""
    data = arm.model.createData()
    geometry_data = arm.collision_model.createData()
    pin.updateGeometryPlacements(arm.model, data, arm.collision_model, geometry_data, q)
    capsules = []
    for item, placement in zip(arm.collision_model.geometryObjects, geometry_data.oMg, strict=True):
        shape = item.geometry
        if item.parentJoint == 0:
            continue
        assert type(shape).__name__ == "Capsule", "the shipped arms use capsules for links"
        capsules.append(
            CapsuleAt(
                arm.model.frames[item.parentFrame].name,
                int(item.parentJoint),
                placement.translation.copy(),
                placement.rotation.copy(),
                float(shape.radius),
                float(shape.halfLength),
            )
        )
    return capsules


def hand_capsule(arm, q) -> CapsuleAt:
    """The capsule moved by joint 7."""
    (capsule,) = [c for c in arm_capsules(arm, q) if c.joint == 7]
    return capsule


def joint_origins(arm, q) -> np.ndarray:
    """(8, 3) origins of the universe and joints 1..7 at q [m]."""
    data = arm.model.createData()
    pin.forwardKinematics(arm.model, data, q)
    return np.array([data.oMi[j].translation for j in range(8)])


def hand_frame_pose(arm, q) -> np.ndarray:
    """4×4 pose of the descriptor's hand frame at q."""
    data = arm.model.createData()
    pin.framesForwardKinematics(arm.model, data, q)
    return data.oMf[arm.model.getFrameId(arm.descriptor.hand_frame)].homogeneous.copy()
