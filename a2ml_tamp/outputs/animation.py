"""The animation of a plan result, precomputed for the HTML viewer: every body's shape once,
and the pose of every moving body at each frame.

Bodies (all in the robot's base frame, z up, metres):
- the arm's collision shapes, as the collision checker has them (pinocchio's geometry model
  of the result's URDF: capsules, cylinders, boxes, spheres; any other geometry as its
  bounding box), posed by forward kinematics at each frame;
- the scene's obstacles (fixed) and objects: an object rests where the plan left it, rides
  with the hand frame during an action that carries it (its `placement_in_hand`), and is
  gone once removed (its position is NaN in those frames).

Frames sample the trajectory uniformly (cubic Hermite, `JointTrajectory.at`) at `fps`
(fewer for long plans: at most `MAX_FRAMES`). Poses are packed as little-endian float32
[x, y, z, qx, qy, qz, qw] per moving body per frame, base64-encoded.
"""

from __future__ import annotations

import base64
import math
from typing import Any

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm import Arm
from a2ml_tamp.outputs.result_arm import arm_of_result
from a2ml_tamp.scene import Pose
from a2ml_tamp.trajectory import JointTrajectory

DEFAULT_FPS = 25.0
MAX_FRAMES = 3000
ARM_COLOUR = "#9fb4c8"
TORSO_COLOUR = "#6f7f8f"
OBSTACLE_COLOUR = "#b08d66"
OBJECT_COLOURS = ("#e0793a", "#4aa35a", "#c94f7c", "#d8b43a", "#5a7fd6", "#8a5ac9")
_NAN_POSE = (math.nan,) * 7


def _geometry_shape(geometry: Any) -> dict[str, Any]:
    """A pinocchio collision geometry as viewer shape data (by its coal type's name and
    fields, without importing coal: scene/collision.py is its only importer)."""
    kind = type(geometry).__name__
    if kind == "Capsule":
        return {"shape": "capsule", "radius": geometry.radius, "length": 2 * geometry.halfLength}
    if kind == "Cylinder":
        return {"shape": "cylinder", "radius": geometry.radius, "length": 2 * geometry.halfLength}
    if kind == "Sphere":
        return {"shape": "sphere", "radius": geometry.radius}
    if kind == "Box":
        return {"shape": "box", "size": (2 * np.asarray(geometry.halfSide)).tolist()}
    geometry.computeLocalAABB()
    box = geometry.aabb_local
    return {
        "shape": "box",
        "size": (np.asarray(box.max_) - np.asarray(box.min_)).tolist(),
        "offset": (0.5 * (np.asarray(box.max_) + np.asarray(box.min_))).tolist(),
    }


def _scene_shape(body: dict[str, Any]) -> dict[str, Any]:
    shape = {"shape": body["shape"]}
    for field in ("size", "radius", "length"):
        if field in body:
            shape[field] = body[field]
    return shape


def _pose7(pose: Pose) -> tuple[float, ...]:
    return (*pose.position, *pose.quat_xyzw)


def _se3_pose7(placement: pin.SE3) -> tuple[float, ...]:
    return _pose7(Pose.from_rotation(placement.translation, placement.rotation))


def _pose_of(data: dict[str, Any]) -> Pose:
    return Pose(tuple(data["xyz"]), tuple(data["quat_xyzw"]))


def _frame_times(trajectory: JointTrajectory, fps: float) -> np.ndarray:
    duration = trajectory.duration
    if duration <= 0.0:
        return np.array([trajectory.t_start])
    count = min(MAX_FRAMES, max(2, math.ceil(duration * fps) + 1))
    return np.linspace(trajectory.t_start, trajectory.t_end, count)


class _ObjectTracks:
    """Where each scene object is at a time t (module docstring)."""

    def __init__(self, data: dict[str, Any]) -> None:
        scene = data["scene"]
        self.initial = {o["name"]: _pose_of(o["pose"]) for o in scene.get("objects", [])}
        self.held_at_start = set(scene.get("held", []))
        self.after = sorted(
            scene.get("object_poses", []), key=lambda e: (e["t"], e["after_action"])
        )
        self.actions = [
            (
                float(a["t_start"]),
                float(a["t_end"]),
                {c["object"]: _pose_of(c["placement_in_hand"]) for c in a.get("carried", [])},
            )
            for a in data["plan"]
        ]
        # an object held at the start: its scene pose is its placement in the hand frame,
        # which the first action carrying it states exactly
        self.start_placement = dict(self.initial)
        for name in self.held_at_start:
            for _, _, carried in self.actions:
                if name in carried:
                    self.start_placement[name] = carried[name]
                    break

    def pose(self, name: str, t: float, hand: Pose) -> tuple[float, ...]:
        """[x, y, z, qx, qy, qz, qw] of object `name` at time t [s], the hand frame at `hand`
        (base frame); NaN once the object is removed."""
        for t_start, t_end, carried in self.actions:
            if t_start <= t <= t_end and t_end > t_start and name in carried:
                return _pose7(hand @ carried[name])
        latest = None
        for entry in self.after:
            if entry["t"] <= t + 1e-9:
                latest = entry
        if latest is None:
            if name in self.held_at_start:
                return _pose7(hand @ self.start_placement[name])
            return _pose7(self.initial[name])
        if name not in latest["poses"]:
            return _NAN_POSE
        return _pose7(_pose_of(latest["poses"][name]))


