"""The arm's collision bodies from a (possibly whole-body) URDF.

Only two groups of links become collision bodies:
  * the arm: every link moved by the 7 arm joints (the subtree of the first one, the hand and
    its fingers included);
  * static self-obstacles: the descriptor's `collision.static_links`, by default the mount
    link (the parent link of the first arm joint) and its subtree outside the arm (torso,
    head, the other arm).
Every other link's geometry is removed from the URDF text before pinocchio reads it, so the
meshes of legs or of a mobile base are never opened. Mesh file names are resolved here
(`urdf_resolution`), so a missing mesh names its package, file and the folders searched;
with `collision.mesh: convex` (the default) each mesh is replaced by its cached convex hull
(`mesh_hulls`).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm.descriptor import ArmDescriptor
from a2ml_tamp.arm.mesh_hulls import cached_hull, convex_hull_of, hull_key, write_hull
from a2ml_tamp.arm.urdf_resolution import MeshNotFoundError, PackageResolver
from a2ml_tamp.errors import Location, RobotModelError


@dataclass
class UrdfTree:
    """The link tree of a URDF: each child link's (joint, parent link), and every link."""

    links: list[str]
    parent: dict[str, tuple[str, str]]  # child link -> (joint, parent link)
    child_of_joint: dict[str, str]

    @classmethod
    def parse(cls, root: ET.Element) -> UrdfTree:
        links = [str(link.get("name")) for link in root.findall("link")]
        parent: dict[str, tuple[str, str]] = {}
        child_of_joint: dict[str, str] = {}
        for joint in root.findall("joint"):
            parent_tag, child_tag = joint.find("parent"), joint.find("child")
            if parent_tag is None or child_tag is None:
                continue
            name = str(joint.get("name"))
            child = str(child_tag.get("link"))
            parent[child] = (name, str(parent_tag.get("link")))
            child_of_joint[name] = child
        return cls(links, parent, child_of_joint)

    def subtree(self, link: str) -> set[str]:
        """`link` and every link below it."""
        children: dict[str, list[str]] = {}
        for child, (_, parent) in self.parent.items():
            children.setdefault(parent, []).append(child)
        found, stack = set(), [link]
        while stack:
            current = stack.pop()
            if current not in found:
                found.add(current)
                stack.extend(children.get(current, ()))
        return found


@dataclass
class CollisionLinks:
    """The arm's links, the static self-obstacle links and the mount link."""

    arm: set[str]
    static: set[str]
    mount: str
    tree: UrdfTree = field(repr=False)


def choose_links(root: ET.Element, descriptor: ArmDescriptor) -> CollisionLinks:
    """Arm and static links of the descriptor (see the module docstring)."""
    tree = UrdfTree.parse(root)
    where = Location(descriptor.source, field="collision.static_links")
    first = tree.child_of_joint.get(descriptor.joints[0])
    if first is None:
        raise RobotModelError(f"joint {descriptor.joints[0]!r} is not in the URDF", where)
    mount = tree.parent[first][1]
    arm = tree.subtree(first)
    if descriptor.collision.static_links is None:
        static = tree.subtree(mount) - arm
    else:
        unknown = [n for n in descriptor.collision.static_links if n not in tree.links]
        if unknown:
            raise RobotModelError(
                f"unknown link(s) {', '.join(map(repr, unknown))}; the URDF's links: "
                + ", ".join(tree.links),
                where,
            )
        moving = [n for n in descriptor.collision.static_links if n in arm]
        if moving:
            raise RobotModelError(
                f"link(s) {', '.join(map(repr, moving))} move with the arm; static links are "
                "the arm's surroundings (torso, head, the other arm)",
                where,
            )
        static = set(descriptor.collision.static_links)
    return CollisionLinks(arm, static, mount, tree)


@dataclass
class _MeshUse:
    """A kept <mesh> element: its resolved file, scale and (convex mode) hull cache key."""

    element: ET.Element
    path: Path
    scale: np.ndarray
    key: str | None


def _scale_of(element: ET.Element) -> np.ndarray:
    text = element.get("scale")
    if not text:
        return np.ones(3)
    values = [float(v) for v in text.split()]
    return np.array(values * 3 if len(values) == 1 else values, dtype=float)


_COLLADA_UP = re.compile(rb"<up_axis>\s*([XYZ])_UP\s*</up_axis>")
# the turn taking a Y_UP Collada file's up (y) to z, +90° about x (coal reads the vertices
# as they are; X_UP files are left as they are: no shipped robot has one to check against)
_UP_TO_Z = {b"Y": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])}


