"""Sec. 6.3, figs. 10–12: a column in the way — the A²ML action against the GPM (eqs. 15–16).

COMAN, from the fig. 9 start (README.md) to the fig. 9 goal, with a column standing on the
floor in front of the arm:

- the A²ML action is fig. 9's action (a) — the same text — with MS1 solved by the RRT (in
  its constrained HAT space), as in the paper, and MS2, MS3 by the executor's default (the
  QP, falling back to the RRT when it stalls). Decomposed with the column present (Opt1 and
  Opt2 keep ≥ 0.01 m from it: fig. 9's own MS1 end would touch it). Expected: it reaches
  the goal clear of the column and within the joint limits (the validator's verdict), with
  the upper arm's, forearm's and hand's distances to the column over time (fig. 11);
- the GPM (k = 10, H = −(Q − Q̄)ᵀ(Q − Q̄)) tracks the straight wrist path from the start to
  G1 with the shortest-distance wrist rotation (given only G1, the hand's goal posture;
  the GPM cannot control θ_sw). Expected: the arm collides with the column (fig. 10 b);
- the GPM on three semi-elliptic detours of the wrist (fig. 12 a) in planes through the
  straight path 30° apart (−30°, 0°, +30° from the plane that contains the path and the
  horizontal normal to it), bulging away from the column so that their farthest points are
  0.2 m from its axis in that normal ("x") direction. Expected: joint-limit violations,
  reported per joint (the paper: joints 4 and 6, fig. 12 b, c).

The column: radius 0.03 m, vertical, from the floor 0.67 m below DWYTorso (COMAN's pelvis
frame is 0.167 m below DWYTorso and ≈ 0.50 m above the ground) to 0.45 m above DWYTorso
(above the robot's head, 1.12 m high): the arm can only pass it, not go over it. Its axis
stands 0.09 m in front of the middle of the straight wrist path, on the vertical plane
bisecting it — where the paper's column stands relative to its path ("in the middle of the
wrist path", with the hand, not the wrist, sweeping through it: footnote 8). README.md
explains why not at the paper's [0.37, 0.05] m.

    python experiments/fig10_12.py [--out DIR] [--seed 0]
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

if __package__ in (None, ""):  # run as a script: python experiments/fig10_12.py
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult
from a2ml_tamp.backends.gpm.path import WristPath
from a2ml_tamp.backends.gpm.solver import GpmSolver
from a2ml_tamp.execution import ActionResult, plan_action
from a2ml_tamp.language import StateVariable, parse
from a2ml_tamp.outputs.likeness import likeness_table, motion_likeness
from a2ml_tamp.scene import CollisionWorld, ValidationReport, scene_from_data, validate_trajectory
from experiments.common import (
    AXES,
    G1_O_W,
    G1_P_W,
    coman_start,
    deg,
    fig9_action,
    fmt,
    output_dir,
    pyplot,
)

ROBOT = "coman_right_arm"
COLUMN_RADIUS = 0.03  # [m]
FLOOR_Z, COLUMN_TOP_Z = -0.67, 0.45  # [m] in DWYTorso
COLUMN_AHEAD = 0.09  # [m] of the column's axis in front of the straight wrist path's middle
DETOUR_DISTANCE = 0.2  # [m] from the column's axis to each detour's farthest point
DETOUR_PLANES = (-30.0, 0.0, 30.0)  # [deg] about the straight path
GPM_DURATION = 2.0  # [s] of every GPM motion
ARM_BODIES = {"upper arm": "RShy", "forearm": "RElb", "hand": "RWrMot3"}


@dataclass(frozen=True)
class StraightPath:
    """The straight wrist path (shoulder-relative): its ends, middle, direction and the
    horizontal normal to its vertical plane pointing towards the column."""

    start: np.ndarray
    end: np.ndarray

    @property
    def middle(self) -> np.ndarray:
        return 0.5 * (self.start + self.end)

    @property
    def direction(self) -> np.ndarray:
        d = self.end - self.start
        return d / np.linalg.norm(d)

    @property
    def normal(self) -> np.ndarray:
        n = np.cross([0.0, 0.0, 1.0], self.direction)
        n /= np.linalg.norm(n)
        return n if n[0] >= 0.0 else -n  # forward, away from the body


def column_axis(arm: Arm, path: StraightPath) -> np.ndarray:
    """(x, y) [m] of the column's axis in the base frame."""
    shoulder = arm.pose(arm.home).shoulder
    return (shoulder + path.middle + COLUMN_AHEAD * path.normal)[:2]


