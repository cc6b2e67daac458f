"""The scene: fixed obstacles, movable objects and named hand poses, with its file format.

Everything is expressed in the arm's base frame (z up, metres, radians). A scene file is
YAML or JSON:

    robot: coman_right_arm          # optional default robot name
    initial_q: [7 numbers]          # optional start configuration [rad]
    obstacles:                      # fixed bodies
      - name: table
        shape: box                  # box | cylinder | sphere | capsule
        size: [0.6, 1.0, 0.04]      # box: full extents [m]; cylinder/capsule: radius, length;
                                    # sphere: radius
        pose: {xyz: [0.45, 0.0, -0.35], rpy: [0, 0, 0]}   # or quat_xyzw: [x, y, z, w]
    objects:                        # movable bodies (pushed boxes, a held item); same fields
      - {name: box_a, shape: box, size: [0.06, 0.06, 0.08], pose: {xyz: [0.35, 0.05, -0.29]}}
    named_poses:                    # hand poses referred to by name (grounding)
      above_table: {position: [0.3, -0.1, 0.0], f: [1, 0, 0], p: [0, 1, 0]}  # or rpy / quat_xyzw

A pose defaults to the identity; a quaternion within 1e-6 of unit norm is normalised. Every
bad field is refused with its file, line, column and field path (`obstacles[2].size`).
Body and pose names share one namespace and match [A-Za-z_][A-Za-z0-9_-]*.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from a2ml_tamp.config_file import (
    ConfigDocument,
    FieldPath,
    FieldReader,
    field_name,
    from_data,
    load_config_file,
    parse_config_text,
)
from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError
from a2ml_tamp.scene.pose import UNIT_TOLERANCE, Pose, Vector3, unit_quaternion
from a2ml_tamp.scene.shapes import SHAPE_FIELDS, SHAPES, Box, Shape

NAME_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_\-]*\Z")
"""What a body or named-pose name looks like (it is used in PDDL and in A²ML expressions)."""


def _check_name(name: Any, what: str) -> str:
    if not isinstance(name, str) or not NAME_PATTERN.match(name):
        raise InputError(
            f"{what} name must match [A-Za-z_][A-Za-z0-9_-]* (letters, digits, _ and -), "
            f"got {name!r}"
        )
    return name


@dataclass(frozen=True)
class _Body:
    """A named rigid body: its `shape` and the `pose` of the shape's frame in the base frame."""

    name: str
    shape: Shape
    pose: Pose = field(default_factory=Pose.identity)
    kind: ClassVar[str] = "body"

    def __post_init__(self) -> None:
        _check_name(self.name, f"an {self.kind}")
        if not isinstance(self.shape, Shape):
            raise InputError(f"{self.kind} {self.name!r}: shape must be a Box, Cylinder, ...")
        if not isinstance(self.pose, Pose):
            raise InputError(f"{self.kind} {self.name!r}: pose must be a Pose")

    def to_data(self) -> dict[str, Any]:
        """{"name", "shape", <size fields>, "pose": {"xyz", "quat_xyzw"}} (plan-result form)."""
        return {
            "name": self.name,
            "shape": self.shape.kind,
            **self.shape.dimensions(),
            "pose": self.pose.to_data(),
        }


@dataclass(frozen=True)
class Obstacle(_Body):
    """A fixed body of the scene."""

    kind: ClassVar[str] = "obstacle"


@dataclass(frozen=True)
class SceneObject(_Body):
    """A movable body: the plan may push it or carry it (its pose is TAMP world state)."""

    kind: ClassVar[str] = "object"


def _unit_axis(value: Any, what: str) -> Vector3:
    array = np.asarray(value, dtype=float)
    if array.shape != (3,) or not np.all(np.isfinite(array)):
        raise InputError(f"{what} must be 3 finite numbers, got {value!r}")
    norm = float(np.linalg.norm(array))
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise InputError(f"{what} must be a unit vector (within {UNIT_TOLERANCE}), norm {norm:.9g}")
    return (float(array[0]), float(array[1]), float(array[2]))


