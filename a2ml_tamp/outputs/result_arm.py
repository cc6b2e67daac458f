"""The arm of a plan result, rebuilt from the result alone (its URDF text, joints, frames and
hand axes), so that plots and the viewer need nothing but the JSON.

A shipped robot whose URDF is exactly the result's is taken from the registry (cached);
any other arm is built from the result's own robot section.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm, load_arm, robot_names
from a2ml_tamp.arm.collision_options import CollisionOptions
from a2ml_tamp.arm.descriptor import DEFAULT_AXIS_TOLERANCE, ArmDescriptor
from a2ml_tamp.errors import InputError, Location

_SOURCE = "<plan result>"


def arm_of_result(data: dict[str, Any]) -> Arm:
    """The Arm of plan result `data` (module docstring). Raises InputError naming the
    missing field when an unshipped robot's result lacks what an Arm needs."""
    robot = data["robot"]
    name = str(robot["name"])
    if name in robot_names():
        shipped = load_arm(name)
        if shipped.urdf_text == robot["urdf"]:
            return shipped
    for field in ("base_frame", "hand_frame", "finger_axis", "palm_axis"):
        if field not in robot:
            raise InputError(
                f"the result's robot has no {field!r}: the arm cannot be rebuilt from it "
                "(results written before format version 2 carry it only for shipped robots)",
                Location(_SOURCE, field=f"robot.{field}"),
            )
    exclude = robot.get("collision_exclude", ())
    static = robot.get("static_links")
    descriptor = ArmDescriptor(
        name=name,
        urdf_path=Path(str(robot.get("urdf_path", _SOURCE))),
        urdf_text=str(robot["urdf"]),
        base_frame=str(robot["base_frame"]),
        joints=tuple(robot["joint_names"]),
        hand_frame=str(robot["hand_frame"]),
        finger_axis=np.asarray(robot["finger_axis"], dtype=float),
        palm_axis=np.asarray(robot["palm_axis"], dtype=float),
        hand_length=robot.get("hand_length"),
        hand_depth=float(robot.get("hand_depth", 0.0)),
        home=None,
        description="",
        axis_tolerance=DEFAULT_AXIS_TOLERANCE,
        locked_joints={k: float(v) for k, v in robot.get("locked_joints", {}).items()},
        collision_exclude=tuple((str(a), str(b)) for a, b in exclude),
        source=_SOURCE,
        package_dirs=tuple(Path(str(d)) for d in robot.get("package_dirs", ())),
        collision=CollisionOptions(
            mesh=str(robot.get("collision_mesh", "convex")),
            static_links=None if static is None else tuple(str(n) for n in static),
            exclude=tuple((str(a), str(b), "excluded") for a, b in exclude),
        ),
    )
    return Arm(descriptor)