def column_world(arm: Arm, axis_xy: np.ndarray) -> CollisionWorld:
    column = {
        "name": "column",
        "shape": "cylinder",
        "radius": COLUMN_RADIUS,
        "length": COLUMN_TOP_Z - FLOOR_Z,
        "pose": {"xyz": [float(axis_xy[0]), float(axis_xy[1]), 0.5 * (FLOOR_Z + COLUMN_TOP_Z)]},
    }
    return CollisionWorld(arm, scene_from_data({"obstacles": [column]}))


def detour(path: StraightPath, start_O_w: np.ndarray, plane_deg: float) -> WristPath:
    """A semi-ellipse over the straight path in the plane turned `plane_deg` about it,
    bulging away from the column; its farthest point DETOUR_DISTANCE from the column's axis
    along the path's normal. The time law is eq. 9's cosine; O_w turns the shortest way."""
    u, n = path.direction, path.normal
    bulge = Rotation.from_rotvec(u * math.radians(plane_deg)).apply(-n)
    # (axis − peak)·n = COLUMN_AHEAD + b cos φ = DETOUR_DISTANCE
    b = (DETOUR_DISTANCE - COLUMN_AHEAD) / math.cos(math.radians(plane_deg))
    a = 0.5 * float(np.linalg.norm(path.end - path.start))
    middle = path.middle
    turn = Slerp([0.0, 1.0], Rotation.from_matrix([start_O_w, G1_O_W]))

    def at(t: float) -> tuple[np.ndarray, np.ndarray]:
        s = 0.5 * (1.0 - math.cos(math.pi * t / GPM_DURATION))
        angle = math.pi * s
        position = middle - a * math.cos(angle) * u + b * math.sin(angle) * bulge
        return position, turn([s]).as_matrix()[0]

    return WristPath.from_function(at, GPM_DURATION, 0.01)


@dataclass(frozen=True, eq=False)
class GpmRun:
    label: str
    result: SegmentResult
    report: ValidationReport
    wrist_path: np.ndarray  # (n, 3) the commanded wrist path, base frame (None: straight)

    @property
    def limit_excess(self) -> dict[str, float]:
        """[rad] per joint beyond its limits (joints within them left out)."""
        return {k: v for k, v in self.result.stats.get("limit_excess", {}).items() if v > 0.0}

    @property
    def column_collisions(self) -> list[str]:
        """Arm bodies that touch the column somewhere."""
        return sorted(
            {v.subject[0] for v in self.report.violations if v.kind == "collision"}
            & set(ARM_BODIES.values())
            if any("column" in v.subject for v in self.report.violations)
            else set()
        )


@dataclass(frozen=True, eq=False)
class Fig10Result:
    arm: Arm
    q_start: np.ndarray
    column_xy: np.ndarray
    world: CollisionWorld
    path: StraightPath
    a2ml: ActionResult
    distances: dict[str, np.ndarray]  # per arm body, over the A²ML trajectory [m]
    gpm_straight: GpmRun
    gpm_detours: tuple[GpmRun, ...]


def body_distances(world: CollisionWorld, trajectory_q: np.ndarray) -> dict[str, np.ndarray]:
    """Fig. 11: the distance [m] of the upper arm, forearm and hand to the column."""
    out: dict[str, list[float]] = {name: [] for name in ARM_BODIES}
    for q in trajectory_q:
        distances = world.distances(q)
        for name, body in ARM_BODIES.items():
            out[name].append(
                min(
                    float(d)
                    for d, pair in zip(distances.distance, distances.pairs, strict=True)
                    if pair.arm_body == body and pair.other_body == "column"
                )
            )
    return {name: np.array(values) for name, values in out.items()}


