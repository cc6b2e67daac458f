"""Sec. 6.2, figs. 7–8: the QP and the RRT on one type IV segment, Centauro, around a bar.

The action (type IV): the wrist centre moves along d = [0.356, 0, 0.935] (a hard path
constraint); the goal is a complete HAT state. Decomposition (eq. 6): MS1 = P_w^p(linear, d,
S2) +Pa O_w θ_sw^g(G3), (S2, G3) = Opt2(G1, P2). The paper's QP weights: P_w 10, O_w 1,
θ_sw 1 (O_w and θ_sw dip mid-motion, sec. 5.3.1). The same start and goal in every run:

- start: the CPSA state P_w = [0.30, −0.10, −0.30] m (the wrist low in front of the
  shoulder, 0.10 m to its right), O_w = I (fingers forward, palm normal leftward),
  θ_sw = 20° (the elbow low, slightly out);
- goal G1: the HAT state (O_s, θ_e, O_w) of the configuration whose wrist is 0.30 m up the
  line (P_w + 0.30 d), O_w = I, θ_sw = 100° (the elbow lifted out above the wrist's height).
  It lies on the line, so Opt2 finds S2 = 0.30 m and G3 = (I, 100°) exactly.
- forward bar: a cylinder of radius 0.015 m and length 0.8 m, axis along x_b, at
  (0.30, −0.45, 0.02) m in torso_2 — beside the arm, 0.45 m to the right, at the height
  the elbow must cross: the start's elbow is 0.17 m below it and the goal's 0.13 m above.
  Swinging the elbow up (θ_sw 20° → 100°) at the wrist's pace, as the QP's reference
  does, runs the upper arm into it; the goal configuration lies above it.
- lateral bar: the same bar turned 90° about the vertical (axis along y_b), in front of
  the robot, its axis through the wrist line's midpoint P_w + 0.15 d: every configuration
  with the wrist there touches it (the wrist's own link is 0.045 m thick), so no motion with
  the wrist on its line gets past — no exact solution exists.

Expected (the paper's figs. 7–8): (a) the QP stalls short of the goal against the forward
bar; (b) the RRT, sampling the constrained CPSA space (σ along the line, θ_sw, the wrist
joints), reaches it with the wrist on its line at every state — first stretching the arm
(the wrist beyond the goal), then retracting it above the bar; (c) the QP, with the lateral
bar, stops between start and goal with its closest configuration, and the RRT reports
failure within its budget.

    python experiments/sec62.py [--out DIR] [--rrt-budget 20] [--seed 0]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

if __package__ in (None, ""):  # run as a script: python experiments/sec62.py
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm, CpsaState
from a2ml_tamp.backends.base import SegmentResult
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.decompose.decomposition import Decomposition, decompose
from a2ml_tamp.execution import parse_constraints
from a2ml_tamp.language import Segment
from a2ml_tamp.motion.timing import initial_state, segment_duration
from a2ml_tamp.scene import CollisionWorld, scene_from_data
from experiments.common import deg, fmt, output_dir, pyplot

ROBOT = "centauro_right_arm"
DIRECTION = np.array([0.356, 0.0, 0.935])
UNIT = DIRECTION / np.linalg.norm(DIRECTION)
START_P_W = np.array([0.30, -0.10, -0.30])
START_THETA_SW = math.radians(20.0)
SIZE = 0.30  # [m] along the line to the goal
GOAL_THETA_SW = math.radians(100.0)
BAR_RADIUS, BAR_LENGTH = 0.015, 0.8
FORWARD_BAR = {"xyz": [0.30, -0.45, 0.02], "rpy": [0.0, math.pi / 2, 0.0]}  # axis along x_b
QP_WEIGHTS = {"path": 10.0, "goal": 1.0, "variables": {"Pw": 10.0, "Ow": 1.0, "theta_sw": 1.0}}
RRT_BUDGET = 20.0  # [s] the RRT's budget in the forward-bar run
RRT_FAILURE_BUDGET = 3.0  # [s] … and in the lateral-bar run, where no solution exists


def start_configuration(arm: Arm) -> np.ndarray:
    return arm.ik_cpsa(CpsaState(START_P_W, np.eye(3), START_THETA_SW), arm.home)


def goal_configuration(arm: Arm, q_start: np.ndarray) -> np.ndarray:
    state = CpsaState(START_P_W + SIZE * UNIT, np.eye(3), GOAL_THETA_SW)
    return arm.ik_cpsa(state, q_start)


def lateral_bar(arm: Arm) -> dict[str, list[float]]:
    """The forward bar turned 90° about the vertical, its axis through the line's middle."""
    shoulder = arm.pose(arm.home).shoulder
    middle = shoulder + START_P_W + 0.5 * SIZE * UNIT
    return {"xyz": middle.tolist(), "rpy": [math.pi / 2, 0.0, 0.0]}  # axis along y_b


