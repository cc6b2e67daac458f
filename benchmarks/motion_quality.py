"""Motion quality of every shipped problem on every shipped arm with a problem set-up (COMAN,
Centauro, the human arm): could the result be sent to
a real robot? Run: `python benchmarks/motion_quality.py [--robot NAME...] [--problem D/P...]
[--json FILE]` (or as the `motion` suite of run.py).

Per (problem, robot), one solve (seed 0) with the problem's own scene and the robot given:

- status and solve time [s] (`solve`'s wall time, decomposition and smoothing included);
- max |q̈| [rad/s²] of the executed trajectory, twice: by finite differences of the result's
  samples (Δq̇/Δt between consecutive samples) and exactly on its own interpolation (the
  cubic Hermite curve's q̈ is linear on each sample interval, so its extremes are at the
  interval ends); and the largest ratio to the arm's acceleration limits (of the exact one);
- max velocity ratio (|q̇| / limit, the validator's);
- per segment (the segment's own trajectory, rest to rest): the wrist-speed peaks by the
  likeness rule, counted per movement (the segment split at its internal rests, the via
  stops: `motion.movements.movement_bounds`; the most peaks of one movement; prominence
  ≥ 5 % of that movement's maximum; a wrist that never reaches 5 mm/s in a movement is
  held there, no peak: `motion.movements.HELD_SPEED`), and its via stops (movements − 1);
  "multi-peaked" counts segments with more than one, "worst" is the most peaks of one
  segment; the same for the segment's goal-directed
  variables (eq. 9 gives each one bell: a segment counts when any has more than one); and
  the wrist count without the held floor (the rule the "before" figures were measured by);
- thrashing segments: joint path ∫|q̇|dt > 5 × the straight joint distance |q_end − q_start|
  + 1 rad;
- the median over the segments of the wrist's normalised jerk (Hogan & Sternad; eq. 9's bell
  19.74, minimum jerk 18.97) and the trajectory's duration [s];
- the time the smoothing took (`stats["smoothing"]["seconds"]` of the RRT segments: spline,
  A²ML path, via states, state checks, bell timing; and `stats["a2ml_path"]["seconds"]` of
  the QP segments rebuilt as the A²ML path through their own path, or tried) and its share
  of the solve time.

The "before" figures (this script on the tree before acceleration limits, smoothing and the
thrashing checks) are kept in benchmarks/motion_quality_before.json; the suite prints both.
The rows before the RRT's A²ML corridor path (goal variables moved in step, one bell each)
are kept in benchmarks/motion_quality_before_corridor.json; the suite compares their
goal-variable peaks by solver and the pairs solved.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import harness

from a2ml_tamp.trajectory import hermite_accelerations

ROBOTS = ("coman_right_arm", "centauro_right_arm", "human_right_arm")
PROBLEMS = (
    "push_box/paper_task",
    "push_box/one_box",
    "push_box/boxes_swapped",
    "shelf_pick_place/cup_to_shelf",
    "shelf_pick_place/swap",
    "wave_and_point/one_visitor",
    "wave_and_point/two_visitors",
)
OTHER_PAIRS = (
    *(
        (problem, "human_model_right_arm")
        for problem in (
            "push_box/paper_task",
            "push_box/one_box",
            "push_box/boxes_swapped",
            "shelf_pick_place/cup_to_shelf",
            "shelf_pick_place/swap",
        )
    ),
    *(
        (problem, "talos_right_arm")
        for problem in ("push_box/one_box", "push_box/boxes_swapped", "wave_and_point/one_visitor")
    ),
    *(
        (problem, "g1_right_arm")
        for problem in (
            "push_box/paper_task",
            "push_box/one_box",
            "wave_and_point/one_visitor",
            "wave_and_point/two_visitors",
        )
    ),
    *(
        (problem, "panda_arm")
        for problem in (
            "push_box/paper_task",
            "push_box/one_box",
            "push_box/boxes_swapped",
            "wave_and_point/one_visitor",
            "wave_and_point/two_visitors",
        )
    ),
)
"""The other shipped robots' (problem, robot) pairs that solve (the real-robots suite's table
of shipped problems: the human model, TALOS, the G1, the Panda), measured alike and shown
apart. (The G1's push_box/boxes_swapped ends in a geometric failure, and the shelf scenes'
start configuration collides with its table; iCub, Romeo and the simple humanoid solve none
of the shipped problems, sized for COMAN's reach and larger.)"""
OTHERS = Path(__file__).resolve().parent / "motion_quality_other_robots.json"
BEFORE = Path(__file__).resolve().parent / "motion_quality_before.json"
AFTER = Path(__file__).resolve().parent / "motion_quality_after.json"
BEFORE_CORRIDOR = Path(__file__).resolve().parent / "motion_quality_before_corridor.json"
"""This script's rows on the tree before the RRT's A²ML corridor path (commit 285b782)."""
THRASH_FACTOR, THRASH_SLACK = 5.0, 1.0  # the measure: > 5 × straight + 1 rad
TIMEOUT_S = 120.0


FIGURE = Path(__file__).resolve().parent / "figures" / "motion_limits.png"
OTHERS_FIGURE = FIGURE.with_name("motion_limits_other_robots.png")
CURVES: dict[str, dict[str, np.ndarray]] = {}
"""Per (problem @ robot) of the last `measure`s: the ratios to the limits over time, for
`plot_limits` (kept out of the rows: the JSON stays small)."""


def limit_curves(arm: Any, traj: Any, steps: Any) -> dict[str, np.ndarray]:
    """The trajectory's highest |q̇_i| / q̇max_i at each sample and highest |q̈_i| / q̈max_i of
    its own cubic Hermite curve at both ends of each interval (on an interval q̈ is linear,
    so these are its extremes), and the times the segments start."""
    t = np.asarray(traj.t)
    velocity = np.max(np.abs(np.asarray(traj.qd)) / np.asarray(arm.velocity_limit), axis=1)
    exact = np.abs(hermite_accelerations(t, traj.q, traj.qd)) / np.asarray(arm.acceleration_limit)
    starts = [
        step.t_start + record.t_start
        for step in steps
        if step.result is not None
        for record in step.result.segments
    ]
    return {
        "t": t,
        "velocity": velocity,
        "t_acceleration": np.column_stack([t[:-1], t[1:]]).ravel(),
        "acceleration": np.max(exact, axis=2).ravel(),
        "starts": np.asarray(starts, dtype=float),
    }


def plot_limits(
    curves: dict[str, dict[str, np.ndarray]],
    path: Path,
    robots: tuple[str, ...] = ROBOTS,
    problems: tuple[str, ...] = PROBLEMS,
) -> Path | None:
    """One panel per (problem, robot) of `problems` × `robots` that has curves: the highest
    joint velocity and acceleration against their limits over the whole plan, the segments'
    starts as grey lines."""
    curves = {k: v for k, v in curves.items() if any(k.endswith(" @ " + r) for r in robots)}
    if not curves:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    robots = tuple(r for r in robots if any(k.endswith(" @ " + r) for k in curves))
    problems = tuple(p for p in problems if any(k.startswith(p + " @") for k in curves))
    figure, axes = plt.subplots(
        len(problems), len(robots), figsize=(4.6 * len(robots), 2.1 * len(problems)), squeeze=False
    )
    for i, problem in enumerate(problems):
        for j, robot in enumerate(robots):
            ax = axes[i][j]
            curve = curves.get(f"{problem} @ {robot}")
            ax.set_title(f"{problem} @ {robot.replace('_right_arm', '')}", fontsize=8)
            ax.set_ylim(0.0, 1.1)
            if curve is None:
                ax.set_axis_off()
                continue
            ax.tick_params(labelsize=7)
            for start in curve["starts"]:
                ax.axvline(start, color="0.88", linewidth=0.6, zorder=0)
            ax.axhline(1.0, color="k", linestyle="--", linewidth=0.7)
            ax.plot(curve["t"], curve["velocity"], linewidth=0.8, label="max |q̇| / limit")
            ax.plot(
                curve["t_acceleration"],
                curve["acceleration"],
                linewidth=0.6,
                label="max |q̈| / limit",
            )
    axes[0][0].legend(fontsize=7, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]", fontsize=8)
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=80)
    plt.close(figure)
    return path


