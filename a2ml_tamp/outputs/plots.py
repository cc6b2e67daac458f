"""PNG plots of a plan result (matplotlib, no pyplot state: safe in a server's threads).

`write_plots(data, directory)` writes, from the result JSON alone:

- `joints.png` — every joint's angle [deg] over the task with its position limits (dashed)
  and the action boundaries (shaded spans, labelled A1, A2, …), as the paper's fig. 13 d–e;
- `joint_velocities.png` — every joint's velocity [deg/s] with its velocity limits;
- `joint_accelerations.png` — every joint's acceleration [deg/s²] on the trajectory's own
  interpolation (the cubic Hermite curve's q̈, linear on each sample interval and drawn
  exactly so: both ends of every interval) with its acceleration limits;
- `swivel_elbow.png` — the swivel angle θ_sw and the elbow angle α [deg] over the task;
- `wrist_path.png` — the wrist centre's path P_w in 3D (relative to the shoulder centre S,
  base frame), coloured by action, with each segment's reference: the eq. 9 line of its P_w
  primitive (dashed), or, for a segment without one, the straight line from where its
  wrist started to where it ended (dotted);
- `speed_profiles.png` — one panel per geometric action: the speeds of its segments'
  moving primitives — |P_w'| [m/s] on the left axis, the angular speeds |O_w'|, |O_s'|,
  |θ_sw'|, |θ_e'| [rad/s] on the right — measured along the executed trajectory (solid)
  against eq. 9's bell (D/T)(1 − cos 2πt/T) of each primitive (wide, dashed), every
  other segment shaded.
  Not written when the plan has no geometric action.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from a2ml_tamp.motion.kinematic_series import KinematicSeries, kinematic_series
from a2ml_tamp.outputs.reference import bell_speed
from a2ml_tamp.outputs.result_arm import arm_of_result
from a2ml_tamp.trajectory import JointTrajectory, hermite_accelerations

DPI = 110
VARIABLE_COLOURS = {
    "Pw": "tab:blue",
    "Ow": "tab:orange",
    "theta_sw": "tab:green",
    "Os": "tab:red",
    "theta_e": "tab:purple",
}
VARIABLE_LABELS = {
    "Pw": "|P_w'| [m/s]",
    "Ow": "|O_w'| [rad/s]",
    "theta_sw": "|θ_sw'| [rad/s]",
    "Os": "|O_s'| [rad/s]",
    "theta_e": "|θ_e'| [rad/s]",
}
_MOVING = 1e-9  # [m or rad] a primitive moving less than this is a hold


def _trajectory(data: dict[str, Any]) -> JointTrajectory:
    trajectory = data["trajectory"]
    return JointTrajectory(
        np.asarray(trajectory["t"], dtype=float),
        np.asarray(trajectory["q"], dtype=float),
        np.asarray(trajectory["qd"], dtype=float),
    )


def _geometric_actions(data: dict[str, Any]) -> list[tuple[int, dict[str, Any]]]:
    return [
        (number, action)
        for number, action in enumerate(data["plan"], start=1)
        if action.get("segments") and action["t_end"] > action["t_start"]
    ]


def _mark_actions(ax: Axes, data: dict[str, Any], label: bool) -> None:
    """Shade every other action's span and label each action A1, A2, … at the top."""
    for number, action in _geometric_actions(data):
        t0, t1 = action["t_start"], action["t_end"]
        if number % 2 == 0:
            ax.axvspan(t0, t1, color="0.93", zorder=0)
        ax.axvline(t0, color="0.6", lw=0.6, zorder=1)
        if label:
            ax.text(
                0.5 * (t0 + t1),
                1.02,
                f"A{number}",
                transform=ax.get_xaxis_transform(),
                ha="center",
                va="bottom",
                fontsize=7,
            )


def _title(data: dict[str, Any]) -> str:
    name = data["robot"]["name"]
    task = "/".join(p for p in (data.get("domain", ""), data.get("problem", "")) if p)
    return f"{name} — {task} ({data['status']})" if task else f"{name} ({data['status']})"


