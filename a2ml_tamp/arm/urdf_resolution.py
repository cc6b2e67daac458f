"""Where a URDF's files are: `package://`, `file://` and relative paths, as ROS resolves them.

`package://NAME/rest` is looked up, in this order, in
  1. the descriptor's `package_dirs:` (folders, relative to the descriptor),
  2. `ROS_PACKAGE_PATH` (ROS 1: folders holding packages, or packages themselves),
  3. `AMENT_PREFIX_PATH` (ROS 2: install prefixes, packages under `PREFIX/share/NAME`),
  4. the prefixes of installed robot-description wheels (cmeel's `cmeel.prefix` in every
     site-packages folder, where example-robot-data installs `share/example-robot-data`),
  5. the URDF's own folder and its ancestors (a package checked out as a folder of files).
A folder F holds package NAME when F is named NAME, or F/NAME exists, or F/package.xml
names NAME; the first folder holding it is the package (an overlay hides what follows).
`file:///abs` is an absolute path; any other path is relative to the URDF.
A file that is found nowhere raises MeshNotFoundError naming the package, the file and every
folder searched.
"""

from __future__ import annotations

import contextlib
import os
import re
import site
import sys
import sysconfig
from collections.abc import Iterable, Sequence
from pathlib import Path

from a2ml_tamp.errors import RobotModelError

_PACKAGE_NAME = re.compile(r"<name>\s*([^<\s]+)\s*</name>")


class MeshNotFoundError(RobotModelError):
    """A file a URDF names (a mesh, or the URDF itself) is not where it should be."""


def installed_prefixes() -> list[Path]:
    """Install prefixes of robot-description wheels: every `cmeel.prefix` of site-packages."""
    folders: list[str] = []
    for key in ("purelib", "platlib"):
        path = sysconfig.get_paths().get(key)
        if path:
            folders.append(path)
    with contextlib.suppress(AttributeError):  # virtualenvs without site.getsitepackages
        folders.extend(site.getsitepackages())
    folders.extend(p for p in sys.path if p.endswith("site-packages"))
    prefixes: list[Path] = []
    for folder in dict.fromkeys(folders):
        prefix = Path(folder) / "cmeel.prefix"
        if prefix.is_dir() and prefix not in prefixes:
            prefixes.append(prefix)
    return prefixes


def _split_path_variable(name: str) -> list[Path]:
    return [Path(p) for p in os.environ.get(name, "").split(os.pathsep) if p]


class PackageResolver:
    """Resolves the file names of one URDF (see the module docstring for the search order)."""

    def __init__(self, urdf_path: Path, package_dirs: Sequence[Path] = ()) -> None:
        self.urdf_path = urdf_path
        self.package_dirs = tuple(package_dirs)

    def search_folders(self) -> list[tuple[str, Path]]:
        """(origin, folder) in search order; a folder may hold packages or be one."""
        folders: list[tuple[str, Path]] = [("package_dirs", p) for p in self.package_dirs]
        folders += [("ROS_PACKAGE_PATH", p) for p in _split_path_variable("ROS_PACKAGE_PATH")]
        folders += [
            ("AMENT_PREFIX_PATH", p / "share") for p in _split_path_variable("AMENT_PREFIX_PATH")
        ]
        folders += [("installed", p / "share") for p in installed_prefixes()]
        folders += [("URDF folder", p) for p in (self.urdf_path.parent, *self.urdf_path.parents)]
        return folders

    def package_root(self, name: str) -> Path | None:
        """The folder of package `name`, or None."""
        for _, folder in self.search_folders():
            root = _package_in(folder, name)
            if root is not None:
                return root
        return None

    def resolve(self, uri: str, what: str = "mesh") -> Path:
        """The absolute path of a URDF file name (`package://`, `file://` or relative)."""
        if uri.startswith("package://"):
            rest = uri[len("package://") :]
            name, _, relative = rest.partition("/")
            searched: list[str] = []
            for origin, folder in self.search_folders():
                root = _package_in(folder, name)
                if root is not None:  # the first folder holding the package is the package
                    candidate = root / relative
                    if candidate.is_file():
                        return candidate.resolve()
                    searched.append(f"{root} ({origin}: the package, without the file)")
                    break
                searched.append(f"{folder} ({origin})")
            raise MeshNotFoundError(
                f"{what} {uri!r} not found: package {name!r}, file {relative!r}; searched "
                + "; ".join(dict.fromkeys(searched))
                + ". Add the package's parent folder to the descriptor's package_dirs, "
                "ROS_PACKAGE_PATH or AMENT_PREFIX_PATH"
            )
        if uri.startswith("file://"):
            path = Path(uri[len("file://") :])
        else:
            path = Path(uri)
            if not path.is_absolute():
                path = self.urdf_path.parent / path
        if not path.is_file():
            raise MeshNotFoundError(f"{what} {uri!r} not found: no file {str(path)!r}")
        return path.resolve()


def _package_in(folder: Path, name: str) -> Path | None:
    """The package `name` in (or as) `folder`, or None."""
    if not folder.is_dir():
        return None
    if (folder / name).is_dir():
        return folder / name
    if folder.name == name:
        return folder
    manifest = folder / "package.xml"
    if manifest.is_file():
        match = _PACKAGE_NAME.search(manifest.read_text(encoding="utf-8", errors="replace"))
        if match and match.group(1) == name:
            return folder
    return None


def resolve_urdf_path(
    reference: str, descriptor_folder: Path, package_dirs: Iterable[Path] = (), what: str = "URDF"
) -> Path:
    """The URDF a descriptor's `urdf:` names: `package://`, `file://`, or a path relative to
    the descriptor's folder."""
    resolver = PackageResolver(descriptor_folder / "descriptor", tuple(package_dirs))
    return resolver.resolve(reference, what)