def joint_path_length(t: np.ndarray, qd: np.ndarray) -> float:
    return float(np.trapezoid(np.linalg.norm(qd, axis=1), t)) if len(t) > 1 else 0.0


def measure(domain_problem: str, robot: str) -> dict[str, Any]:
    """One solve's figures (module docstring)."""
    from a2ml_tamp.facade import solve
    from a2ml_tamp.language import Kind
    from a2ml_tamp.motion.kinematic_series import PEAK_PROMINENCE, kinematic_series
    from a2ml_tamp.motion.movements import count_prominent_peaks, movement_bounds
    from a2ml_tamp.outputs.likeness import motion_likeness, segment_likeness

    domain = domain_problem.split("/")[0]
    began = time.perf_counter()
    try:
        result = solve(domain, domain_problem, robot=robot, timeout_s=TIMEOUT_S)
    except Exception as error:  # a problem the robot cannot load / ground is a row too
        text = str(error).replace(f"{harness.ROOT}/", "")  # the repository's paths, relative
        return {"status": f"error: {type(error).__name__}: {text}"[:200], "solve_s": None}
    seconds = time.perf_counter() - began
    row: dict[str, Any] = {"status": result.status, "solve_s": seconds}
    traj = result.trajectory
    arm = result.arm
    if len(traj) > 1:
        dt = np.diff(traj.t)[:, None]
        row["max_acc_fd"] = float(np.max(np.abs(np.diff(traj.qd, axis=0)) / dt))
        exact = np.abs(hermite_accelerations(traj.t, traj.q, traj.qd)).reshape(-1, traj.dof)
        row["max_acc_exact"] = float(np.max(exact))
        limits = getattr(arm, "acceleration_limit", None)
        row["max_acc_ratio"] = (
            float(np.max(exact / np.asarray(limits))) if limits is not None else None
        )
        row["duration_s"] = traj.duration
        row["wrist_nj"] = motion_likeness(arm, traj).wrist.normalised_jerk
        CURVES[f"{domain_problem} @ {robot}"] = limit_curves(arm, traj, result.steps)
    row["max_velocity_ratio"] = result.verification.get("max_velocity_ratio")
    segments = []
    smoothing = 0.0
    stretched = 0
    for step in result.steps:
        if step.result is None:
            continue
        for record in step.result.segments:
            own = record.result.trajectory
            stats = record.result.stats
            smoothing += float((stats.get("smoothing") or {}).get("seconds", 0.0))
            smoothing += float((stats.get("a2ml_path") or {}).get("seconds") or 0.0)
            stretched += stats.get("stretched_by") is not None
            if len(own) < 2:
                continue
            likeness = motion_likeness(arm, own)
            goals = sorted(
                {b.variable.symbol for b in record.segment.basics if b.kind is Kind.GOAL}
            )
            variables = segment_likeness(arm, own, goals)["variables"]
            wrist = np.linalg.norm(kinematic_series(arm, own).P_w_rate, axis=1)
            movements = movement_bounds(own.qd)
            raw = max(
                count_prominent_peaks(
                    np.concatenate([[0.0], wrist[a : b + 1], [0.0]]),
                    PEAK_PROMINENCE * float(wrist[a : b + 1].max()),
                )
                for a, b in movements
            )
            path = joint_path_length(own.t, own.qd)
            straight = float(np.linalg.norm(own.q[-1] - own.q[0]))
            segments.append(
                {
                    "action": str(step.action),
                    "backend": record.backend,
                    "wrist_peaks": likeness.wrist.peaks,
                    "wrist_peaks_unfloored": raw,
                    "via_stops": len(movements) - 1,
                    "variable_peaks": {k: v["peaks"] for k, v in variables.items()},
                    "joint_path": path,
                    "joint_straight": straight,
                    "thrashing": path > THRASH_FACTOR * straight + THRASH_SLACK,
                    "wrist_nj": likeness.wrist.normalised_jerk,
                }
            )
    row["segments"] = segments
    row["smoothing_s"] = smoothing
    row["stretched"] = stretched
    row["multi_peaked"] = sum(s["wrist_peaks"] > 1 for s in segments)
    row["worst_peaks"] = max((s["wrist_peaks"] for s in segments), default=0)
    row["multi_peaked_variables"] = sum(
        any(p > 1 for p in s["variable_peaks"].values()) for s in segments
    )
    row["multi_peaked_unfloored"] = sum(s["wrist_peaks_unfloored"] > 1 for s in segments)
    row["thrashing"] = sum(s["thrashing"] for s in segments)
    row["via_stops"] = sum(s["via_stops"] for s in segments)
    return row


