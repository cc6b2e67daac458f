"""A recorded joint trajectory of a 7-DoF arm, read from any of the project's export formats.

- a plan result JSON (`a2ml_tamp.outputs.result`): `trajectory.{t, q}` and `robot.name`;
- the CSV export (`a2ml_tamp.outputs.exports`): header `t,q1,…,q7[,qd1,…,qd7]`, one row a
  sample; extra columns after q7 are ignored;
- a ROS-style joint trajectory JSON (`trajectory_msgs/JointTrajectory` fields):
  `joint_names`, `points[i].positions` and `points[i].time_from_start` ({secs, nsecs} or
  {sec, nanosec} or a number of seconds).

Only positions are read: velocities are recomputed from the smoothed positions
(`a2ml_tamp.transfer.series`), so recordings without velocities (or with noisy ones) work
alike. Bad input raises InputError naming the file, line or field.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from a2ml_tamp.errors import InputError, Location

DOF = 7
MIN_SAMPLES = 5


@dataclass(frozen=True, eq=False)
class Recording:
    """Joint positions q [rad] (N×7) at times t [s] (strictly increasing), in the arm's joint
    order; `robot`: the arm the recording names (plan results do), else None;
    `robot_data`: a plan result's whole robot section (its URDF, frames, hand axes), from
    which the arm can be rebuilt (`a2ml_tamp.outputs.result_arm`), else None."""

    t: np.ndarray
    q: np.ndarray
    source: str = "<recording>"
    robot: str | None = None
    joint_names: tuple[str, ...] = ()
    robot_data: dict[str, Any] | None = None

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float)
        q = np.asarray(self.q, dtype=float)
        where = Location(self.source)
        if t.ndim != 1 or q.shape != (len(t), DOF):
            raise InputError(
                f"a recording needs N times and N×{DOF} joint positions, got {t.shape} and "
                f"{q.shape}",
                where,
            )
        if len(t) < MIN_SAMPLES:
            raise InputError(
                f"a recording needs at least {MIN_SAMPLES} samples, got {len(t)}", where
            )
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q))):
            raise InputError("the recording holds a value that is not a finite number", where)
        steps = np.diff(t)
        if np.any(steps <= 0.0):
            index = int(np.argmax(steps <= 0.0)) + 1
            raise InputError(
                f"the times must increase strictly; sample {index} is at {t[index]!r} s after "
                f"{t[index - 1]!r} s",
                Location(self.source, field=f"t[{index}]"),
            )
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "q", q)

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    def resampled(self, dt: float) -> Recording:
        """The recording on a uniform grid of step dt [s] from its first time (linear
        interpolation per joint: enough for the smoothing that follows)."""
        times = np.arange(self.t[0], self.t[-1] + 0.5 * dt, dt)
        times = times[times <= self.t[-1] + 1e-12]
        q = np.column_stack([np.interp(times, self.t, self.q[:, j]) for j in range(DOF)])
        return Recording(times, q, self.source, self.robot, self.joint_names, self.robot_data)

    def in_joint_order(self, names: tuple[str, ...]) -> Recording:
        """The recording with its columns in the order of `names` (an arm's joints): as it
        is when it names no joints; reordered when it names the same joints in another
        order (a ROS trajectory may); InputError when it names other joints."""
        if not self.joint_names or tuple(self.joint_names) == tuple(names):
            return self
        if sorted(self.joint_names) != sorted(names):
            raise InputError(
                f"the recording's joints ({', '.join(self.joint_names)}) are not the arm's "
                f"({', '.join(names)})",
                Location(self.source, field="joint_names"),
            )
        order = [self.joint_names.index(name) for name in names]
        return Recording(
            self.t, self.q[:, order], self.source, self.robot, tuple(names), self.robot_data
        )

    def with_noise(self, sigma: float, seed: int = 0) -> Recording:
        """The recording with Gaussian noise of standard deviation sigma [rad] on every q."""
        rng = np.random.default_rng(seed)
        noisy = self.q + rng.normal(0.0, sigma, self.q.shape)
        return Recording(self.t, noisy, self.source, self.robot, self.joint_names, self.robot_data)


def read_recording(path: str | Path) -> Recording:
    """The recording in `path`: a plan result JSON, a ROS-style joint trajectory JSON, or a
    CSV export (module docstring). Raises InputError naming the place of bad input."""
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("file not found", Location(source)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the file: {exc}", Location(source)) from None
    if path.suffix.lower() == ".csv" or not text.lstrip().startswith(("{", "[")):
        return _from_csv(text, source)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"not JSON: {exc.msg}", Location(source, exc.lineno, exc.colno)) from None
    return recording_from_data(data, source)


def recording_from_data(data: Any, source: str = "<recording>") -> Recording:
    """A recording from JSON data: a plan result or a ROS-style joint trajectory."""
    if not isinstance(data, dict):
        raise InputError("a recording is a JSON object (a plan result or a ROS trajectory)")
    if "points" in data:
        return _from_ros(data, source)
    if "trajectory" in data:
        return _from_plan_result(data, source)
    raise InputError(
        "neither a plan result (no 'trajectory') nor a ROS-style joint trajectory (no 'points')",
        Location(source),
    )


def _numbers(value: Any, length: int, source: str, field: str) -> list[float]:
    if not isinstance(value, list) or len(value) != length:
        raise InputError(
            f"expected a list of {length} numbers, got {value!r:.60}", _at(source, field)
        )
    out = []
    for item in value:
        if isinstance(item, bool) or not isinstance(item, (int, float)):
            raise InputError(f"{item!r} is not a number", _at(source, field))
        out.append(float(item))
    return out


def _at(source: str, field: str) -> Location:
    return Location(source, field=field)


def _from_plan_result(data: dict[str, Any], source: str) -> Recording:
    trajectory = data["trajectory"]
    if not isinstance(trajectory, dict):
        raise InputError("'trajectory' must be an object with t and q", _at(source, "trajectory"))
    times, rows = trajectory.get("t"), trajectory.get("q")
    if not isinstance(times, list) or not isinstance(rows, list) or len(times) != len(rows):
        raise InputError(
            "'trajectory' needs lists t and q of the same length", _at(source, "trajectory")
        )
    t = [_numbers([v], 1, source, f"trajectory.t.{i}")[0] for i, v in enumerate(times)]
    q = [_numbers(row, DOF, source, f"trajectory.q.{i}") for i, row in enumerate(rows)]
    robot = data.get("robot")
    name = robot.get("name") if isinstance(robot, dict) else None
    joints = robot.get("joint_names", ()) if isinstance(robot, dict) else ()
    return Recording(
        np.array(t),
        np.array(q).reshape(-1, DOF),
        source,
        name if isinstance(name, str) else None,
        tuple(str(j) for j in joints),
        dict(robot) if isinstance(robot, dict) and "urdf" in robot else None,
    )


def _seconds(value: Any, source: str, field: str) -> float:
    if isinstance(value, dict):
        secs = value.get("secs", value.get("sec"))
        nsecs = value.get("nsecs", value.get("nanosec", 0))
        if not (
            isinstance(secs, int)
            and isinstance(nsecs, int)
            and not isinstance(secs, bool)
            and not isinstance(nsecs, bool)
        ):
            raise InputError(
                "time_from_start needs integer secs and nsecs (or sec and nanosec)",
                _at(source, field),
            )
        return float(secs) + float(nsecs) * 1e-9
    if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
        return float(value)
    raise InputError(f"time_from_start {value!r:.40} is not a duration", _at(source, field))


def _from_ros(data: dict[str, Any], source: str) -> Recording:
    points = data["points"]
    if not isinstance(points, list):
        raise InputError("'points' must be a list", _at(source, "points"))
    t, q = [], []
    for i, point in enumerate(points):
        if not isinstance(point, dict):
            raise InputError("a point is an object", _at(source, f"points.{i}"))
        q.append(_numbers(point.get("positions"), DOF, source, f"points.{i}.positions"))
        t.append(_seconds(point.get("time_from_start"), source, f"points.{i}.time_from_start"))
    names = data.get("joint_names", ())
    if not isinstance(names, list) or (names and len(names) != DOF):
        raise InputError(f"'joint_names' must list {DOF} joints", _at(source, "joint_names"))
    return Recording(np.array(t), np.array(q).reshape(-1, DOF), source, None, tuple(names))


def _from_csv(text: str, source: str) -> Recording:
    reader = csv.reader(text.splitlines())
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise InputError("the CSV file is empty", Location(source, 1)) from None
    expected = ["t", *(f"q{i + 1}" for i in range(DOF))]
    if header[: DOF + 1] != expected:
        raise InputError(
            f"a recording CSV starts with the columns {','.join(expected)}, got "
            f"{','.join(header[: DOF + 1])}",
            Location(source, 1),
        )
    t, q = [], []
    for line, row in enumerate(reader, start=2):
        if not row or all(not cell.strip() for cell in row):
            continue
        if len(row) < DOF + 1:
            raise InputError(
                f"expected at least {DOF + 1} values, got {len(row)}", Location(source, line)
            )
        try:
            values = [float(cell) for cell in row[: DOF + 1]]
        except ValueError:
            raise InputError("not a number in the row", Location(source, line)) from None
        t.append(values[0])
        q.append(values[1:])
    if not t:
        raise InputError("the CSV file has no samples", Location(source, 2))
    return Recording(np.array(t), np.array(q), source)
