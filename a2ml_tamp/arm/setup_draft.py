"""`a2ml-tamp setup`: a descriptor draft for an arm of any URDF, and `--check` of a descriptor.

The draft is found from the URDF and two frames: the 7 revolute joints between the base
frame and the hand frame (the last 7 when there are more, the others locked; refused with
the joints found when there are fewer), the arm's class (`a2ml_tamp.arm.arm_class`:
anthropomorphic, or near-anthropomorphic with its offsets, both reported in the draft's
notes; refused, with its numbers, only past that module's bounds), every other joint
locked (at 0, or the limit nearest 0), the base frame's `up` when it is more than 10° from
the URDF root's z (that z, as the root has it), a home inside the limits (elbow bent,
joints 2 and 6 bent when the outer shoulder or wrist axes are aligned: the gimbal
singularity Panda has at q = 0), the hand axes (the finger axis from the wrist
centre towards the hand frame's origin when it is at least `_MIN_HAND_REACH` away; the palm
axis a guess, flagged `axes_guessed`), and the self-collision matrix sampled
(`collision_matrix`). It is written as YAML with comments.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm.collision_matrix import DEFAULT_SAMPLES, sample_collision_matrix
from a2ml_tamp.arm.descriptor import descriptor_from_document, read_descriptor
from a2ml_tamp.arm.model import Arm
from a2ml_tamp.arm.unit_vectors import UP_TOLERANCE_DEG
from a2ml_tamp.arm.urdf_resolution import MeshNotFoundError, PackageResolver
from a2ml_tamp.config_file import from_data
from a2ml_tamp.errors import A2mlError, Location, RobotModelError

_MIN_HAND_REACH = 0.01  # [m]
_SNAP_COSINE = 0.97  # an inferred axis within ~14° of a frame axis is that axis
_HOME_MARGIN = 0.1  # [rad] from each limit
_ELBOW_BEND = 1.2  # [rad]
_GIMBAL_BEND = 0.6  # [rad] joint 2 or 6 when axes 1, 3 (5, 7) are aligned at home
_GIMBAL_COSINE = 0.94  # aligned: within ~20°


@dataclass(frozen=True)
class Draft:
    """A descriptor draft: its fields (YAML-ready) and the notes shown to the user."""

    fields: dict[str, object]
    notes: tuple[str, ...]


def _chain_joints(model: pin.Model, base: str, hand: str, where: Location) -> list[str]:
    for frame in (base, hand):
        if not model.existFrame(frame):
            raise RobotModelError(f"frame {frame!r} is not in the URDF", where)
    base_joint = model.frames[model.getFrameId(base)].parentJoint
    joint = model.frames[model.getFrameId(hand)].parentJoint
    chain: list[int] = []
    while joint != base_joint:
        if joint == 0:
            raise RobotModelError(
                f"hand frame {hand!r} is not below base frame {base!r} in the URDF's tree", where
            )
        chain.append(joint)
        joint = model.parents[joint]
    chain.reverse()
    names = [model.names[j] for j in chain]
    revolute = [
        model.names[j]
        for j in chain
        if model.joints[j].nq == 1 and model.joints[j].shortname().startswith("JointModelR")
    ]
    if len(revolute) >= 7 and revolute[-7:] == names[-7:]:
        return names[-7:]  # the joints nearest the base (a clavicle, a torso) are locked
    if len(revolute) != 7 or len(chain) != 7:
        raise RobotModelError(
            f"an anthropomorphic arm has 7 revolute joints between {base!r} and {hand!r}; "
            f"found {len(chain)} joint(s): {', '.join(names) or '(none)'}",
            where,
        )
    return names


def _snap(axis: np.ndarray) -> tuple[list[float], bool]:
    """(the axis, snapped to a frame axis when close), whether it was snapped."""
    k = int(np.argmax(np.abs(axis)))
    if abs(axis[k]) >= _SNAP_COSINE:
        snapped = [0.0, 0.0, 0.0]
        snapped[k] = float(np.sign(axis[k]))
        return snapped, True
    return (axis / np.linalg.norm(axis)).tolist(), False


def _urdf_reference(urdf: str, output: Path | None) -> str:
    if urdf.startswith(("package://", "file://")):
        return urdf
    folder = (output.parent if output is not None else Path.cwd()).resolve()
    return os.path.relpath(Path(urdf).resolve(), folder)


def draft_descriptor(
    urdf: str,
    base_frame: str,
    hand_frame: str,
    *,
    name: str | None = None,
    output: Path | None = None,
    package_dirs: tuple[str, ...] = (),
    samples: int = DEFAULT_SAMPLES,
    seed: int = 0,
) -> Draft:
    """The descriptor draft of the arm between `base_frame` and `hand_frame` of `urdf` (a
    path, `file://` or `package://` name)."""
    folder = (output.parent if output is not None else Path.cwd()).resolve()
    dirs = tuple(str(Path(d).resolve()) for d in package_dirs)
    urdf_path, full = _read_urdf(urdf, folder, dirs)
    joints = _chain_joints(full, base_frame, hand_frame, Location(urdf))
    ids = [full.getJointId(j) for j in joints]
    locked = _locked_off_zero(full, ids)
    home = _draft_home(full, ids)
    notes: list[str] = []
    up = _base_up(full, base_frame, locked)
    fields: dict[str, object] = {
        "name": name or f"{Path(urdf_path).stem}_{hand_frame}",
        "urdf": _urdf_reference(urdf, output),
        "base_frame": base_frame,
    }
    if up is not None:
        fields["up"] = up
        notes.append(
            f"up: base_frame {base_frame!r} is not z-up; its up is the URDF root's z, "
            f"{up} in {base_frame!r}"
        )
    fields |= {
        "joints": joints,
        "hand": {"frame": hand_frame, "finger_axis": [1.0, 0.0, 0.0], "palm_axis": [0.0, 1.0, 0.0]},
        "home": [round(float(v), 4) for v in home],
    }
    if dirs:
        fields["package_dirs"] = [os.path.relpath(d, folder) for d in dirs]
    if locked:
        fields["locked_joints"] = locked
    arm = _draft_arm(fields, urdf, folder, home, notes)
    _guess_hand_axes(arm, fields, hand_frame, notes)
    _exclude_collision_pairs(arm, fields, samples, seed, notes)
    notes.extend(arm.warnings)
    return Draft(fields=fields, notes=tuple(notes))


def _read_urdf(urdf: str, folder: Path, dirs: tuple[str, ...]) -> tuple[Path, pin.Model]:
    """The URDF's path (resolved like the descriptor will resolve it) and its full model."""
    resolver = PackageResolver(folder / "descriptor", tuple(Path(d) for d in dirs))
    try:
        urdf_path = resolver.resolve(urdf, "URDF")
    except MeshNotFoundError as exc:
        raise MeshNotFoundError(exc.message, Location("a2ml-tamp setup", field="URDF")) from None
    try:
        return urdf_path, pin.buildModelFromUrdf(str(urdf_path))
    except (RuntimeError, ValueError) as exc:
        raise RobotModelError(f"cannot read URDF: {exc}", Location(urdf)) from None


