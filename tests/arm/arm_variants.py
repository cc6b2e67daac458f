"""Arms beyond the hand-written ones, for the kinematics tests: the arms whose URDF ships
beside their descriptor, perturbed as real URDFs are, and the shipped robots of the robots
extra (example-robot-data's URDFs and meshes: G1, TALOS, Panda with axes that miss; iCub,
Romeo, the human model and simple_humanoid with rounded URDF numbers)."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np

from a2ml_tamp import robot_names
from a2ml_tamp.arm.registry import descriptor_path
from a2ml_tamp.resources import shipped_dir

_JOINT = re.compile(r"(<joint\b.*?</joint>)", re.DOTALL)
_ORIGIN = re.compile(r"<origin\s+([^>]*?)/>")
_ATTRIBUTE = re.compile(r'(xyz|rpy)="([^"]*)"')


def perturb_urdf(text: str, seed: int = 0) -> str:
    """Every joint origin as a hand-written URDF has it: rpy rounded to 5 significant digits
    after an error of the size of that rounding (±5e-6 rad, as 1.5708 for π/2), xyz moved by
    up to 1e-5 m per coordinate."""
    rng = np.random.default_rng(seed)

    def origin(match: re.Match[str]) -> str:
        attributes = dict(_ATTRIBUTE.findall(match.group(1)))
        xyz = np.array([float(v) for v in attributes.get("xyz", "0 0 0").split()])
        rpy = np.array([float(v) for v in attributes.get("rpy", "0 0 0").split()])
        xyz = xyz + rng.uniform(-1e-5, 1e-5, 3)
        rpy = rpy + rng.uniform(-5e-6, 5e-6, 3)
        return (
            f'<origin xyz="{" ".join(f"{v:.9g}" for v in xyz)}" '
            f'rpy="{" ".join(f"{v:.5g}" for v in rpy)}"/>'
        )

    return _JOINT.sub(lambda joint: _ORIGIN.sub(origin, joint.group(1)), text)


def perturbed_copy(name: str, folder: Path, seed: int = 0) -> Path:
    """A shipped arm's folder copied into `folder` with its URDF perturbed."""
    target = folder / name
    shutil.copytree(shipped_dir("robots") / name, target)
    for urdf in target.glob("*.urdf"):
        edited = perturb_urdf(urdf.read_text(), seed)
        assert edited != urdf.read_text()
        urdf.write_text(edited)
    return target


def hand_written_arms() -> tuple[str, ...]:
    """The shipped robots whose URDF ships beside their descriptor (written for a2ml-tamp)."""
    return tuple(n for n in robot_names() if any(descriptor_path(n).parent.glob("*.urdf")))


def real_robots() -> tuple[str, ...]:
    """The shipped robots of the robots extra (their URDF is example-robot-data's)."""
    written = set(hand_written_arms())
    return tuple(n for n in robot_names() if n not in written)
