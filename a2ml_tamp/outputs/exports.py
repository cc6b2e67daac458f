"""Exports of a plan result: the JSON itself, CSV, and a ROS-style joint trajectory.

- "json": the plan result itself, as is (validated against plan_result.schema.json first).
- "csv": one row per trajectory sample, with the header `t,q1,…,q7,qd1,…,qd7`: t [s] from
  the task's start, q [rad], qd [rad/s] in the robot's joint order (`robot.joint_names`).
- "ros": the fields of a `trajectory_msgs/JointTrajectory` as JSON: `header.frame_id` (the
  robot's base frame), `joint_names`, and `points`, each with `positions` [rad],
  `velocities` [rad/s], empty `accelerations` and `effort`, and `time_from_start`
  {secs, nsecs} (ROS 1 duration fields; 0 <= nsecs < 10⁹).
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any

from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.outputs.result import dumps, validate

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
    for t, q, qd in zip(trajectory["t"], trajectory["q"], trajectory["qd"], strict=True):
        if not (math.isfinite(t) and t >= 0.0):
            raise A2mlError(f"a trajectory time must be finite and non-negative, got {t!r}")
        points.append(
            {
                "positions": [float(v) for v in q],
                "velocities": [float(v) for v in qd],
                "accelerations": [],
                "effort": [],
                "time_from_start": _duration(t),
            }
        )
    return {
        "header": {"frame_id": robot.get("base_frame", ""), "stamp": {"secs": 0, "nsecs": 0}},
        "joint_names": list(robot["joint_names"]),
        "points": points,
    }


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