def _gpm_run(arm: Arm, world: CollisionWorld, label: str, result: SegmentResult) -> GpmRun:
    shoulder = arm.pose(arm.home).shoulder
    wrists = np.array([arm.cpsa(q).P_w for q in result.trajectory.q]) + shoulder
    return GpmRun(label, result, validate_trajectory(arm, world, result.trajectory), wrists)


def run(seed: int = 0) -> Fig10Result:
    arm = load_arm(ROBOT)
    q_start = coman_start(arm)
    path = StraightPath(np.array(arm.cpsa(q_start).P_w), G1_P_W.copy())
    axis_xy = column_axis(arm, path)
    world = column_world(arm, axis_xy)
    a2ml = plan_action(
        arm,
        world,
        q_start,
        fig9_action(AXES["a"]),
        backend=["rrt", "auto", "auto"],
        timeout_s=120.0,
        segment_budget=30.0,
        seed=seed,
    )
    distances = body_distances(world, a2ml.trajectory.q)
    gpm = GpmSolver(k=10.0)
    straight = parse(
        f"Pw Ow^g(Pw={G1_P_W.tolist()}, Ow=(f=[1, 0, 0], p=[0, 1, 0]), T={GPM_DURATION}) "
        f"+Pa theta_sw^p(void, T={GPM_DURATION})",
        start="segment",
    )
    straight_run = _gpm_run(
        arm, world, "GPM straight", gpm.solve(arm, world, straight, q_start, time_budget=30.0)
    )
    start_O_w = np.array(arm.cpsa(q_start).O_w)
    detours = tuple(
        _gpm_run(
            arm,
            world,
            f"GPM detour {plane:+.0f}°",
            gpm.track(arm, world, detour(path, start_O_w, plane), q_start, time_budget=30.0),
        )
        for plane in DETOUR_PLANES
    )
    return Fig10Result(arm, q_start, axis_xy, world, path, a2ml, distances, straight_run, detours)


def likeness(result: Fig10Result) -> str:
    """The Markdown table of `a2ml_tamp.outputs.likeness` for the A²ML and GPM motions."""
    rows = [
        ("A²ML (fig. 9 a; MS1 by the RRT)", motion_likeness(result.arm, result.a2ml.trajectory))
    ]
    for run_ in (result.gpm_straight, *result.gpm_detours):
        rows.append((run_.label, motion_likeness(result.arm, run_.result.trajectory)))
    return likeness_table(rows)


def report(result: Fig10Result) -> str:
    arm = result.arm
    shoulder = arm.pose(arm.home).shoulder
    a2ml = result.a2ml
    lines = [
        f"figs. 10–12 on {arm.name}: column r = {COLUMN_RADIUS} m at {fmt(result.column_xy)} m "
        f"(base), {fmt(result.column_xy - shoulder[:2])} m from the shoulder, floor z = "
        f"{FLOOR_Z} m, top z = {COLUMN_TOP_Z} m",
        f"start q = {deg(result.q_start)}°; straight wrist path {fmt(result.path.start)} → "
        f"{fmt(result.path.end)} m (shoulder-relative)",
        f"start clearance {result.world.clearance(result.q_start):.3f} m",
        f"A²ML: {a2ml.status}"
        + (f" ({a2ml.message[:120]})" if not a2ml.ok else "")
        + f"; validated {a2ml.validation.ok if a2ml.validation else False}",
    ]
    if a2ml.decomposition.feasible:
        opt2 = a2ml.decomposition.optimisations[1]
        lines.append(
            f"    decomposed with the column: S_Os = {math.degrees(opt2.size):.1f}° about r, "
            f"G5 θ_e = {math.degrees(opt2.values[StateVariable.THETA_E]):.1f}°"
        )
    for record in a2ml.segments:
        tried = ", ".join(f"{name} {status}" for name, status, _ in record.attempts)
        lines.append(f"    MS{record.index + 1}: {record.backend} ({tried})")
    lines.append(
        "    closest to the column: "
        + ", ".join(f"{name} {np.min(d) * 1e3:.1f} mm" for name, d in result.distances.items())
    )
    for run_ in (result.gpm_straight, *result.gpm_detours):
        excess = ", ".join(f"{k} by {math.degrees(v):.1f}°" for k, v in run_.limit_excess.items())
        collides = ", ".join(run_.column_collisions) or "nothing"
        lines.append(
            f"{run_.label}: {run_.result.status.value}; column hit by {collides} "
            f"(min clearance {run_.report.min_clearance * 1e3:.1f} mm, "
            f"{'–'.join(run_.report.min_clearance_pair or ())}); beyond limits: {excess or 'none'}"
            f"; peak speed {run_.report.max_velocity_ratio:.2f} × limit"
        )
    return "\n".join(lines)


