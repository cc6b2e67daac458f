"""Write constraints.txt: the exact versions, in this virtualenv, of what the image installs
(a2ml-tamp's runtime dependencies with the `cluster` extra, and theirs), so that an image
built later installs the same. Run it from the working venv after an upgrade:

    .venv/bin/python docker/freeze_constraints.py > constraints.txt
"""

from __future__ import annotations

import re
from importlib import metadata
from typing import Any

from packaging.markers import default_environment
from packaging.requirements import Requirement

ROOT = "a2ml-tamp"
EXTRAS = {"cluster"}


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _environment(extra: str) -> Any:
    """The marker environment of this interpreter, with `extra` (packaging's own)."""
    return {**default_environment(), "extra": extra}


def closure() -> dict[str, str]:
    """name -> installed version of every runtime dependency, transitively."""
    found: dict[str, str] = {}
    todo: list[tuple[str, set[str]]] = [(ROOT, EXTRAS)]
    while todo:
        name, extras = todo.pop()
        distribution = metadata.distribution(name)
        for text in distribution.requires or ():
            requirement = Requirement(text)
            wanted = any(
                requirement.marker is None or requirement.marker.evaluate(_environment(extra))
                for extra in (extras or {""})
            )
            if not wanted or canonical(requirement.name) == canonical(ROOT):
                continue  # another extra's, or the package's own extras (named in EXTRAS)
            key = canonical(requirement.name)
            try:
                version = metadata.version(requirement.name)
            except metadata.PackageNotFoundError:
                continue  # a dependency for another platform
            if key not in found:
                found[key] = version
                todo.append((requirement.name, set(requirement.extras)))
    return found


def main() -> None:
    print("# The image's dependencies, pinned (docker/freeze_constraints.py; Dockerfile).")
    for name, version in sorted(closure().items()):
        print(f"{name}=={version}")


if __name__ == "__main__":
    main()
