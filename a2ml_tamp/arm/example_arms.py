"""The 7-joint arms of example-robot-data (the `robots` extra) as kinematic descriptors.

`write_example_arm(name, folder)` writes a copy of the robot's whole-body URDF without its
visual and collision elements (so no mesh is read) and a descriptor that names the arm's 7
joints, its base and hand frames and locks every other joint at 0. These are the arms the
kinematics is tested and benchmarked on: near-anthropomorphic (G1, TALOS, Panda: axes that
miss by millimetres to centimetres) and anthropomorphic with rounded URDF numbers (iCub,
Romeo). Collision geometry of whole-body robots is not handled here.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from a2ml_tamp.errors import A2mlError


@dataclass(frozen=True)
class ExampleArm:
    urdf: str  # relative to example-robot-data's robots folder
    base_frame: str
    joints: tuple[str, ...]
    hand_frame: str
    kind: str  # what the survey found: "near" or "anthropomorphic"
    up: tuple[float, float, float] | None = None  # the base frame's up, when it is not z


EXAMPLE_ARMS: dict[str, ExampleArm] = {
    "g1_right_arm": ExampleArm(
        "g1_description/urdf/g1_29dof_rev_1_0.urdf",
        "torso_link",
        tuple(
            f"right_{j}_joint"
            for j in (
                "shoulder_pitch",
                "shoulder_roll",
                "shoulder_yaw",
                "elbow",
                "wrist_roll",
                "wrist_pitch",
                "wrist_yaw",
            )
        ),
        "right_wrist_yaw_link",
        "near",
    ),
    "talos_right_arm": ExampleArm(
        "talos_data/robots/talos_reduced.urdf",
        "torso_2_link",
        tuple(f"arm_right_{i}_joint" for i in range(1, 8)),
        "arm_right_7_link",
        "near",
    ),
    "panda_arm": ExampleArm(
        "panda_description/urdf/panda.urdf",
        "panda_link0",
        tuple(f"panda_joint{i}" for i in range(1, 8)),
        "panda_link7",
        "near",
    ),
    "icub_right_arm": ExampleArm(
        "icub_description/robots/icub.urdf",
        "chest",
        (
            "r_shoulder_pitch",
            "r_shoulder_roll",
            "r_shoulder_yaw",
            "r_elbow",
            "r_wrist_prosup",
            "r_wrist_pitch",
            "r_wrist_yaw",
        ),
        "r_hand",
        "anthropomorphic",
        up=(0.0, 1.0, 0.0),  # iCub's chest frame is y-up
    ),
    "romeo_right_arm": ExampleArm(
        "romeo_description/urdf/romeo.urdf",
        "torso",
        (
            "RShoulderPitch",
            "RShoulderYaw",
            "RElbowRoll",
            "RElbowYaw",
            "RWristRoll",
            "RWristYaw",
            "RWristPitch",
        ),
        "r_wrist",
        "anthropomorphic",
    ),
}

_GEOMETRY = re.compile(r"<(visual|collision)\b.*?</\1>", re.DOTALL)


def robots_folder() -> Path:
    """example-robot-data's robots folder (its cmeel prefix), or A2mlError if not installed."""
    try:
        files = metadata.files("example-robot-data") or []
    except metadata.PackageNotFoundError:
        files = []
    for item in files:
        if item.name == "package.xml" and "example-robot-data" in item.parts:
            robots = Path(str(item.locate())).parent / "robots"
            if robots.is_dir():
                return robots
    raise A2mlError("example-robot-data is not installed: pip install 'a2ml-tamp[robots]'")


def write_example_arm(name: str, folder: Path) -> Path:
    """Write `name`'s kinematic URDF and descriptor into `folder`; the descriptor's path."""
    if name not in EXAMPLE_ARMS:
        raise A2mlError(f"unknown example arm {name!r}; known: {', '.join(EXAMPLE_ARMS)}")
    arm = EXAMPLE_ARMS[name]
    text = (robots_folder() / arm.urdf).read_text(encoding="utf-8")
    folder.mkdir(parents=True, exist_ok=True)
    urdf = folder / f"{name}.urdf"
    urdf.write_text(_GEOMETRY.sub("", text), encoding="utf-8")
    descriptor = folder / f"{name}.yaml"
    descriptor.write_text(
        f"name: {name}\n"
        f"urdf: {urdf.name}\n"
        f"base_frame: {arm.base_frame}\n"
        + (f"up: [{', '.join(f'{v:g}' for v in arm.up)}]\n" if arm.up else "")
        + f"joints: [{', '.join(arm.joints)}]\n"
        "hand:\n"
        f"  frame: {arm.hand_frame}\n"
        "  finger_axis: [0, 0, 1]\n"
        "  palm_axis: [1, 0, 0]\n"
        f"description: {name} of example-robot-data (kinematics only, no collision geometry)\n",
        encoding="utf-8",
    )
    return descriptor