def world_with(arm: Arm, pose: dict[str, list[float]]) -> CollisionWorld:
    bar = {"name": "bar", "shape": "cylinder", "radius": BAR_RADIUS, "length": BAR_LENGTH}
    return CollisionWorld(arm, scene_from_data({"obstacles": [{**bar, "pose": pose}]}))


def action_text(arm: Arm, q_goal: np.ndarray) -> str:
    """GC(A) = {the goal's complete HAT state}; PC(A) = {the wrist line, hard}."""
    h = arm.hat(q_goal)
    return (
        f"GC(A) = {{Os theta_e Ow^g(Os=(r={h.r.tolist()}, l={h.l.tolist()}), "
        f"theta_e={float(h.alpha)!r}, Ow=(f={h.O_w[:, 0].tolist()}, p={h.O_w[:, 1].tolist()}))}}; "
        f"PC(A) = {{Pw^p(linear, d={DIRECTION.tolist()}), hard}}"
    )


@dataclass(frozen=True, eq=False)
class Run:
    """One solver on one scene: its result, wall time, and the wrist's path."""

    name: str
    result: SegmentResult
    seconds: float
    along: np.ndarray  # (n,) wrist offset along d from the start [m]
    off_line: np.ndarray  # (n,) distance of the wrist from its line [m]
    theta_sw: np.ndarray  # (n,) [rad], unwrapped


@dataclass(frozen=True, eq=False)
class Sec62Result:
    arm: Arm
    q_start: np.ndarray
    q_goal: np.ndarray
    decomposition: Decomposition
    segment: Segment
    runs: dict[str, Run]  # "qp forward", "rrt forward", "qp lateral", "rrt lateral"
    worlds: dict[str, CollisionWorld]


def _run(
    name: str,
    arm: Arm,
    world: CollisionWorld,
    segment: Segment,
    q_start: np.ndarray,
    budget: float,
    seed: int,
) -> Run:
    solver = get_solver("qp", weights=QP_WEIGHTS) if name.startswith("qp") else get_solver("rrt")
    began = time.perf_counter()
    result = solver.solve(arm, world, segment, q_start, time_budget=budget, seed=seed)
    seconds = time.perf_counter() - began
    start = arm.cpsa(q_start).P_w
    offsets = np.array([arm.cpsa(q).P_w - start for q in result.trajectory.q])
    along = offsets @ UNIT
    off_line = np.linalg.norm(offsets - np.outer(along, UNIT), axis=1)
    swivel = np.unwrap([arm.cpsa(q).theta_sw for q in result.trajectory.q])
    return Run(name, result, seconds, along, off_line, swivel)