def _turn_collada_up(collision: ET.Element, path: Path) -> None:
    """A Collada mesh whose <up_axis> is Y_UP (iCub's) is turned up as the format says, by
    composing the turn into the <collision>'s <origin>: coal reads the file's vertices as
    they are, which left iCub's links 90° off their joints (the head behind the neck, each
    forearm across the chest)."""
    if path.suffix.lower() != ".dae":
        return
    with path.open("rb") as handle:
        found = _COLLADA_UP.search(handle.read(65536))  # <asset> is the file's head
    if found is None or found.group(1) not in _UP_TO_Z:
        return
    origin = collision.find("origin")
    if origin is None:
        origin = ET.SubElement(collision, "origin")
    rpy = [float(v) for v in (origin.get("rpy") or "0 0 0").split()]
    turned = pin.rpy.rpyToMatrix(*rpy) @ _UP_TO_Z[found.group(1)]
    origin.set("rpy", " ".join(f"{v:.17g}" for v in pin.rpy.matrixToRpy(turned)))


def build_collision_model(
    full: pin.Model, descriptor: ArmDescriptor, warnings: list[str]
) -> pin.GeometryModel:
    """The collision GeometryModel of the full model, restricted to the arm and static links;
    meshes resolved and (convex mode) replaced by hulls. Appends notes to `warnings`."""
    where = Location(descriptor.source)
    try:
        root = ET.fromstring(descriptor.urdf_text)
    except ET.ParseError as exc:
        raise RobotModelError(f"cannot read URDF {descriptor.urdf_path}: {exc}", where) from None
    links = choose_links(root, descriptor)
    convex = descriptor.collision.mesh == "convex"
    visual_only = sorted(
        str(link.get("name"))
        for link in root.findall("link")
        if link.get("name") in links.arm
        and link.find("visual") is not None
        and link.find("collision") is None
    )
    meshes = _keep_collision_meshes(root, links.arm | links.static, descriptor, convex)
    try:
        geometry = pin.buildGeomFromUrdfString(
            full, ET.tostring(root, encoding="unicode"), pin.GeometryType.COLLISION
        )
    except (RuntimeError, ValueError) as exc:
        raise RobotModelError(f"cannot read the URDF's collision geometry: {exc}", where) from None
    if convex:
        _replace_meshes_by_hulls(geometry, meshes, warnings)
    arm_bodies = [
        item for item in geometry.geometryObjects if full.frames[item.parentFrame].name in links.arm
    ]
    if not arm_bodies:
        warnings.append(
            "no collision geometry on the arm's links: obstacles and self-collisions are "
            "not checked"
        )
    elif visual_only:
        warnings.append(
            f"arm link(s) {', '.join(visual_only)} have a visual but no collision geometry in "
            "the URDF: they are checked against neither obstacles nor the body"
        )
    return geometry


def _keep_collision_meshes(
    root: ET.Element, keep: set[str] | frozenset[str], descriptor: ArmDescriptor, convex: bool
) -> list[_MeshUse]:
    """Strip `root` (in place) to the collision elements of the `keep` links, their meshes
    resolved to files (a cached hull in convex mode); the meshes used, in order."""
    resolver = PackageResolver(descriptor.urdf_path, descriptor.package_dirs)
    meshes: list[_MeshUse] = []
    for link in root.findall("link"):
        for visual in link.findall("visual"):
            link.remove(visual)  # never read (the viewer reads the original URDF)
        if link.get("name") not in keep:
            for collision in link.findall("collision"):
                link.remove(collision)
            continue
        for collision, mesh in ((c, m) for c in link.findall("collision") for m in c.iter("mesh")):
            uri = mesh.get("filename", "")
            try:
                path = resolver.resolve(uri)
            except MeshNotFoundError as exc:
                raise MeshNotFoundError(
                    f"link {link.get('name')!r}: {exc.message}", Location(descriptor.source)
                ) from None
            _turn_collada_up(collision, path)
            scale = _scale_of(mesh)
            key = hull_key(path, scale) if convex else None
            hull = cached_hull(key) if key else None
            if hull is not None:  # the cached hull is already scaled
                mesh.set("filename", str(hull))
                mesh.attrib.pop("scale", None)
            else:
                mesh.set("filename", str(path))
            meshes.append(_MeshUse(mesh, path, scale, key))
    return meshes


def _replace_meshes_by_hulls(
    geometry: pin.GeometryModel, meshes: list[_MeshUse], warnings: list[str]
) -> None:
    by_file: dict[str, list[_MeshUse]] = {}
    for mesh_use in meshes:
        by_file.setdefault(str(mesh_use.element.get("filename")), []).append(mesh_use)
    for index in range(len(geometry.geometryObjects)):
        item = geometry.geometryObjects[index]
        if not item.meshPath or not hasattr(item.geometry, "buildConvexHull"):
            continue
        uses = by_file.get(item.meshPath, [])
        scale = np.asarray(item.meshScale, dtype=float)
        use: _MeshUse | None = next((u for u in uses if np.allclose(u.scale, scale)), None)
        if use is None and uses:
            use = uses[0]
        try:
            hull = convex_hull_of(item.geometry)
        except (RuntimeError, ValueError) as exc:  # flat or degenerate mesh
            warnings.append(f"mesh {item.meshPath}: no convex hull ({exc}); kept exact")
            continue
        if use is not None and use.key is not None and item.meshPath == str(use.path):
            write_hull(hull, use.key)  # a cache miss: the original mesh was read
        item.geometry = hull
        geometry.geometryObjects[index] = item