def _save(fig: Figure, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    return path


def _joint_grid(
    data: dict[str, Any],
    values: np.ndarray,
    t: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    unit: str,
    suptitle: str,
) -> Figure:
    names = data["robot"]["joint_names"]
    fig = Figure(figsize=(10, 11))
    fig.subplots_adjust(left=0.11, right=0.98, top=0.94, bottom=0.05, hspace=0.12)
    axes = fig.subplots(len(names), 1, sharex=True)
    for i, (ax, name) in enumerate(zip(axes, names, strict=True)):
        ax.plot(t, values[:, i], color="tab:blue", lw=1.4)
        ax.axhline(lower[i], color="tab:red", ls="--", lw=0.9)
        ax.axhline(upper[i], color="tab:red", ls="--", lw=0.9)
        span = upper[i] - lower[i]
        ax.set_ylim(lower[i] - 0.08 * span, upper[i] + 0.08 * span)
        ax.set_ylabel(f"{name}\n[{unit}]", fontsize=8)
        ax.tick_params(labelsize=7)
        _mark_actions(ax, data, label=i == 0)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(suptitle, fontsize=10)
    return fig


def plot_joints(data: dict[str, Any], path: Path) -> Path:
    """`joints.png`: joint angles with limits and action boundaries (module docstring)."""
    trajectory = data["trajectory"]
    q = np.degrees(np.asarray(trajectory["q"], dtype=float))
    lower = np.degrees(np.asarray(data["robot"]["lower"], dtype=float))
    upper = np.degrees(np.asarray(data["robot"]["upper"], dtype=float))
    title = f"Joint trajectories, limits dashed — {_title(data)}"
    fig = _joint_grid(data, q, np.asarray(trajectory["t"]), lower, upper, "deg", title)
    return _save(fig, path)


def plot_joint_velocities(data: dict[str, Any], path: Path) -> Path:
    """`joint_velocities.png`: joint velocities with their limits (module docstring)."""
    trajectory = data["trajectory"]
    qd = np.degrees(np.asarray(trajectory["qd"], dtype=float))
    limit = np.degrees(np.asarray(data["robot"]["velocity_limit"], dtype=float))
    title = f"Joint velocities, limits dashed — {_title(data)}"
    fig = _joint_grid(data, qd, np.asarray(trajectory["t"]), -limit, limit, "deg/s", title)
    return _save(fig, path)


def _accelerations(trajectory: JointTrajectory) -> tuple[np.ndarray, np.ndarray]:
    """(t, q̈) at both ends of every sample interval, in time order (t repeats at each inner
    sample, where q̈ may jump): (2K,), (2K, n)."""
    t = trajectory.t
    if len(t) < 2:
        return t.copy(), np.zeros_like(trajectory.q)
    ends = hermite_accelerations(t, trajectory.q, trajectory.qd)
    times = np.column_stack([t[:-1], t[1:]]).reshape(-1)
    return times, ends.reshape(-1, trajectory.dof)


def plot_joint_accelerations(data: dict[str, Any], path: Path) -> Path:
    """`joint_accelerations.png`: joint accelerations with their limits (module docstring)."""
    times, values = _accelerations(_trajectory(data))
    robot = data["robot"]
    limits = robot.get("acceleration_limit")
    if limits is None:  # a result written before acceleration limits existed
        limits = np.max(np.abs(values), axis=0) if len(values) else np.ones(7)
    limit = np.degrees(np.asarray(limits, dtype=float))
    title = f"Joint accelerations, limits dashed — {_title(data)}"
    fig = _joint_grid(data, np.degrees(values), times, -limit, limit, "deg/s²", title)
    return _save(fig, path)


def plot_swivel_elbow(data: dict[str, Any], series: KinematicSeries, path: Path) -> Path:
    """`swivel_elbow.png`: θ_sw and α over time (module docstring)."""
    fig = Figure(figsize=(10, 5.5), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    top.plot(series.t, np.degrees(series.theta_sw), color="tab:green", lw=1.5)
    top.set_ylabel("swivel angle θ_sw [deg]")
    bottom.plot(series.t, np.degrees(series.alpha), color="tab:purple", lw=1.5)
    bottom.set_ylabel("elbow angle α [deg]")
    bottom.set_xlabel("t [s]")
    for ax in (top, bottom):
        _mark_actions(ax, data, label=ax is top)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Swivel and elbow angles — {_title(data)}", fontsize=10)
    return _save(fig, path)


def _segment_line(series: KinematicSeries, segment: dict[str, Any]) -> tuple[np.ndarray, str]:
    """The reference line of a segment's wrist: its P_w primitive's, else start → end."""
    for primitive in segment["reference"]["primitives"]:
        if primitive["variable"] == "Pw":
            return np.array([primitive["start"], primitive["end"]]), "--"
    inside = (series.t >= segment["t_start"] - 1e-9) & (series.t <= segment["t_end"] + 1e-9)
    points = series.P_w[inside]
    if len(points) == 0:
        return np.empty((0, 3)), ":"
    return np.array([points[0], points[-1]]), ":"


def plot_wrist_path(data: dict[str, Any], series: KinematicSeries, path: Path) -> Path:
    """`wrist_path.png`: the wrist path in 3D with the segments' references."""
    fig = Figure(figsize=(8, 7), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    colours = matplotlib.colormaps["tab10"]
    drawn_reference = {"--": False, ":": False}
    for k, (number, action) in enumerate(_geometric_actions(data)):
        inside = (series.t >= action["t_start"] - 1e-9) & (series.t <= action["t_end"] + 1e-9)
        points = series.P_w[inside]
        ax.plot(*points.T, color=colours(k % 10), lw=2.0, label=f"A{number} {action['action']}")
        for segment in action["segments"]:
            line, style = _segment_line(series, segment)
            if len(line):
                name = "P_w reference (eq. 9)" if style == "--" else "segment start → end"
                ax.plot(
                    *line.T,
                    color="black",
                    ls=style,
                    lw=1.0,
                    label=None if drawn_reference[style] else name,
                )
                drawn_reference[style] = True
    if not _geometric_actions(data):
        ax.plot(*series.P_w.T, color="tab:blue", lw=2.0, label="wrist centre")
    ax.scatter(*series.P_w[0], color="green", s=30, label="start")
    ax.scatter(*series.P_w[-1], color="red", s=30, label="end")
    low, high = series.P_w.min(axis=0), series.P_w.max(axis=0)
    centre, half = 0.5 * (low + high), 0.55 * max(float(np.max(high - low)), 0.1)
    if np.all(np.abs(centre) <= half):
        ax.scatter(0, 0, 0, color="black", marker="x", s=40, label="shoulder centre S")
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"Wrist centre P_w (relative to S, base frame) — {_title(data)}", fontsize=9)
    return _save(fig, path)


def _speed_panel(ax: Axes, data: dict[str, Any], action: dict[str, Any], series: Any) -> None:
    right = ax.twinx()
    inside = (series.t >= action["t_start"] - 1e-9) & (series.t <= action["t_end"] + 1e-9)
    t = series.t[inside]
    shown: set[str] = set()
    for index, segment in enumerate(action["segments"]):
        t0, t1 = segment["t_start"], segment["t_end"]
        if index % 2 == 1:
            ax.axvspan(t0, t1, color="0.93", zorder=0)
        for primitive in segment["reference"]["primitives"]:
            symbol = primitive["variable"]
            if primitive["distance"] <= _MOVING:
                continue
            target = ax if symbol == "Pw" else right
            grid = np.linspace(0.0, primitive["duration"], 100)
            target.plot(
                t0 + grid,
                bell_speed(grid, primitive["distance"], primitive["duration"]),
                color=VARIABLE_COLOURS[symbol],
                ls="--",
                lw=4.0,
                alpha=0.35,
                label=None if symbol in shown else f"eq. 9 reference of {symbol}",
            )
            shown.add(symbol)
    for symbol in sorted(shown):
        target = ax if symbol == "Pw" else right
        target.plot(
            t,
            series.speed(symbol)[inside],
            color=VARIABLE_COLOURS[symbol],
            lw=1.6,
            label=VARIABLE_LABELS[symbol],
        )
    ax.set_ylabel("wrist speed [m/s]", fontsize=8)
    ax.set_ylim(bottom=0.0)
    ax.tick_params(labelsize=7)
    if shown - {"Pw"}:
        right.set_ylabel("angular speed [rad/s]", fontsize=8)
        right.set_ylim(bottom=0.0)
        right.tick_params(labelsize=7)
    else:
        right.set_axis_off()
    if "Pw" not in shown:
        ax.set_yticks([])
        ax.set_ylabel("")
    handles = ax.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    if handles:
        ax.legend(handles=handles, fontsize=7, loc="upper right")


def plot_speed_profiles(data: dict[str, Any], series: KinematicSeries, path: Path) -> Path | None:
    """`speed_profiles.png`: measured speeds against eq. 9's bells, one panel per action."""
    actions = _geometric_actions(data)
    if not actions:
        return None
    columns = 1 if len(actions) == 1 else 2
    rows = math.ceil(len(actions) / columns)
    fig = Figure(figsize=(6.5 * columns, 3.0 * rows + 0.6), layout="constrained")
    axes = np.atleast_1d(fig.subplots(rows, columns, squeeze=False)).reshape(-1)
    for ax, (number, action) in zip(axes, actions, strict=False):
        _speed_panel(ax, data, action, series)
        ax.set_title(f"A{number} {action['action']} (type {action['type']})", fontsize=9)
        ax.set_xlabel("t [s]", fontsize=8)
    for ax in axes[len(actions) :]:
        ax.set_visible(False)
    fig.suptitle(
        f"Speed profiles: measured (solid) vs eq. 9 bells (wide, dashed) — {_title(data)}",
        fontsize=10,
    )
    return _save(fig, path)


def write_plots(data: dict[str, Any], directory: Path) -> list[Path]:
    """Write the plots of plan result `data` into `directory` (created if missing); returns
    the files written (module docstring)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    arm = arm_of_result(data)
    series = kinematic_series(arm, _trajectory(data))
    written = [
        plot_joints(data, directory / "joints.png"),
        plot_joint_velocities(data, directory / "joint_velocities.png"),
        plot_joint_accelerations(data, directory / "joint_accelerations.png"),
        plot_swivel_elbow(data, series, directory / "swivel_elbow.png"),
        plot_wrist_path(data, series, directory / "wrist_path.png"),
    ]
    speeds = plot_speed_profiles(data, series, directory / "speed_profiles.png")
    if speeds is not None:
        written.append(speeds)
    return written