def measure_all(robots: tuple[str, ...], problems: tuple[str, ...]) -> dict[str, Any]:
    rows: dict[str, Any] = {}
    for problem in problems:
        for robot in robots:
            harness.echo(f"[motion] {problem} on {robot}")
            rows[f"{problem} @ {robot}"] = measure(problem, robot)
    return rows


def _cell(value: Any, digits: str = ".3g") -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return harness.NO_VALUE
    return format(value, digits) if isinstance(value, float) else str(value)


COLUMNS = (
    "problem @ robot",
    "status",
    "max q̈ FD / exact [rad/s²]",
    "q̈ / limit",
    "q̇ / limit",
    "multi-peaked segments (worst)",
    "goal variables multi-peaked",
    "thrashing",
    "via stops",
    "median segment wrist NJ",
    "T [s]",
    "solve [s]",
    "smoothing [s] (share)",
)


def _smoothing_cell(row: dict[str, Any]) -> str:
    if row.get("smoothing_s") is None or not row.get("solve_s"):
        return harness.NO_VALUE
    return f"{row['smoothing_s']:.2f} ({100 * row['smoothing_s'] / row['solve_s']:.0f} %)"


def _median_nj(row: dict[str, Any]) -> float | None:
    values = sorted(s["wrist_nj"] for s in row.get("segments", []) if s.get("wrist_nj"))
    return float(np.median(values)) if values else None