def run(seed: int = 0, rrt_budget: float = RRT_BUDGET) -> Sec62Result:
    arm = load_arm(ROBOT)
    q_start = start_configuration(arm)
    q_goal = goal_configuration(arm, q_start)
    worlds = {
        "forward": world_with(arm, FORWARD_BAR),
        "lateral": world_with(arm, lateral_bar(arm)),
    }
    goal, path = parse_constraints(action_text(arm, q_goal))
    # the same decomposition for all runs (start, goal and line are shared; both bars leave
    # the goal configuration clear)
    decomposition = decompose(
        arm, goal, path, q_start, clearance=worlds["forward"].clearance, seed=seed
    )
    if not decomposition.feasible:
        raise RuntimeError(f"sec. 6.2: {decomposition.reasons}")
    segment = decomposition.segments[0]
    segment = segment.with_duration(segment_duration(segment, initial_state(arm, q_start)))
    runs = {
        "qp forward": _run("qp forward", arm, worlds["forward"], segment, q_start, 10.0, seed),
        "rrt forward": _run(
            "rrt forward", arm, worlds["forward"], segment, q_start, rrt_budget, seed
        ),
        "qp lateral": _run("qp lateral", arm, worlds["lateral"], segment, q_start, 10.0, seed),
        "rrt lateral": _run(
            "rrt lateral", arm, worlds["lateral"], segment, q_start, RRT_FAILURE_BUDGET, seed
        ),
    }
    return Sec62Result(arm, q_start, q_goal, decomposition, segment, runs, worlds)


def report(result: Sec62Result) -> str:
    arm = result.arm
    opt2 = result.decomposition.optimisations[0]
    lines = [
        f"sec. 6.2 on {arm.name}: wrist line d = {DIRECTION.tolist()} (hard), goal in HAT",
        f"start q = {deg(result.q_start)}°, goal q = {deg(result.q_goal)}°",
        f"Opt2: S = {opt2.size:.4f} m, residuals "
        + ", ".join(f"{k} {v:.2g}" for k, v in opt2.residuals.items()),
        f"segment: T = {result.segment.duration:.2f} s",
    ]
    for name, item in result.runs.items():
        r = item.result
        lines.append(
            f"{name:12} {r.status.value:8} {item.seconds:5.2f} s  wrist along the line "
            f"{item.along[-1]:.3f} m of {SIZE:.2f} (max {item.along.max():.3f}), off the line "
            f"max {item.off_line.max():.2e} m, θ_sw end {math.degrees(item.theta_sw[-1]):.1f}° "
            f"— {r.message[:110]}"
        )
        if r.residuals:
            lines.append(
                "             residuals "
                + ", ".join(f"{k} {v:.3g}" for k, v in r.residuals.items())
            )
    return "\n".join(lines)


def plot(result: Sec62Result, out: Path) -> Path:
    """Fig. 8: (a) the wrist along and off its line, (b) the swivel angle profiles."""
    plt = pyplot()
    figure, axes = plt.subplots(1, 3, figsize=(14, 4))
    for name, item in result.runs.items():
        t = item.result.trajectory.t
        axes[0].plot(item.along, item.off_line * 1e3, label=name)
        axes[1].plot(t / max(t[-1], 1e-9), item.along, label=name)
        axes[2].plot(t, np.degrees(item.theta_sw), label=name)
    axes[0].set_xlabel("wrist along d [m]")
    axes[0].set_ylabel("wrist off the line [mm]")
    axes[1].axhline(SIZE, color="k", ls=":", lw=0.8)
    axes[1].set_xlabel("t / T")
    axes[1].set_ylabel("wrist along d [m]")
    axes[2].axhline(math.degrees(GOAL_THETA_SW), color="k", ls=":", lw=0.8)
    axes[2].set_xlabel("t [s]")
    axes[2].set_ylabel("θ_sw [°]")
    for axis in axes:
        axis.legend(fontsize=7)
    figure.suptitle(f"sec. 6.2, {result.arm.name}: QP and RRT, forward and lateral bar")
    figure.tight_layout()
    path = out / "sec62_centauro.png"
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--rrt-budget", type=float, default=RRT_BUDGET)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    result = run(args.seed, args.rrt_budget)
    print(report(result))
    print(f"bars: forward at {FORWARD_BAR}, lateral at {lateral_bar(result.arm)}")
    print(f"start wrist {fmt(result.arm.pose(result.q_start).wrist)} m (base frame)")
    print(f"plot: {plot(result, output_dir(args.out))}")


if __name__ == "__main__":
    main()
