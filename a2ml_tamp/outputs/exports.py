"""Exports of a plan result: the JSON itself, CSV, and a ROS-style joint trajectory.

- "json": the plan result itself, as is (validated against plan_result.schema.json first).
- "csv": one row per trajectory sample, with the header `t,q1,…,q7,qd1,…,qd7`: t [s] from
  the task's start, q [rad], qd [rad/s] in the robot's joint order (`robot.joint_names`).
- "ros": the fields of a `trajectory_msgs/JointTrajectory` as JSON: `header.frame_id` (the
  robot's base frame), `joint_names`, and `points`, each with `positions` [rad],
  `velocities` [rad/s], `accelerations` [rad/s²] (the trajectory's cubic Hermite curve at
  the sample: the mean of its two sides, where q̈ may jump), empty `effort`, and
  `time_from_start` {secs, nsecs} (ROS 1 duration fields; 0 <= nsecs < 10⁹); beside them
  `joint_limits`, per joint name as in MoveIt's joint_limits.yaml: `min_position`,
  `max_position` [rad], `max_velocity` [rad/s], `max_acceleration` [rad/s²] and, when the
  robot has one, `max_jerk` [rad/s³].
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.outputs.result import dumps, validate
from a2ml_tamp.trajectory import hermite_accelerations

FORMATS = ("json", "csv", "ros")


def csv_text(data: dict[str, Any]) -> str:
    """The trajectory of plan result `data` as CSV text (module docstring)."""
    trajectory = data["trajectory"]
    dof = len(data["robot"]["joint_names"])
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["t", *(f"q{i + 1}" for i in range(dof)), *(f"qd{i + 1}" for i in range(dof))])
    for t, q, qd in zip(trajectory["t"], trajectory["q"], trajectory["qd"], strict=True):
        writer.writerow([_number(t), *map(_number, q), *map(_number, qd)])
    return buffer.getvalue()


def _number(value: float) -> str:
    return repr(float(value))


def _duration(seconds: float) -> dict[str, int]:
    """{secs, nsecs} of a non-negative time [s], rounded to the nanosecond."""
    total = round(float(seconds) * 1e9)
    secs, nsecs = divmod(total, 1_000_000_000)
    return {"secs": int(secs), "nsecs": int(nsecs)}


def ros_trajectory(data: dict[str, Any]) -> dict[str, Any]:
    """The trajectory of plan result `data` as a ROS-style JointTrajectory (module docstring)."""
    trajectory = data["trajectory"]
    robot = data["robot"]
    points = []
    accelerations = _sample_accelerations(trajectory)
    for t, q, qd, qdd in zip(
        trajectory["t"], trajectory["q"], trajectory["qd"], accelerations, strict=True
    ):
        if not (math.isfinite(t) and t >= 0.0):
            raise A2mlError(f"a trajectory time must be finite and non-negative, got {t!r}")
        points.append(
            {
                "positions": [float(v) for v in q],
                "velocities": [float(v) for v in qd],
                "accelerations": [float(v) for v in qdd],
                "effort": [],
                "time_from_start": _duration(t),
            }
        )
    return {
        "header": {"frame_id": robot.get("base_frame", ""), "stamp": {"secs": 0, "nsecs": 0}},
        "joint_names": list(robot["joint_names"]),
        "points": points,
        "joint_limits": _joint_limits(robot),
    }


def _sample_accelerations(trajectory: dict[str, Any]) -> list[list[float]]:
    """q̈ [rad/s²] of the cubic Hermite curve at each sample (the mean of both sides)."""
    t = np.asarray(trajectory["t"], dtype=float)
    q = np.asarray(trajectory["q"], dtype=float)
    qd = np.asarray(trajectory["qd"], dtype=float)
    if len(t) < 2:
        return np.zeros_like(q).tolist()
    ends = hermite_accelerations(t, q, qd)
    start, end = ends[:, 0], ends[:, 1]
    samples = np.empty_like(q)
    samples[0], samples[-1] = start[0], end[-1]
    samples[1:-1] = 0.5 * (end[:-1] + start[1:])
    return samples.tolist()


def _joint_limits(robot: dict[str, Any]) -> dict[str, dict[str, float]]:
    """Per joint: the limits the trajectory was planned and validated within."""
    limits: dict[str, dict[str, float]] = {}
    jerk = robot.get("jerk_limit")
    for i, name in enumerate(robot["joint_names"]):
        entry = {
            "min_position": float(robot["lower"][i]),
            "max_position": float(robot["upper"][i]),
            "max_velocity": float(robot["velocity_limit"][i]),
        }
        if robot.get("acceleration_limit") is not None:
            entry["max_acceleration"] = float(robot["acceleration_limit"][i])
        if jerk is not None:
            entry["max_jerk"] = float(jerk[i])
        limits[name] = entry
    return limits


def write_export(data: dict[str, Any], path: Path, fmt: str = "json") -> None:
    """Write the plan result `data` to `path` as `fmt` ("json", "csv" or "ros")."""
    if fmt not in FORMATS:
        raise UnknownNameError("export format", fmt, FORMATS)
    validate(data)
    if fmt == "json":
        text = dumps(data)
    elif fmt == "csv":
        text = csv_text(data)
    else:
        text = json.dumps(ros_trajectory(data), indent=1) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
