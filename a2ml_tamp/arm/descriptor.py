"""The arm descriptor: which URDF, which 7 joints, which frames, which hand axes.

Format (YAML or JSON; documented in the README, "Robot descriptors"):

    name: coman_right_arm
    urdf: coman_right_arm.urdf        # relative to the descriptor's folder
    base_frame: DWYTorso              # every quantity is expressed in it (z up, or see `up`)
    up: [0, 1, 0]                     # optional: the up direction in base_frame coordinates;
                                      #   the planning frame is base_frame turned (smallest
                                      #   rotation) so that its z is `up` (the paper's z_b).
                                      #   Without it, a base_frame whose z is more than 10°
                                      #   from the URDF root's z is refused with the angle
    joints: [j1, j2, j3, j4, j5, j6, j7]   # shoulder (3), elbow, wrist (3), in chain order
    hand:
      frame: RSoftHand                # a frame moved by joint 7
      finger_axis: [0, 0, -1]         # f in the hand frame (unit vectors within 1e-3 of
                                      #   norm 1 are normalised, with a note)
      palm_axis: [0, 1, 0]            # p in the hand frame (outward palm normal), ⟂ f
      length: 0.07                    # optional [m]: wrist centre to the palm's centre along f
                                      #   (default: to the hand frame's origin)
      depth: 0.03                     # optional [m]: palm centre to the palm's surface along p
    home: [0, 0, 0, -1.5, 0, 0, 0]    # optional start configuration [rad]
    description: free text            # optional
    axis_tolerance: 1.0e-5            # optional [m]: axes that miss their centres by no more
                                      #   count as anthropomorphic (more: "near", `arm_class`)
    locked_joints: {waist: 0.1}       # optional: values [rad or m] of URDF joints that are not
                                      # among the 7 (all such joints are locked; default 0)
    package_dirs: [../share]          # optional: folders holding the packages of the URDF's
                                      # package:// names (searched first; see urdf_resolution)
    srdf: robot.srdf                  # optional: its disabled collisions are excluded too
    collision:                        # optional (see collision_options)
      mesh: convex                    # convex (default) | exact
      static_links: [torso, head]     # self-obstacles (default: the mount link's subtree)
      exclude: [[forearm, hand]]      # link pairs never checked against each other (as an
                                      # SRDF's disabled collisions: e.g. links that meet at the
                                      # wrist's spherical joint, which capsules cannot model)
    acceleration_limits: 20           # optional [rad/s²]: one number for every joint, or 7;
                                      # default DEFAULT_ACCELERATION_LIMIT (URDFs carry none)
    jerk_limits: [200, ...]           # optional [rad/s³]: one number or 7; reported, and
                                      # checked by the validator when given

`urdf:` and `srdf:` may be `package://` names, `file://` URIs or paths relative to the
descriptor's folder.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from a2ml_tamp.arm.collision_options import CollisionOptions, read_collision_options
from a2ml_tamp.arm.unit_vectors import perpendicular_to, unit_vector
from a2ml_tamp.arm.urdf_resolution import resolve_urdf_path
from a2ml_tamp.config_file import ConfigDocument, FieldReader, load_config_file
from a2ml_tamp.errors import RobotModelError

DEFAULT_AXIS_TOLERANCE = 1.0e-5  # [m]
DEFAULT_ACCELERATION_LIMIT = 20.0
"""[rad/s²] per joint when the descriptor gives none: what brisk human-like reaching needs
(human arm joints peak at about 10–30 rad/s²) and within what the drives of arms of COMAN's
and Centauro's class allow (roughly 5–20 rad/s²). A URDF has no acceleration limits."""
_FIELDS = frozenset(
    {
        "name",
        "urdf",
        "base_frame",
        "joints",
        "hand",
        "home",
        "description",
        "axis_tolerance",
        "locked_joints",
        "collision",
        "package_dirs",
        "srdf",
        "up",
        "acceleration_limits",
        "jerk_limits",
    }
)


@dataclass(frozen=True, eq=False)
class ArmDescriptor:
    """A validated descriptor; `urdf_text` is the URDF itself (read once)."""

    name: str
    urdf_path: Path
    urdf_text: str
    base_frame: str
    joints: tuple[str, ...]
    hand_frame: str
    finger_axis: np.ndarray
    palm_axis: np.ndarray
    hand_length: float | None
    hand_depth: float
    home: np.ndarray | None
    description: str
    axis_tolerance: float
    locked_joints: dict[str, float]
    collision_exclude: tuple[tuple[str, str], ...]
    source: str
    package_dirs: tuple[Path, ...] = ()
    srdf_path: Path | None = None
    collision: CollisionOptions = field(default_factory=CollisionOptions)
    hand_axes_guessed: bool = False
    up: np.ndarray | None = None  # the base frame's up direction (unit), if given
    notes: tuple[str, ...] = ()  # what was adjusted on reading (normalised vectors)
    acceleration_limits: np.ndarray | None = None
    """[rad/s²] per joint as the descriptor gives them (None: DEFAULT_ACCELERATION_LIMIT)."""
    jerk_limits: np.ndarray | None = None
    """[rad/s³] per joint, optional (None: not limited)."""