def _arm_bodies(arm: Arm) -> tuple[list[dict[str, Any]], list[int]]:
    """Viewer bodies of the arm's collision shapes, and which of them move (geometry index)."""
    bodies, moving = [], []
    model = arm.collision_model
    for index, item in enumerate(model.geometryObjects):
        body = {"name": item.name, "kind": "arm", **_geometry_shape(item.geometry)}
        if item.parentJoint == 0:
            body["colour"] = TORSO_COLOUR
            body["pose"] = list(_se3_pose7(item.placement))
        else:
            body["colour"] = ARM_COLOUR
            moving.append(index)
        bodies.append(body)
    return bodies, moving


def _actions(data: dict[str, Any]) -> list[dict[str, Any]]:
    return [
        {
            "label": f"A{number}",
            "action": action["action"],
            "type": action.get("type"),
            "t_start": action["t_start"],
            "t_end": action["t_end"],
            "a2ml": action.get("a2ml", ""),
            "segments": [
                {
                    "backend": segment["backend"],
                    "status": segment.get("status", ""),
                    "a2ml": segment["a2ml"],
                    "t_start": segment["t_start"],
                    "t_end": segment["t_end"],
                }
                for segment in action.get("segments", [])
            ],
        }
        for number, action in enumerate(data["plan"], start=1)
    ]


def animation_payload(data: dict[str, Any], fps: float = DEFAULT_FPS) -> dict[str, Any]:
    """The viewer's data for plan result `data` (module docstring): `bodies` (shape, colour,
    and a fixed `pose` or a `track` column), `times` [s], `poses` (base64 float32, frames ×
    tracks × 7), `wrist` (the wrist centre W per frame, base frame, [m]), `actions`, `meta`."""
    arm = arm_of_result(data)
    trajectory = JointTrajectory(
        np.asarray(data["trajectory"]["t"], dtype=float),
        np.asarray(data["trajectory"]["q"], dtype=float),
        np.asarray(data["trajectory"]["qd"], dtype=float),
    )
    times = _frame_times(trajectory, fps)
    bodies, moving = _arm_bodies(arm)
    for track, body in enumerate(b for b in bodies if "pose" not in b):
        body["track"] = track
    bodies += _scene_bodies(data["scene"], len(moving))
    objects = [o["name"] for o in data["scene"].get("objects", [])]
    poses, wrist = _frames(arm, trajectory, times, moving, objects, _ObjectTracks(data))
    return {
        "meta": _meta(data, arm, trajectory),
        "bodies": bodies,
        "times": [round(float(t), 6) for t in times],
        "tracks": len(moving) + len(objects),
        "poses": base64.b64encode(poses.astype("<f4").tobytes()).decode("ascii"),
        "wrist": np.round(wrist, 5).reshape(-1).tolist(),
        "actions": _actions(data),
    }


def _scene_bodies(scene: dict[str, Any], first_track: int) -> list[dict[str, Any]]:
    """The scene's obstacles (a fixed pose) and objects (a track each, from `first_track`)."""
    bodies: list[dict[str, Any]] = []
    for obstacle in scene.get("obstacles", []):
        pose = list(_pose7(_pose_of(obstacle["pose"])))
        bodies.append(
            {"name": obstacle["name"], "kind": "obstacle", "colour": OBSTACLE_COLOUR,
             "pose": pose, **_scene_shape(obstacle)}
        )  # fmt: skip
    for k, item in enumerate(scene.get("objects", [])):
        bodies.append(
            {"name": item["name"], "kind": "object", "track": first_track + k,
             "colour": OBJECT_COLOURS[k % len(OBJECT_COLOURS)], **_scene_shape(item)}
        )  # fmt: skip
    return bodies


def _frames(
    arm: Arm,
    trajectory: JointTrajectory,
    times: np.ndarray,
    moving: list[int],
    objects: list[str],
    tracks: _ObjectTracks,
) -> tuple[np.ndarray, np.ndarray]:
    """Per frame: the pose (x, y, z, quaternion) of every moving arm body and object, and
    the wrist centre W."""
    geometry_data = arm.collision_model.createData()
    model_data = arm.model.createData()
    poses = np.empty((len(times), len(moving) + len(objects), 7), dtype=np.float32)
    wrist = np.empty((len(times), 3))
    for f, t in enumerate(times):
        q, _ = trajectory.at(float(t))
        pin.forwardKinematics(arm.model, model_data, q)
        pin.updateGeometryPlacements(arm.model, model_data, arm.collision_model, geometry_data)
        for column, index in enumerate(moving):
            poses[f, column] = _se3_pose7(geometry_data.oMg[index])
        arm_pose = arm.pose(q)
        hand = Pose.from_rotation(arm_pose.hand_position, arm_pose.hand_rotation)
        for k, name in enumerate(objects):
            poses[f, len(moving) + k] = tracks.pose(name, float(t), hand)
        wrist[f] = arm_pose.wrist
    return poses, wrist


def _meta(data: dict[str, Any], arm: Arm, trajectory: JointTrajectory) -> dict[str, Any]:
    """What the viewer's header shows: robot, status, task, duration, verification."""
    verification = data.get("verification", {})
    return {
        "robot": data["robot"]["name"],
        "status": data["status"],
        "message": data.get("message", ""),
        "domain": data.get("domain", ""),
        "problem": data.get("problem", ""),
        "duration": trajectory.duration,
        "t_start": trajectory.t_start,
        "verified": bool(verification.get("ok", False)),
        "min_clearance": verification.get("min_clearance"),
        "shoulder_centre": list(map(float, arm.shoulder_centre)),
    }
