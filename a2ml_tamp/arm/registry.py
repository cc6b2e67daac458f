"""Shipped arms by name, and any user's arm by descriptor path."""

from __future__ import annotations

import os
import re
from functools import lru_cache
from pathlib import Path

from a2ml_tamp.arm.descriptor import read_descriptor
from a2ml_tamp.arm.model import Arm
from a2ml_tamp.arm.urdf_resolution import MeshNotFoundError, PackageResolver
from a2ml_tamp.errors import UnknownNameError
from a2ml_tamp.resources import shipped_dir

DESCRIPTOR_NAME = "arm.yaml"


ROBOTS_DIR_VARIABLE = "A2ML_TAMP_ROBOTS_DIR"
"""Folders (os.pathsep-separated) of an operator's robots, one sub-folder with an arm.yaml
per robot, named like the folder; `a2ml-tamp serve --robots DIR` sets it. A shipped
robot's name wins over an operator's robot of the same name."""


def _robot_folders() -> dict[str, Path]:
    """Robot name -> its descriptor file: the shipped robots whose URDF is installed, then
    the operator's (`A2ML_TAMP_ROBOTS_DIR`)."""
    roots = [shipped_dir("robots")]
    roots += [Path(p) for p in os.environ.get(ROBOTS_DIR_VARIABLE, "").split(os.pathsep) if p]
    found: dict[str, Path] = {}
    for root in roots:
        for path in sorted(root.glob(f"*/{DESCRIPTOR_NAME}")):
            name = path.parent.name
            if name not in found and _urdf_available(str(path)):
                found[name] = path
    return found


def robot_names() -> list[str]:
    """Names of the robots one can load by name: the shipped ones (folders of robots/
    holding an arm.yaml) whose URDF is installed — those of example-robot-data need
    `pip install a2ml-tamp[robots]` — and the operator's (`A2ML_TAMP_ROBOTS_DIR`)."""
    return sorted(_robot_folders())


_PACKAGE_URDF = re.compile(r"^urdf:\s*(package://\S+)", re.MULTILINE)


@lru_cache(maxsize=64)
def _urdf_available(path: str) -> bool:
    """Whether a descriptor's `package://` URDF resolves (other URDFs ship beside it)."""
    match = _PACKAGE_URDF.search(Path(path).read_text(encoding="utf-8"))
    if match is None:
        return True
    try:
        PackageResolver(Path(path)).resolve(match.group(1), "URDF")
    except MeshNotFoundError:
        return False
    return True


def descriptor_path(name_or_path: str | Path) -> Path:
    """The descriptor file of a shipped robot's name, a descriptor file, or a folder with one."""
    text = str(name_or_path)
    named = _robot_folders().get(text)
    if named is not None:
        return named
    path = Path(text)
    if path.is_dir() and (path / DESCRIPTOR_NAME).is_file():
        return path / DESCRIPTOR_NAME
    if path.is_file():
        return path
    raise UnknownNameError("robot", text, robot_names())


@lru_cache(maxsize=16)
def _load(path: str, stamp: float) -> Arm:
    return Arm(read_descriptor(path))


def load_arm(name_or_path: str | Path) -> Arm:
    """A shipped robot by name (see `robot_names()`), or a user's descriptor file / folder.

    Arms are cached per descriptor file (and its modification time); an Arm holds
    pinocchio buffers, so use one per thread.
    """
    path = descriptor_path(name_or_path).resolve()
    return _load(str(path), path.stat().st_mtime)