@dataclass(frozen=True)
class NamedPose:
    """A hand pose referred to by name: `position` [m] in the base frame and the hand axes
    f (finger direction) and p (outward palm normal), unit and perpendicular, in the base
    frame, so that O_w = [f, p, f×p] (sec. 4.2). Which hand point `position` designates (the
    wrist centre or the hand frame) is the grounding's choice; P_w = position − S."""

    name: str
    position: Vector3
    f: Vector3 = (1.0, 0.0, 0.0)
    p: Vector3 = (0.0, 1.0, 0.0)

    def __post_init__(self) -> None:
        _check_name(self.name, "a named pose")
        position = np.asarray(self.position, dtype=float)
        if position.shape != (3,) or not np.all(np.isfinite(position)):
            raise InputError(f"named pose {self.name!r}: position must be 3 finite numbers")
        object.__setattr__(self, "position", tuple(float(v) for v in position))
        f = _unit_axis(self.f, f"named pose {self.name!r}: f")
        p = _unit_axis(self.p, f"named pose {self.name!r}: p")
        dot = f[0] * p[0] + f[1] * p[1] + f[2] * p[2]
        if abs(dot) > UNIT_TOLERANCE:
            raise InputError(
                f"named pose {self.name!r}: f and p must be perpendicular (dot {dot:.3g})"
            )
        object.__setattr__(self, "f", f)
        object.__setattr__(self, "p", p)

    @classmethod
    def from_rotation(cls, name: str, position: Any, rotation: Any) -> NamedPose:
        """From a rotation O_w whose columns are f, p, f×p."""
        r = Pose.from_rotation(position, rotation).rotation
        return cls(name, position, tuple(r[:, 0].tolist()), tuple(r[:, 1].tolist()))

    @property
    def rotation(self) -> np.ndarray:
        """O_w = [f, p, f×p] (columns), exactly orthonormal (Gram-Schmidt from f)."""
        f = np.array(self.f) / math.sqrt(sum(v * v for v in self.f))
        p = np.array(self.p) - float(f @ np.array(self.p)) * f
        p /= float(np.linalg.norm(p))
        third = np.array(
            [f[1] * p[2] - f[2] * p[1], f[2] * p[0] - f[0] * p[2], f[0] * p[1] - f[1] * p[0]]
        )
        return np.column_stack([f, p, third])

    @property
    def pose(self) -> Pose:
        """The same pose as a Pose (position, rotation O_w)."""
        return Pose.from_rotation(self.position, self.rotation)

    def to_data(self) -> dict[str, Any]:
        return {"position": list(self.position), "f": list(self.f), "p": list(self.p)}