def _locked_off_zero(full: pin.Model, ids: list[int]) -> dict[str, float]:
    """The 1-DoF joints outside the arm whose limits exclude 0: locked at the nearest limit
    (the others lock at 0, the descriptor's default)."""
    locked: dict[str, float] = {}
    for joint_id in range(1, full.njoints):
        joint = full.joints[joint_id]
        if joint_id in ids or joint.nq != 1:
            continue
        lo = float(full.lowerPositionLimit[joint.idx_q])
        hi = float(full.upperPositionLimit[joint.idx_q])
        value = min(max(0.0, lo), hi) if lo <= hi else 0.0
        if value != 0.0:
            locked[full.names[joint_id]] = value
    return locked


def _draft_home(full: pin.Model, ids: list[int]) -> np.ndarray:
    """Zero, kept a margin inside the limits, with the elbow bent off its singularity."""
    lower = np.array([full.lowerPositionLimit[full.joints[j].idx_q] for j in ids])
    upper = np.array([full.upperPositionLimit[full.joints[j].idx_q] for j in ids])
    margin = np.minimum(_HOME_MARGIN, 0.25 * (upper - lower))
    home = np.clip(np.zeros(7), lower + margin, upper - margin)
    if abs(home[3]) < 0.3:  # a straight elbow is singular: bend it the way the limits allow
        bend = _ELBOW_BEND if upper[3] - margin[3] >= abs(lower[3]) - margin[3] else -_ELBOW_BEND
        home[3] = float(np.clip(bend, lower[3] + margin[3], upper[3] - margin[3]))
    return home


