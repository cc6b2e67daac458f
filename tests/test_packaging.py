"""Every package of the source tree is installed: a non-editable install (the Dockerfile's
`pip install .`) takes exactly pyproject's `[tool.setuptools] packages`."""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_every_source_package_is_listed_in_pyproject() -> None:
    settings = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    listed = set(settings["packages"])
    directories = {name: ROOT / folder for name, folder in settings["package-dir"].items()}
    directories.setdefault("a2ml_tamp", ROOT / "a2ml_tamp")
    found = set()
    for name, folder in directories.items():
        for init in folder.rglob("__init__.py"):
            relative = init.parent.relative_to(folder).parts
            found.add(".".join((name, *relative)))
    assert found - listed == set(), "packages missing from pyproject"
    assert all((directories.get(n) or ROOT / n.replace(".", "/")).is_dir() for n in listed)