def table(title: str, rows: dict[str, Any]) -> harness.Table:
    out = harness.Table(title, COLUMNS)
    for key, r in rows.items():
        segments = len(r.get("segments", []))
        out.add(
            key.replace("_right_arm", ""),
            r["status"],
            f"{_cell(r.get('max_acc_fd'))} / {_cell(r.get('max_acc_exact'))}",
            _cell(r.get("max_acc_ratio")),
            _cell(r.get("max_velocity_ratio")),
            f"{r.get('multi_peaked', 0)} of {segments} ({r.get('worst_peaks', 0)})",
            _cell(r.get("multi_peaked_variables")),
            r.get("thrashing", 0),
            r.get("via_stops", 0),
            _cell(_median_nj(r), ".1f"),
            _cell(r.get("duration_s"), ".1f"),
            _cell(r.get("solve_s"), ".1f"),
            _smoothing_cell(r),
        )
    return out


def _by_backend(rows: dict[str, Any], key: str = "wrist_peaks") -> str:
    counts: dict[str, list[int]] = {}
    for r in rows.values():
        if r["status"] != "solved":
            continue
        for segment in r.get("segments", []):
            if key not in segment and key != "variable_peaks":
                continue
            entry = counts.setdefault(segment["backend"], [0, 0])
            if key == "variable_peaks":
                entry[0] += any(p > 1 for p in segment.get(key, {}).values())
            else:
                entry[0] += segment[key] > 1
            entry[1] += 1
    return ", ".join(f"{name} {bad} of {all_}" for name, (bad, all_) in sorted(counts.items()))


def totals(rows: dict[str, Any]) -> str:
    solved = [r for r in rows.values() if r["status"] == "solved"]
    acc = max((r.get("max_acc_exact", 0.0) for r in solved), default=0.0)
    peaks = sum(r.get("multi_peaked", 0) for r in solved)
    thrash = sum(r.get("thrashing", 0) for r in solved)
    stops = sum(r.get("via_stops", 0) for r in solved)
    return (
        f"{len(solved)} of {len(rows)} pairs solve; max |q̈| {acc:.3g} rad/s²; "
        f"{peaks} multi-peaked segments; {thrash} thrashing segments; {stops} via stops"
    )