def _draft_arm(
    fields: dict[str, object], urdf: str, folder: Path, home: np.ndarray, notes: list[str]
) -> Arm:
    """The arm the draft describes; a home on the aligned outer shoulder / wrist axes is
    bent off them (fields["home"] updated)."""
    arm = Arm(descriptor_from_document(from_data(fields, urdf), folder))
    notes.append(f"arm class: {arm.arm_class.describe()}")
    bent = _off_gimbal(arm, home)
    if bent is not None:
        fields["home"] = [round(float(v), 4) for v in bent]
        arm = Arm(descriptor_from_document(from_data(fields, urdf), folder))
        notes.append("home: joint 2 or 6 bent off the aligned outer shoulder / wrist axes")
    return arm


def _guess_hand_axes(
    arm: Arm, fields: dict[str, object], hand_frame: str, notes: list[str]
) -> None:
    """fields["hand"] with the finger axis inferred (or guessed) and the palm axis guessed."""
    finger, palm, inferred = _hand_axes(arm)
    fields["hand"] = {
        "frame": hand_frame,
        "finger_axis": finger,
        "palm_axis": palm,
        "axes_guessed": True,
    }
    notes.append(
        "hand axes: finger_axis "
        + ("inferred from the wrist centre to the hand frame" if inferred else "guessed")
        + ", palm_axis guessed; check both, then remove hand.axes_guessed"
    )


def _exclude_collision_pairs(
    arm: Arm, fields: dict[str, object], samples: int, seed: int, notes: list[str]
) -> None:
    """fields["collision"]: the link pairs the sampled collision matrix disables."""
    matrix = sample_collision_matrix(arm, samples, seed)
    if matrix.disabled:
        fields["collision"] = {"exclude": [list(row) for row in matrix.disabled]}
    notes.append(
        f"collision matrix: {len(matrix.disabled)} pair(s) disabled, {len(matrix.checked)} "
        f"checked ({samples} sampled configurations, seed {seed}, contact below "
        f"{matrix.margin * 1000:.0f} mm)"
    )


def _base_up(full: pin.Model, base_frame: str, locked: dict[str, float]) -> list[float] | None:
    """The URDF root's z in `base_frame` (at the locked joints' values, the rest at 0) when
    it is more than UP_TOLERANCE_DEG from the frame's z; None when the frame is z-up."""
    q = pin.neutral(full)
    for joint, value in locked.items():
        q[full.joints[full.getJointId(joint)].idx_q] = value
    data = full.createData()
    pin.framesForwardKinematics(full, data, q)
    up = data.oMf[full.getFrameId(base_frame)].rotation.T @ np.array([0.0, 0.0, 1.0])
    if math.degrees(math.acos(max(-1.0, min(1.0, float(up[2]))))) <= UP_TOLERANCE_DEG:
        return None
    snapped, _ = _snap(up)
    return [round(v, 6) + 0.0 for v in snapped]