def read_descriptor(path: str | Path) -> ArmDescriptor:
    """Load and validate a descriptor file; errors name the file, line and field."""
    document = load_config_file(path)
    return descriptor_from_document(document, Path(path).resolve().parent)


def descriptor_from_document(document: ConfigDocument, folder: Path) -> ArmDescriptor:
    """The descriptor a parsed document describes, its paths relative to `folder`; fields
    are read (and refused) in the order a user sees them reported."""
    fields = FieldReader(document)
    fields.reject_unknown(_FIELDS)
    name = fields.string("name")
    files = _model_files(fields, folder)
    joints = _joint_names(fields)
    hand = fields.child("hand")
    hand.reject_unknown(
        frozenset({"frame", "finger_axis", "palm_axis", "length", "depth", "axes_guessed"})
    )
    hand_length = hand.number("length", minimum=0.0) if hand.has("length") else None
    hand_depth = hand.number("depth", 0.03, minimum=0.0)
    notes: list[str] = []
    finger = unit_vector(hand, "finger_axis", notes)
    palm = perpendicular_to(hand, "palm_axis", unit_vector(hand, "palm_axis", notes), finger, notes)
    up = unit_vector(fields, "up", notes) if fields.has("up") else None
    home = fields.vector("home", 7) if fields.has("home") else None
    tolerance = fields.number("axis_tolerance", DEFAULT_AXIS_TOLERANCE, exclusive_minimum=0.0)
    locked = _locked_joint_values(fields)
    collision = read_collision_options(fields)
    guessed = hand.get("axes_guessed", False)
    if not isinstance(guessed, bool):
        raise hand.error("axes_guessed", f"must be true or false, got {guessed!r}")
    acceleration = _per_joint_limits(fields, "acceleration_limits")
    jerk = _per_joint_limits(fields, "jerk_limits")
    return ArmDescriptor(
        name=name,
        urdf_path=files.urdf_path,
        urdf_text=files.urdf_text,
        base_frame=fields.string("base_frame"),
        joints=tuple(joints),
        hand_frame=hand.string("frame"),
        finger_axis=finger,
        palm_axis=palm,
        hand_length=hand_length,
        hand_depth=hand_depth,
        home=home,
        description=str(fields.get("description", "")),
        axis_tolerance=tolerance,
        locked_joints=locked,
        collision_exclude=tuple((a, b) for a, b, _ in collision.exclude),
        source=document.source,
        package_dirs=files.package_dirs,
        srdf_path=files.srdf_path,
        collision=collision,
        hand_axes_guessed=guessed,
        up=up,
        notes=tuple(notes),
        acceleration_limits=acceleration,
        jerk_limits=jerk,
    )


@dataclass(frozen=True)
class _ModelFiles:
    """The robot model's files a descriptor names, resolved, and the URDF's text."""

    package_dirs: tuple[Path, ...]
    urdf_path: Path
    srdf_path: Path | None
    urdf_text: str


def _model_files(fields: FieldReader, folder: Path) -> _ModelFiles:
    """`package_dirs`, `urdf` (read) and the optional `srdf`, resolved against `folder`."""
    package_dirs: tuple[Path, ...] = ()
    if fields.has("package_dirs"):
        package_dirs = tuple((folder / p).resolve() for p in fields.string_list("package_dirs"))
    paths: dict[str, Path] = {}
    for key in ("urdf", "srdf"):
        if key == "urdf" or fields.has(key):
            try:
                paths[key] = resolve_urdf_path(
                    fields.string(key), folder, package_dirs, key.upper()
                )
            except RobotModelError as exc:
                raise fields.error(key, exc.message) from None
    urdf_path = paths["urdf"]
    try:
        urdf_text = urdf_path.read_text(encoding="utf-8")
    except OSError as exc:
        raise fields.error("urdf", f"cannot read URDF {str(urdf_path)!r}: {exc.strerror}") from None
    return _ModelFiles(
        package_dirs=package_dirs,
        urdf_path=urdf_path,
        srdf_path=paths.get("srdf"),
        urdf_text=urdf_text,
    )


def _joint_names(fields: FieldReader) -> list[str]:
    """The 7 arm joints, distinct, shoulder first."""
    joints = fields.string_list("joints")
    if len(joints) != 7:
        raise fields.error(
            "joints",
            f"an anthropomorphic arm has 7 joints (3 shoulder, elbow, 3 wrist), got {len(joints)}",
        )
    if len(set(joints)) != 7:
        raise fields.error("joints", "joint names repeat")
    return joints


def _locked_joint_values(fields: FieldReader) -> dict[str, float]:
    """`locked_joints`: the value [rad or m] each joint outside the 7 is locked at."""
    locked: dict[str, float] = {}
    if fields.has("locked_joints"):
        locked_fields = fields.child("locked_joints")
        for key in list(locked_fields.keys()):
            locked[key] = locked_fields.number(key)
    return locked


def _per_joint_limits(fields: FieldReader, key: str) -> np.ndarray | None:
    """An optional limit field: one positive number for every joint, or 7 of them."""
    if not fields.has(key):
        return None
    value = fields.get(key)
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        limits = np.full(7, float(value))
    else:
        limits = fields.vector(key, 7)
    if not (np.all(np.isfinite(limits)) and np.all(limits > 0.0)):
        raise fields.error(key, f"must be positive finite numbers, got {limits.tolist()}")
    return limits
