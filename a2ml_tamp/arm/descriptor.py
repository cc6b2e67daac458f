"""The arm descriptor: which URDF, which 7 joints, which frames, which hand axes.

Format (YAML or JSON; documented in the README, "Robot descriptors"):

    name: coman_right_arm
    urdf: coman_right_arm.urdf        # relative to the descriptor's folder
    base_frame: DWYTorso              # z up; every quantity is expressed in it
    joints: [j1, j2, j3, j4, j5, j6, j7]   # shoulder (3), elbow, wrist (3), in chain order
    hand:
      frame: RSoftHand                # a frame moved by joint 7
      finger_axis: [0, 0, -1]         # f in the hand frame
      palm_axis: [0, 1, 0]            # p in the hand frame (outward palm normal), ⟂ f
      length: 0.07                    # optional [m]: wrist centre to the palm's centre along f
                                      #   (default: to the hand frame's origin)
      depth: 0.03                     # optional [m]: palm centre to the palm's surface along p
    home: [0, 0, 0, -1.5, 0, 0, 0]    # optional start configuration [rad]
    description: free text            # optional
    axis_tolerance: 1.0e-5            # optional [m]: how far shoulder / wrist axes may miss
    locked_joints: {waist: 0.1}       # optional: values [rad or m] of URDF joints that are not
                                      # among the 7 (all such joints are locked; default 0)
    collision:                        # optional
      exclude: [[forearm, hand]]      # link pairs never checked against each other (as an
                                      # SRDF's disabled collisions: e.g. links that meet at the
                                      # wrist's spherical joint, which capsules cannot model)
    acceleration_limits: 20           # optional [rad/s²]: one number for every joint, or 7;
                                      # default DEFAULT_ACCELERATION_LIMIT (URDFs carry none)
    jerk_limits: [200, ...]           # optional [rad/s³]: one number or 7; reported, and
                                      # checked by the validator when given
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from a2ml_tamp.config_file import ConfigDocument, FieldReader, load_config_file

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
    acceleration_limits: np.ndarray | None = None
    """[rad/s²] per joint as the descriptor gives them (None: DEFAULT_ACCELERATION_LIMIT)."""
    jerk_limits: np.ndarray | None = None
    """[rad/s³] per joint, optional (None: not limited)."""


def read_descriptor(path: str | Path) -> ArmDescriptor:
    """Load and validate a descriptor file; errors name the file, line and field."""
    document = load_config_file(path)
    return descriptor_from_document(document, Path(path).resolve().parent)


def descriptor_from_document(document: ConfigDocument, folder: Path) -> ArmDescriptor:
    fields = FieldReader(document)
    fields.reject_unknown(_FIELDS)
    name = fields.string("name")
    urdf_rel = fields.string("urdf")
    urdf_path = (folder / urdf_rel).resolve()
    try:
        urdf_text = urdf_path.read_text(encoding="utf-8")
    except OSError as exc:
        raise fields.error("urdf", f"cannot read URDF {str(urdf_path)!r}: {exc.strerror}") from None
    joints = fields.string_list("joints")
    if len(joints) != 7:
        raise fields.error(
            "joints",
            f"an anthropomorphic arm has 7 joints (3 shoulder, elbow, 3 wrist), got {len(joints)}",
        )
    if len(set(joints)) != 7:
        raise fields.error("joints", "joint names repeat")
    hand = fields.child("hand")
    hand.reject_unknown(frozenset({"frame", "finger_axis", "palm_axis", "length", "depth"}))
    hand_length = hand.number("length", minimum=0.0) if hand.has("length") else None
    hand_depth = hand.number("depth", 0.03, minimum=0.0)
    finger = hand.vector("finger_axis", 3)
    palm = hand.vector("palm_axis", 3)
    for key, axis in (("finger_axis", finger), ("palm_axis", palm)):
        if abs(np.linalg.norm(axis) - 1.0) > 1e-6:
            raise hand.error(key, f"must be a unit vector (norm {np.linalg.norm(axis):.6g})")
    if abs(float(finger @ palm)) > 1e-6:
        raise hand.error(
            "palm_axis", f"must be perpendicular to finger_axis (dot {finger @ palm:.3g})"
        )
    home = fields.vector("home", 7) if fields.has("home") else None
    tolerance = fields.number("axis_tolerance", DEFAULT_AXIS_TOLERANCE, exclusive_minimum=0.0)
    locked: dict[str, float] = {}
    if fields.has("locked_joints"):
        locked_fields = fields.child("locked_joints")
        for key in list(locked_fields.keys()):
            locked[key] = locked_fields.number(key)
    exclude: list[tuple[str, str]] = []
    if fields.has("collision"):
        collision = fields.child("collision")
        collision.reject_unknown(frozenset({"exclude"}))
        pairs = collision.get("exclude", [])
        if not isinstance(pairs, list):
            raise collision.error("exclude", "must be a list of [link, link] pairs")
        for index, pair in enumerate(pairs):
            ok = isinstance(pair, list) and len(pair) == 2 and all(isinstance(n, str) for n in pair)
            if not ok or pair[0] == pair[1]:
                raise document.error(
                    ("collision", "exclude", index), "must be two different link names"
                )
            exclude.append((pair[0], pair[1]))
    acceleration = _per_joint_limits(fields, "acceleration_limits")
    jerk = _per_joint_limits(fields, "jerk_limits")
    return ArmDescriptor(
        name=name,
        urdf_path=urdf_path,
        urdf_text=urdf_text,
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
        collision_exclude=tuple(exclude),
        source=document.source,
        acceleration_limits=acceleration,
        jerk_limits=jerk,
    )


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
