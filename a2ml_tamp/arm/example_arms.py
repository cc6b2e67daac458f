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

import numpy as np
import pinocchio as pin

from a2ml_tamp.errors import A2mlError


@dataclass(frozen=True)
class ExampleArm:
    urdf: str  # relative to example-robot-data's robots folder
    base_frame: str
    joints: tuple[str, ...]
    hand_frame: str
    kind: str  # what the survey found: "near" or "anthropomorphic"
    up: tuple[float, float, float] | None = None  # the base frame's up, when it is not z
    finger_axis: tuple[float, float, float] = (0.0, 0.0, 1.0)  # in the hand frame
    palm_axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    hand_length: float | None = None  # [m] wrist centre to palm centre along f
    hand_depth: float = 0.03  # [m]
    radii: tuple[float, float, float] = (0.04, 0.035, 0.035)  # upper arm, forearm, hand [m]
    torso: tuple[tuple[float, float, float], tuple[float, float, float]] | None = None
    home: tuple[float, ...] | None = None  # default: the middle of the limits
    """(centre, size) of a torso block on the base frame [m], for self-collision."""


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
        "right_rubber_hand",
        "near",
        finger_axis=(1.0, 0.0, 0.0),  # along the forearm at q = 0 (elbow at 90°)
        palm_axis=(0.0, 1.0, 0.0),  # the palm faces the body
        hand_length=0.07,
        hand_depth=0.035,
        radii=(0.035, 0.03, 0.035),
        torso=((0.0, 0.0, 0.1), (0.14, 0.18, 0.3)),
    ),
    "talos_right_arm": ExampleArm(
        "talos_data/robots/talos_reduced.urdf",
        "torso_2_link",
        tuple(f"arm_right_{i}_joint" for i in range(1, 8)),
        "arm_right_7_link",
        "near",
        finger_axis=(0.0, 0.0, -1.0),  # along the forearm, out of the gripper
        palm_axis=(0.0, 1.0, 0.0),  # the palm faces the body at q = 0
        hand_length=0.15,  # the gripper's middle, 15 cm below the wrist centre
        hand_depth=0.045,
        radii=(0.05, 0.045, 0.045),
        torso=((-0.02, 0.0, 0.15), (0.25, 0.3, 0.45)),
    ),
    "panda_arm": ExampleArm(
        "panda_description/urdf/panda.urdf",
        "panda_link0",
        tuple(f"panda_joint{i}" for i in range(1, 8)),
        "panda_link7",
        "near",
        home=(0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785),  # Franka's "ready" pose (the middle
        # of the limits has axes 1 and 3 aligned: the shoulder's gimbal singularity)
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


def write_example_arm(name: str, folder: Path, *, capsules: bool = False) -> Path:
    """Write `name`'s kinematic URDF and descriptor into `folder`; the descriptor's path.

    With `capsules`, the arm gets an APPROXIMATE collision model made from its kinematics,
    as the shipped arms have: a capsule S–E on the upper arm, E–W on the forearm, one along
    f from 2 cm before to 8 cm past the palm centre on the hand, and the arm's torso block
    on the base (the robot's own meshes are not read)."""
    if name not in EXAMPLE_ARMS:
        raise A2mlError(f"unknown example arm {name!r}; known: {', '.join(EXAMPLE_ARMS)}")
    arm = EXAMPLE_ARMS[name]
    text = _GEOMETRY.sub("", (robots_folder() / arm.urdf).read_text(encoding="utf-8"))
    folder.mkdir(parents=True, exist_ok=True)
    urdf = folder / f"{name}.urdf"
    urdf.write_text(text, encoding="utf-8")
    descriptor = folder / f"{name}.yaml"
    hand_length = "" if arm.hand_length is None else f"  length: {arm.hand_length:g}\n"
    descriptor.write_text(
        f"name: {name}\n"
        f"urdf: {urdf.name}\n"
        f"base_frame: {arm.base_frame}\n"
        + (f"up: [{', '.join(f'{v:g}' for v in arm.up)}]\n" if arm.up else "")
        + f"joints: [{', '.join(arm.joints)}]\n"
        "hand:\n"
        f"  frame: {arm.hand_frame}\n"
        f"  finger_axis: [{', '.join(f'{v:g}' for v in arm.finger_axis)}]\n"
        f"  palm_axis: [{', '.join(f'{v:g}' for v in arm.palm_axis)}]\n"
        f"{hand_length}"
        f"  depth: {arm.hand_depth:g}\n"
        + (f"home: [{', '.join(f'{v:g}' for v in arm.home)}]\n" if arm.home else "")
        + f"description: {name} of example-robot-data ("
        + ("approximate capsule collision model" if capsules else "kinematics only, no collision")
        + ")\n",
        encoding="utf-8",
    )
    if capsules:
        urdf.write_text(_with_capsules(text, descriptor, arm), encoding="utf-8")
    return descriptor


def _with_capsules(text: str, descriptor: Path, example: ExampleArm) -> str:
    from a2ml_tamp.arm.descriptor import read_descriptor
    from a2ml_tamp.arm.model import Arm  # the arm of the kinematic URDF places the capsules

    arm = Arm(read_descriptor(descriptor))
    model, g = arm.model, arm.geometry
    data = model.createData()
    pin.framesForwardKinematics(model, data, np.zeros(7))
    hand = model.frames[model.getFrameId(example.hand_frame)]
    wrist_in_7 = data.oMi[7].actInv(data.oMi[4].act(g.wrist_in_link4))
    finger_in_7 = hand.placement.rotation @ np.asarray(example.finger_axis)
    elbow_in_4 = data.oMi[4].actInv(data.oMi[3].act(g.elbow_in_link3))
    near, far = arm.hand_length - 0.02, arm.hand_length + 0.08  # as the shipped hands
    segments = {
        3: (g.shoulder_in_link3, g.elbow_in_link3, example.radii[0], "upper_arm"),
        4: (elbow_in_4, g.wrist_in_link4, example.radii[1], "forearm"),
        7: (
            wrist_in_7 + near * finger_in_7,
            wrist_in_7 + far * finger_in_7,
            example.radii[2],
            "hand",
        ),
    }
    for joint, (start, end, radius, label) in segments.items():
        link = model.names[joint]
        child = re.search(rf'<joint name="{link}".*?<child link="([^"]+)"', text, re.DOTALL)
        if child is None:
            raise A2mlError(f"{example.urdf}: no child link of joint {link!r}")
        text = _add_to_link(text, child.group(1), _capsule(start, end, radius, label))
    if example.torso is not None:
        centre, size = example.torso
        box = (
            f'<collision name="torso"><origin xyz="{" ".join(f"{v:g}" for v in centre)}"/>'
            f'<geometry><box size="{" ".join(f"{v:g}" for v in size)}"/></geometry></collision>'
        )
        text = _add_to_link(text, example.base_frame, box)
    return text


def _capsule(start: np.ndarray, end: np.ndarray, radius: float, label: str) -> str:
    """A capsule (cylinder promoted by <collision_checking>) between two points of a link."""
    axis = np.asarray(end - start, dtype=float)
    length = float(np.linalg.norm(axis))
    z = np.array([0.0, 0.0, 1.0])
    rotation = pin.Quaternion.FromTwoVectors(z, axis / length).matrix()
    rpy = pin.rpy.matrixToRpy(rotation)
    centre = 0.5 * (start + end)
    return (
        f'<collision name="{label}"><origin xyz="{" ".join(f"{v:.6g}" for v in centre)}" '
        f'rpy="{" ".join(f"{v:.9g}" for v in rpy)}"/>'
        f'<geometry><cylinder radius="{radius:g}" length="{length:.6g}"/></geometry></collision>'
        f'<collision_checking><capsule name="{label}"/></collision_checking>'
    )


def _add_to_link(text: str, link: str, element: str) -> str:
    pattern = re.compile(rf'(<link name="{re.escape(link)}"\s*)(/>|>)')
    match = pattern.search(text)
    if match is None:
        raise A2mlError(f"no link {link!r} in the URDF")
    if match.group(2) == "/>":
        return text[: match.start()] + f'<link name="{link}">{element}</link>' + text[match.end() :]
    return text[: match.end()] + element + text[match.end() :]