@dataclass(frozen=True)
class Scene:
    """Obstacles, objects and named poses in the base frame; an optional robot name and start
    configuration. Immutable: the world state of a plan is a sequence of Scenes
    (`with_object_pose`)."""

    obstacles: tuple[Obstacle, ...] = ()
    objects: tuple[SceneObject, ...] = ()
    named_poses: tuple[NamedPose, ...] = ()
    robot: str | None = None
    initial_q: tuple[float, ...] | None = None
    source: str = field(default="<data>", compare=False)
    held: tuple[str, ...] = ()
    frame: str = "base"
    initial_q_by_robot: tuple[tuple[str, tuple[float, ...]], ...] = ()
    scale_by_robot: tuple[tuple[str, float], ...] = ()
    offset_by_robot: tuple[tuple[str, Vector3], ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        object.__setattr__(self, "objects", tuple(self.objects))
        object.__setattr__(self, "named_poses", tuple(self.named_poses))
        for what, items, cls in (
            ("obstacles", self.obstacles, Obstacle),
            ("objects", self.objects, SceneObject),
            ("named_poses", self.named_poses, NamedPose),
        ):
            for item in items:
                if type(item) is not cls:
                    raise InputError(f"scene {what} must be {cls.__name__}s, got {item!r}")
        seen: set[str] = set()
        for name in self.names:
            if name in seen:
                raise InputError(f"duplicate name {name!r} in the scene")
            seen.add(name)
        if self.robot is not None and (not isinstance(self.robot, str) or not self.robot):
            raise InputError(f"scene robot must be a non-empty name, got {self.robot!r}")
        if self.initial_q is not None:
            q = np.asarray(self.initial_q, dtype=float)
            if q.shape != (7,) or not np.all(np.isfinite(q)):
                raise InputError(f"initial_q must be 7 finite joint values [rad], got {q!r}")
            object.__setattr__(self, "initial_q", tuple(float(v) for v in q))
        object.__setattr__(self, "held", tuple(self.held))
        objects = {o.name for o in self.objects}
        for name in self.held:
            if name not in objects:
                raise UnknownNameError("held object", name, sorted(objects))
        if self.frame not in FRAMES:
            raise InputError(f"scene frame must be one of {', '.join(FRAMES)}, got {self.frame!r}")
        object.__setattr__(
            self,
            "initial_q_by_robot",
            tuple((str(r), tuple(float(v) for v in q)) for r, q in self.initial_q_by_robot),
        )
        scales = tuple((str(r), float(k)) for r, k in self.scale_by_robot)
        for robot_name, factor in scales:
            if not (math.isfinite(factor) and factor > 0.0):
                raise InputError(f"the scale for {robot_name} must be positive, got {factor!r}")
        if scales and self.frame != "shoulder":
            raise InputError("a per-robot scale needs frame: shoulder (it scales about S)")
        object.__setattr__(self, "scale_by_robot", scales)
        offsets = []
        for robot_name, value in self.offset_by_robot:
            shift = np.asarray(value, dtype=float)
            if shift.shape != (3,) or not np.all(np.isfinite(shift)):
                raise InputError(
                    f"the offset for {robot_name} must be 3 finite numbers [m], got {value!r}"
                )
            offsets.append((str(robot_name), (float(shift[0]), float(shift[1]), float(shift[2]))))
        if offsets and self.frame != "shoulder":
            raise InputError(
                "a per-robot offset needs frame: shoulder (it moves the layout from S)"
            )
        object.__setattr__(self, "offset_by_robot", tuple(offsets))

    @property
    def names(self) -> tuple[str, ...]:
        """Every name of the scene: obstacles, objects, then named poses."""
        return (
            tuple(o.name for o in self.obstacles)
            + tuple(o.name for o in self.objects)
            + tuple(p.name for p in self.named_poses)
        )

    @property
    def bodies(self) -> tuple[Obstacle | SceneObject, ...]:
        """Obstacles, then objects."""
        return self.obstacles + self.objects

    def body(self, name: str) -> Obstacle | SceneObject:
        for body in self.bodies:
            if body.name == name:
                return body
        raise UnknownNameError("scene body", name, [b.name for b in self.bodies])

    def object(self, name: str) -> SceneObject:
        for item in self.objects:
            if item.name == name:
                return item
        raise UnknownNameError("scene object", name, [o.name for o in self.objects])

    def named_pose(self, name: str) -> NamedPose:
        for item in self.named_poses:
            if item.name == name:
                return item
        raise UnknownNameError("named pose", name, [p.name for p in self.named_poses])

    def start_configuration(self, robot: str) -> tuple[float, ...] | None:
        """The start configuration given for `robot` (a per-robot one first), or None."""
        for name, q in self.initial_q_by_robot:
            if name == robot:
                return q
        return self.initial_q

    def scale_for(self, robot: str | None) -> float:
        for name, factor in self.scale_by_robot:
            if name == robot:
                return factor
        return 1.0

    def offset_for(self, robot: str | None) -> Vector3:
        """The layout's placement [dx, dy, dz] for `robot` (base-frame axes, metres; default
        none): added to every position after the scale."""
        for name, shift in self.offset_by_robot:
            if name == robot:
                return shift
        return (0.0, 0.0, 0.0)

    def in_base_frame(self, shoulder_centre: np.ndarray, robot: str | None = None) -> Scene:
        """The scene with positions in the arm's base frame. A scene written with
        `frame: shoulder` has its positions relative to the arm's shoulder centre S (axes
        of the base frame), so one file places a table in front of any arm's shoulder;
        its `scale` for `robot` (default 1) scales the whole layout about S — positions,
        shapes and named poses — to fit a bigger or smaller arm, and its `offset` for
        `robot` (default none) then moves every obstacle, object and named pose by
        [dx, dy, dz] from S, to place the layout where that arm works (a cobot's workspace
        is around and above its shoulder, a humanoid's below it). (A held object's pose is
        its placement in the hand frame: scaled, not moved.)"""
        if self.frame == "base":
            return self
        offset = np.asarray(shoulder_centre, dtype=float) + np.asarray(self.offset_for(robot))
        k = self.scale_for(robot)

        def moved(pose: Pose) -> Pose:
            return Pose(tuple((k * np.asarray(pose.position) + offset).tolist()), pose.quat_xyzw)

        def scaled(pose: Pose) -> Pose:
            return Pose(tuple((k * np.asarray(pose.position)).tolist()), pose.quat_xyzw)

        def shape(item: Any) -> Any:
            return item if k == 1.0 else replace(item, shape=item.shape.scaled(k))

        return replace(
            self,
            obstacles=tuple(replace(shape(o), pose=moved(o.pose)) for o in self.obstacles),
            objects=tuple(
                replace(shape(o), pose=scaled(o.pose) if o.name in self.held else moved(o.pose))
                for o in self.objects
            ),
            named_poses=tuple(
                replace(p, position=tuple((k * np.asarray(p.position) + offset).tolist()))
                for p in self.named_poses
            ),
            frame="base",
            scale_by_robot=(),
            offset_by_robot=(),
        )

    def without_object(self, name: str) -> Scene:
        """A new Scene without object `name` (e.g. dropped into a bin)."""
        self.object(name)
        return replace(
            self,
            objects=tuple(o for o in self.objects if o.name != name),
            held=tuple(h for h in self.held if h != name),
        )

    def with_held(self, held: tuple[str, ...]) -> Scene:
        return replace(self, held=tuple(held))

    def with_object_pose(self, name: str, pose: Pose) -> Scene:
        """A new Scene in which object `name` is at `pose` (obstacles cannot move)."""
        if not isinstance(pose, Pose):
            raise A2mlError(f"with_object_pose needs a Pose, got {type(pose).__name__}")
        if any(o.name == name for o in self.obstacles):
            raise A2mlError(f"{name!r} is an obstacle (fixed); only objects move")
        target = self.object(name)
        objects = tuple(replace(o, pose=pose) if o is target else o for o in self.objects)
        return replace(self, objects=objects)

    def to_data(self) -> dict[str, Any]:
        """The scene as plain data, in the file format (`scene_from_data` reads it back)."""
        data: dict[str, Any] = {}
        if self.robot is not None:
            data["robot"] = self.robot
        if self.initial_q is not None:
            data["initial_q"] = list(self.initial_q)
        if self.initial_q_by_robot:
            data["initial_q"] = {r: list(q) for r, q in self.initial_q_by_robot}
        if self.frame != "base":
            data["frame"] = self.frame
        if self.scale_by_robot:
            data["scale"] = dict(self.scale_by_robot)
        if self.offset_by_robot:
            data["offset"] = {r: list(shift) for r, shift in self.offset_by_robot}
        data["obstacles"] = [o.to_data() for o in self.obstacles]
        data["objects"] = [o.to_data() for o in self.objects]
        if self.held:
            data["held"] = list(self.held)
        data["named_poses"] = {p.name: p.to_data() for p in self.named_poses}
        return data


# ---------------------------------------------------------------------- reading
_SCENE_FIELDS = frozenset(
    {
        "robot",
        "initial_q",
        "obstacles",
        "objects",
        "named_poses",
        "held",
        "frame",
        "scale",
        "offset",
    }
)
FRAMES = ("base", "shoulder")
_BODY_FIELDS = frozenset({"name", "shape", "pose"})
_POSE_FIELDS = frozenset({"xyz", "rpy", "quat_xyzw"})
_NAMED_POSE_FIELDS = frozenset({"position", "f", "p", "rpy", "quat_xyzw"})


def load_scene(path: str | Path) -> Scene:
    """Read and validate a scene file (YAML or JSON); errors give file, line, column, field."""
    return scene_from_document(load_config_file(path))


def scene_from_text(text: str, source: str = "<text>") -> Scene:
    """Parse and validate scene text (YAML or JSON)."""
    return scene_from_document(parse_config_text(text, source))


def scene_from_data(data: Any, source: str = "<data>") -> Scene:
    """Validate already-parsed data (e.g. an HTTP body); errors name the field path."""
    return scene_from_document(from_data(data, source))


def scene_from_document(document: ConfigDocument) -> Scene:
    """Validate a parsed document into a Scene."""
    fields = FieldReader(document)
    fields.reject_unknown(_SCENE_FIELDS)
    robot = fields.string("robot") if fields.has("robot") else None
    initial_q = None
    by_robot: list[tuple[str, tuple[float, ...]]] = []
    if isinstance(fields.get("initial_q"), dict):
        per_robot = fields.child("initial_q")
        for name in list(per_robot.keys()):
            by_robot.append((name, tuple(per_robot.vector(name, 7).tolist())))
    elif fields.has("initial_q"):
        initial_q = tuple(fields.vector("initial_q", 7).tolist())
    frame = fields.string("frame", "base")
    if frame not in FRAMES:
        raise fields.error("frame", f"must be one of {', '.join(FRAMES)}, got {frame!r}")
    scales = _read_scales(fields, frame)
    offsets = _read_offsets(fields, frame)
    seen: dict[str, FieldPath] = {}
    obstacles = tuple(
        Obstacle(name, shape, pose)
        for name, shape, pose in _read_bodies(document, fields, "obstacles", seen)
    )
    objects = tuple(
        SceneObject(name, shape, pose)
        for name, shape, pose in _read_bodies(document, fields, "objects", seen)
    )
    named_poses = _read_named_poses(document, fields, seen)
    held: tuple[str, ...] = ()
    if fields.has("held"):
        held = tuple(fields.string_list("held"))
        names = {o.name for o in objects}
        for index, name in enumerate(held):
            if name not in names:
                raise document.error(
                    ("held", index),
                    f"{name!r} is not an object of the scene; objects: "
                    f"{', '.join(sorted(names)) or '(none)'}",
                )
    return Scene(
        obstacles,
        objects,
        named_poses,
        robot,
        initial_q,
        document.source,
        held,
        frame,
        tuple(by_robot),
        tuple(scales),
        tuple(offsets),
    )


def _read_scales(fields: FieldReader, frame: str) -> list[tuple[str, float]]:
    """`scale:` {robot: factor > 0}, which needs frame: shoulder."""
    scales: list[tuple[str, float]] = []
    if fields.has("scale"):
        if frame != "shoulder":
            raise fields.error(
                "scale", "a per-robot scale needs frame: shoulder (it scales about S)"
            )
        per_robot = fields.child("scale")
        for name in list(per_robot.keys()):
            scales.append((name, per_robot.number(name, exclusive_minimum=0.0)))
    return scales


def _read_offsets(fields: FieldReader, frame: str) -> list[tuple[str, Vector3]]:
    """`offset:` {robot: [dx, dy, dz]} (3 finite numbers), which needs frame: shoulder."""
    offsets: list[tuple[str, Vector3]] = []
    if fields.has("offset"):
        if frame != "shoulder":
            raise fields.error(
                "offset", "a per-robot offset needs frame: shoulder (it moves the layout from S)"
            )
        per_robot = fields.child("offset")
        for name in list(per_robot.keys()):
            shift = per_robot.vector(name, 3)
            offsets.append((name, (float(shift[0]), float(shift[1]), float(shift[2]))))
    return offsets


def _claim_name(
    reader: FieldReader, key: str | None, name: Any, path: FieldPath, seen: dict[str, FieldPath]
) -> str:
    try:
        _check_name(name, "a")
    except InputError as exc:
        raise reader.error(key, exc.message) from None
    if name in seen:
        raise reader.error(key, f"duplicate name {name!r} (first used at {field_name(seen[name])})")
    seen[name] = path
    return name


def _read_bodies(
    document: ConfigDocument, fields: FieldReader, key: str, seen: dict[str, FieldPath]
) -> list[tuple[str, Shape, Pose]]:
    if not fields.has(key):
        return []
    items = fields.get(key)
    if items is None:
        return []
    if not isinstance(items, list):
        raise fields.error(key, "must be a list of bodies")
    bodies = []
    for index in range(len(items)):
        reader = FieldReader(document, (key, index))
        kind = reader.string("shape")
        if kind not in SHAPES:
            raise reader.error(
                "shape", f"unknown shape {kind!r}; valid: {', '.join(sorted(SHAPES))}"
            )
        reader.reject_unknown(_BODY_FIELDS | set(SHAPE_FIELDS[kind]))
        name = _claim_name(reader, "name", reader.string("name"), (key, index, "name"), seen)
        shape = _read_shape(reader, kind)
        pose = _read_pose(reader.child("pose")) if reader.has("pose") else Pose.identity()
        bodies.append((name, shape, pose))
    return bodies


def _read_shape(reader: FieldReader, kind: str) -> Shape:
    cls = SHAPES[kind]
    if cls is Box:
        size = reader.vector("size", 3)
        if not np.all(size > 0.0):
            raise reader.error(
                "size", f"a box size must be 3 positive lengths [m], got {size.tolist()}"
            )
        return Box(tuple(size.tolist()))
    values = {name: reader.number(name, exclusive_minimum=0.0) for name in SHAPE_FIELDS[kind]}
    return cls(**values)


def _read_orientation(reader: FieldReader, allowed: tuple[str, ...]) -> str | None:
    given = [key for key in allowed if reader.has(key)]
    if len(given) > 1:
        raise reader.error(given[1], f"give one orientation, not both {given[0]} and {given[1]}")
    return given[0] if given else None


def _read_quaternion(reader: FieldReader) -> tuple[float, float, float, float]:
    try:
        return unit_quaternion(reader.vector("quat_xyzw", 4))
    except InputError as exc:
        raise reader.error("quat_xyzw", exc.message) from None


def _read_pose(reader: FieldReader) -> Pose:
    reader.reject_unknown(_POSE_FIELDS)
    xyz = reader.vector("xyz", 3, default=[0.0, 0.0, 0.0])
    how = _read_orientation(reader, ("rpy", "quat_xyzw"))
    if how == "rpy":
        return Pose.from_xyz_rpy(xyz, reader.vector("rpy", 3))
    if how == "quat_xyzw":
        return Pose(tuple(xyz.tolist()), _read_quaternion(reader))
    return Pose(tuple(xyz.tolist()))


def _read_named_poses(
    document: ConfigDocument, fields: FieldReader, seen: dict[str, FieldPath]
) -> tuple[NamedPose, ...]:
    if not fields.has("named_poses") or fields.get("named_poses") is None:
        return ()
    poses_reader = fields.child("named_poses")
    poses = []
    for key in list(poses_reader.keys()):
        _claim_name(poses_reader, key, key, ("named_poses", key), seen)
        reader = poses_reader.child(key)
        reader.reject_unknown(_NAMED_POSE_FIELDS)
        position = tuple(reader.vector("position", 3).tolist())
        if reader.has("f") != reader.has("p"):
            missing = "p" if reader.has("f") else "f"
            raise reader.error(None, f"the axes f and p go together; {missing!r} is missing")
        how = _read_orientation(reader, ("f", "rpy", "quat_xyzw"))
        try:
            if how == "f":
                f = reader.vector("f", 3)
                p = reader.vector("p", 3)
                for axis_name, axis in (("f", f), ("p", p)):
                    norm = float(np.linalg.norm(axis))
                    if abs(norm - 1.0) > UNIT_TOLERANCE:
                        raise reader.error(axis_name, f"must be a unit vector, norm {norm:.9g}")
                if abs(float(f @ p)) > UNIT_TOLERANCE:
                    raise reader.error("p", f"must be perpendicular to f (dot {float(f @ p):.3g})")
                poses.append(NamedPose(key, position, tuple(f.tolist()), tuple(p.tolist())))
            elif how == "rpy":
                rotation = Pose.from_xyz_rpy(position, reader.vector("rpy", 3)).rotation
                poses.append(NamedPose.from_rotation(key, position, rotation))
            elif how == "quat_xyzw":
                rotation = Pose(position, _read_quaternion(reader)).rotation
                poses.append(NamedPose.from_rotation(key, position, rotation))
            else:
                raise reader.error(None, "needs an orientation: f and p, rpy, or quat_xyzw")
        except InputError as exc:
            if exc.location.source == document.source:
                raise
            raise reader.error(None, exc.message) from None
    return tuple(poses)
