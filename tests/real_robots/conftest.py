"""The real robots of the robots extra, as a user has them (example-robot-data's URDFs,
meshes and SRDFs), and perturbed copies of their files made by the tests themselves."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from a2ml_tamp.arm.urdf_resolution import PackageResolver

ERD = "package://example-robot-data/robots"


def erd_root() -> Path:
    """The installed example-robot-data package folder."""
    root = PackageResolver(Path.cwd() / "x").package_root("example-robot-data")
    assert root is not None, "example-robot-data is in the dev extra"
    return root


@pytest.fixture(autouse=True)
def hull_cache(tmp_path_factory, monkeypatch):
    """Each test session's own hull cache (tests never write to the user's)."""
    monkeypatch.setenv("A2ML_TAMP_CACHE_DIR", str(tmp_path_factory.getbasetemp() / "cache"))


def copy_package(tmp_path: Path, robot: str) -> Path:
    """A copy of example-robot-data's `robot` folder under tmp/example-robot-data/robots."""
    target = tmp_path / "example-robot-data" / "robots" / robot
    shutil.copytree(erd_root() / "robots" / robot, target)
    return target