def plot(result: Fig10Result, out: Path) -> list[Path]:
    plt = pyplot()
    arm = result.arm
    shoulder = arm.pose(arm.home).shoulder
    paths = []
    # fig. 10 / 12 a: wrist paths seen from above, with the column
    figure, axes = plt.subplots(1, 2, figsize=(12, 5))
    a2ml_wrist = np.array([arm.pose(q).wrist for q in result.a2ml.trajectory.q])
    for axis, (i, j, name) in zip(
        axes, ((0, 1, "top view (x, y)"), (1, 2, "front (y, z)")), strict=True
    ):
        axis.plot(a2ml_wrist[:, i], a2ml_wrist[:, j], "k-", lw=2, label="A²ML")
        for run_ in (result.gpm_straight, *result.gpm_detours):
            axis.plot(run_.wrist_path[:, i], run_.wrist_path[:, j], label=run_.label)
        axis.set_title(f"wrist centre, {name}")
        axis.set_aspect("equal")
        axis.legend(fontsize=7)
    column = plt.Circle(tuple(result.column_xy), COLUMN_RADIUS, color="0.5", alpha=0.6)
    axes[0].add_patch(column)
    axes[0].plot(*shoulder[:2], "k+")
    axes[1].axvspan(
        result.column_xy[1] - COLUMN_RADIUS, result.column_xy[1] + COLUMN_RADIUS, color="0.8"
    )
    figure.tight_layout()
    paths.append(out / "fig10_wrist_paths.png")
    figure.savefig(paths[-1], dpi=120)
    plt.close(figure)
    # fig. 11: distances to the column along the A²ML action
    figure, axis = plt.subplots(figsize=(7, 4))
    for name, values in result.distances.items():
        axis.plot(result.a2ml.trajectory.t, values * 1e3, label=name)
    for record in result.a2ml.segments:
        axis.axvline(record.t_start, color="0.8", lw=0.8)
    axis.set_xlabel("t [s]")
    axis.set_ylabel("distance to the column [mm]")
    axis.legend()
    figure.tight_layout()
    paths.append(out / "fig11_distances.png")
    figure.savefig(paths[-1], dpi=120)
    plt.close(figure)
    # fig. 12 b, c: joints 4 and 6 of the GPM on the detours, with their limits
    figure, axes = plt.subplots(1, 2, figsize=(12, 4))
    for axis, joint in zip(axes, (3, 5), strict=True):
        for run_ in result.gpm_detours:
            trajectory = run_.result.trajectory
            axis.plot(trajectory.t, np.degrees(trajectory.q[:, joint]), label=run_.label)
        for bound in (arm.lower[joint], arm.upper[joint]):
            axis.axhline(math.degrees(bound), color="r", ls="--", lw=0.8)
        axis.set_title(f"joint {joint + 1} ({arm.joint_names[joint]})")
        axis.set_xlabel("t [s]")
        axis.set_ylabel("q [°]")
        axis.legend(fontsize=7)
    figure.tight_layout()
    paths.append(out / "fig12_gpm_joints.png")
    figure.savefig(paths[-1], dpi=120)
    plt.close(figure)
    return paths


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    result = run(args.seed)
    print(report(result))
    print()
    print(likeness(result))
    for path in plot(result, output_dir(args.out)):
        print(f"plot: {path}")


if __name__ == "__main__":
    main()