def suite_of(rows: dict[str, Any]) -> harness.SuiteResult:
    """The suite's section from measured rows (and the saved "before" rows, if any)."""
    suite = harness.SuiteResult("motion", "Motion quality: accelerations, bells, thrashing")
    suite.tables.append(table("Now (one solve each, seed 0)", rows))
    if BEFORE.is_file():
        before = json.loads(BEFORE.read_text())
        suite.tables.append(
            table("Before the acceleration limits (this script on the tree before them)", before)
        )
        suite.notes.append(f"**Before:** {totals(before)}.")
    suite.notes.append(f"**Now:** {totals(rows)}.")
    suite.notes.append(
        f"**Multi-peaked segments by solver (wrist):** now {_by_backend(rows)}; "
        f"without the held floor {_by_backend(rows, 'wrist_peaks_unfloored')}"
        + (f"; before {_by_backend(json.loads(BEFORE.read_text()))}." if BEFORE.is_file() else ".")
    )
    corridor = json.loads(BEFORE_CORRIDOR.read_text()) if BEFORE_CORRIDOR.is_file() else None
    suite.notes.append(
        f"**Segments with a multi-peaked goal variable, by solver:** now "
        f"{_by_backend(rows, 'variable_peaks')}"
        + (
            f"; before the RRT's A²ML corridor path (the same script on commit 285b782) "
            f"{_by_backend(corridor, 'variable_peaks')}."
            if corridor is not None
            else "."
        )
    )
    if corridor is not None:
        lost = [
            key.replace("_right_arm", "")
            for key in rows
            if key in corridor
            and corridor[key]["status"] == "solved"
            and rows[key]["status"] != "solved"
        ]
        suite.notes.append(
            "**Solved before the corridor path, not now:** "
            + (", ".join(lost) if lost else "none")
            + "."
        )
    if BEFORE.is_file():
        before = json.loads(BEFORE.read_text())
        lost = [
            f"{key.replace('_right_arm', '')} ({rows[key]['status']} now)"
            for key in rows
            if key in before
            and before[key]["status"] == "solved"
            and rows[key]["status"] != "solved"
        ]
        if lost:
            suite.notes.append(f"**Solved before, not now:** {', '.join(lost)}.")
    suite.notes.append(
        "Acceleration limits: 20 rad/s² per joint on every arm (the descriptor default). "
        "*q̈ FD* is the largest |Δq̇|/Δt between samples, *exact* the largest |q̈| of the "
        "trajectory's own cubic Hermite curve (both ends of every interval). Multi-peaked: "
        "segments whose wrist speed has more than one peak of prominence ≥ 5 % in one "
        "movement (the likeness rule, per movement: a segment is split at its via stops, "
        "where every joint rests; a wrist below 5 mm/s throughout is held: no peak), worst "
        "in parentheses; via stops: the segments' internal rests; the "
        "before figures counted held wrists' drift too. Thrashing: joint path > 5 × "
        "straight + 1 rad. Solve "
        "times are wall times on a shared 2-core machine under load; the smoothing share is "
        "measured inside the same solve."
    )
    for key, r in rows.items():
        if key.startswith("push_box/paper_task") and r.get("solve_s") is not None:
            label = key.replace("_right_arm", "")
            suite.rows.append(
                harness.Row(f"motion quality: solve {label}", harness.Timing.of([r["solve_s"]]))
            )
            if r.get("smoothing_s") is not None:
                suite.rows.append(
                    harness.Row(
                        f"motion quality: smoothing within that solve ({label})",
                        harness.Timing.of([r["smoothing_s"]]),
                        note=f"{100 * r['smoothing_s'] / r['solve_s']:.0f} % of the solve",
                    )
                )
    return suite


def measure_pairs(pairs: tuple[tuple[str, str], ...]) -> dict[str, Any]:
    rows: dict[str, Any] = {}
    for problem, robot in pairs:
        harness.echo(f"[motion] {problem} on {robot}")
        rows[f"{problem} @ {robot}"] = measure(problem, robot)
    return rows


def add_other_robots(suite: harness.SuiteResult, others: dict[str, Any]) -> None:
    """The other shipped robots' table and figures (`OTHER_PAIRS`) in `suite`."""
    suite.tables.append(table("Other shipped robots: the pairs that solve on them", others))
    suite.notes.append(
        f"**Other shipped robots:** {totals(others)}; multi-peaked wrist by solver "
        f"{_by_backend(others)}; multi-peaked goal variable by solver "
        f"{_by_backend(others, 'variable_peaks')}."
    )


def run(quick: bool, count: int = 1) -> harness.SuiteResult:
    rows = measure_all(ROBOTS, PROBLEMS)
    AFTER.write_text(json.dumps(rows, indent=1, default=float) + "\n")
    others = measure_pairs(OTHER_PAIRS)
    OTHERS.write_text(json.dumps(others, indent=1, default=float) + "\n")
    suite = suite_of(rows)
    add_other_robots(suite, others)
    other_robots = tuple(dict.fromkeys(robot for _, robot in OTHER_PAIRS))
    for figure in (
        plot_limits(CURVES, FIGURE),
        plot_limits(CURVES, OTHERS_FIGURE, other_robots, PROBLEMS),
    ):
        if figure is not None:
            suite.figures.append(figure)
    return suite


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--robot", nargs="*", default=list(ROBOTS))
    parser.add_argument("--problem", nargs="*", default=list(PROBLEMS))
    parser.add_argument("--json", type=Path, default=None, help="write the rows here")
    parser.add_argument(
        "--figure", type=Path, default=None, help="plot q̇ and q̈ against the limits here"
    )
    args = parser.parse_args(argv)
    rows = measure_all(tuple(args.robot), tuple(args.problem))
    if args.json is not None:
        args.json.write_text(json.dumps(rows, indent=1, default=float) + "\n")
    if args.figure is not None:
        plot_limits(CURVES, args.figure)
    result = table("motion quality", rows)
    print(harness.markdown_table(result.columns, result.rows))
    print(totals(rows))


if __name__ == "__main__":
    main()