def _off_gimbal(arm: Arm, home: np.ndarray) -> np.ndarray | None:
    """`home` with joint 2 (6) bent by _GIMBAL_BEND when axes 1 and 3 (5 and 7) are aligned
    there, towards the side its limits leave more room on; None when neither is aligned."""
    data = arm.model.createData()
    pin.computeJointJacobians(arm.model, data, home)
    axes = pin.getJointJacobian(arm.model, data, 7, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[3:6]
    bent = home.copy()
    for outer, middle, inner in ((0, 1, 2), (4, 5, 6)):
        if abs(float(axes[:, outer] @ axes[:, inner])) < _GIMBAL_COSINE:
            continue
        lo, hi = float(arm.lower[middle]), float(arm.upper[middle])
        target = home[middle] + (
            _GIMBAL_BEND if hi - home[middle] >= home[middle] - lo else -_GIMBAL_BEND
        )
        margin = min(_HOME_MARGIN, 0.25 * (hi - lo))
        bent[middle] = float(np.clip(target, lo + margin, hi - margin))
    return None if np.array_equal(bent, home) else bent


def _hand_axes(arm: Arm) -> tuple[list[float], list[float], bool]:
    """(finger axis, palm axis) in the hand frame, and whether the finger axis was inferred."""
    pose = arm.pose(np.zeros(7))
    rotation = pose.hand_rotation
    reach = rotation.T @ (pose.hand_position - pose.wrist)
    inferred = float(np.linalg.norm(reach)) >= _MIN_HAND_REACH
    if inferred:
        direction = reach / np.linalg.norm(reach)
    else:  # along the forearm
        forearm = pose.wrist - pose.elbow
        direction = rotation.T @ (forearm / np.linalg.norm(forearm))
    finger, _ = _snap(direction)
    f = np.array(finger)
    # the palm faces across the elbow's flexion plane: the frame axis ⟂ f nearest z_4
    elbow_axis = rotation.T @ pose.elbow_axis
    candidates = [np.eye(3)[k] * s for k in range(3) for s in (1.0, -1.0)]
    candidates = [c for c in candidates if abs(float(c @ f)) < 1e-9]
    if not candidates:
        helper = np.eye(3)[int(np.argmin(np.abs(f)))]
        palm = np.cross(f, helper)
        palm /= np.linalg.norm(palm)
        return finger, palm.tolist(), inferred
    best = max(candidates, key=lambda c: float(c @ elbow_axis))
    return finger, best.tolist(), inferred


def _yaml_value(value: object) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(float(value) + 0.0)  # no "-0.0"
    return str(value)


_COMMENTS = {
    "urdf": "relative to this file, or package:// / file://",
    "base_frame": "every quantity is expressed in it",
    "up": "base_frame's up direction (the paper's z_b), when it is not z",
    "joints": "shoulder (3), elbow, wrist (3), in chain order",
    "home": "start configuration [rad], inside the limits",
    "locked_joints": "every other joint is locked: these at the value given, the rest at 0",
}


def draft_yaml(draft: Draft) -> str:
    """The draft as commented YAML (the README's descriptor format)."""
    lines = [
        "# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup` (format: README, "
        "'Robot descriptors')",
    ]
    lines += [f"# note: {note}" for note in draft.notes]
    for key, value in draft.fields.items():
        comment = f"  # {_COMMENTS[key]}" if key in _COMMENTS else ""
        if key == "hand" and isinstance(value, dict):
            lines.append("hand:")
            lines.append(f"  frame: {value['frame']}")
            lines.append(f"  finger_axis: {_yaml_value(value['finger_axis'])}  # f, hand frame")
            lines.append(
                f"  palm_axis: {_yaml_value(value['palm_axis'])}  # p: outward palm normal, ⟂ f"
            )
            lines.append("  axes_guessed: true  # remove once the axes are checked")
        elif key == "locked_joints" and isinstance(value, dict):
            lines.append(f"locked_joints:{comment}")
            lines += [f"  {joint}: {_yaml_value(v)}" for joint, v in value.items()]
        elif key == "collision" and isinstance(value, dict):
            lines.append("collision:")
            lines.append("  mesh: convex  # meshes as their convex hulls (conservative) | exact")
            lines.append("  exclude:  # [link, link, reason]: sampled self-collision matrix")
            lines += [f"    - {_yaml_value(row)}" for row in value["exclude"]]
        else:
            lines.append(f"{key}: {_yaml_value(value)}{comment}")
    return "\n".join(lines) + "\n"


def check_descriptor(path: str | Path) -> list[str]:
    """Every problem of a descriptor file, one line each (empty: none). Checks the fields,
    the URDF, joint and frame names, the links named in `collision` (unknown names
    included), the anthropomorphic structure, and reports the load warnings."""
    try:
        descriptor = read_descriptor(path)
    except A2mlError as exc:
        return [str(exc)]
    problems: list[str] = []
    try:
        full = pin.buildModelFromXML(descriptor.urdf_text)
    except (RuntimeError, ValueError) as exc:
        return [f"{descriptor.source}: cannot read URDF {descriptor.urdf_path}: {exc}"]
    links = {f.name for f in full.frames if f.type == pin.FrameType.BODY}
    for joint in descriptor.joints:
        if not full.existJointName(joint):
            problems.append(f"{descriptor.source} [joints]: joint {joint!r} is not in the URDF")
    for key, frame in (
        ("base_frame", descriptor.base_frame),
        ("hand.frame", descriptor.hand_frame),
    ):
        if not full.existFrame(frame):
            problems.append(f"{descriptor.source} [{key}]: frame {frame!r} is not in the URDF")
    for joint in descriptor.locked_joints:
        if not full.existJointName(joint):
            problems.append(
                f"{descriptor.source} [locked_joints]: joint {joint!r} is not in the URDF"
            )
    for index, (first, second, _) in enumerate(descriptor.collision.exclude):
        for link in (first, second):
            if link not in links:
                problems.append(
                    f"{descriptor.source} [collision.exclude[{index}]]: unknown link {link!r}"
                )
    for link in descriptor.collision.static_links or ():
        if link not in links:
            problems.append(f"{descriptor.source} [collision.static_links]: unknown link {link!r}")
    if problems:
        return problems
    try:
        arm = Arm(descriptor)
    except A2mlError as exc:
        return [str(exc)]
    problems.extend(f"{descriptor.source}: warning: {w}" for w in arm.warnings)
    return problems
