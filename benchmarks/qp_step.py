"""Time per control step of the eq. 7 QP solver against pin-pink, in one process.

The task is the same for both: the wrist centre of a 7-DoF arm moves 0.1 m straight up in
T = 2 s along eq. 9's cosine profile, with the hand's orientation held, at dt = 0.01 s.

- pink 4.x: a `FrameTask` on a frame at the wrist centre carrying the hand's orientation
  (position and orientation costs 1) plus a `PostureTask` (cost 1e-3), its default
  configuration and velocity limits; one step = set the moving target, `solve_ik`,
  `integrate_inplace`.
- ours: `QpSolver` on the segment `Pw^p(linear, d=[0, 0, 1], S=0.1, T=2) +Pa Pw^-p(void)`
  (P_w along the line, O_w and θ_sw held); one step = kinematics and state error, the QP of
  eq. 7 with its limit bounds (and dampers), the solve, the integration. Its mean is the
  solver's own per-step clock (`stats["mean_step_us"]`), which leaves out the per-segment
  set-up and the final validation (both printed apart).

Two scenes: no collision rows (a world that watches no pair), and 10 link–obstacle pairs
(four spheres around the arm, two pairs excluded, self pairs excluded, an influence
distance of 1 m so that all 10 are rows of every QP). Pink runs without collisions in
both. Same solver on both sides; the ratio is ours / pink's mean step time.

    python benchmarks/qp_step.py [--robot coman_right_arm] [--repeats 7] [--solvers daqp proxqp]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np
import pinocchio as pin

from a2ml_tamp import load_arm
from a2ml_tamp.backends.qp import QpSolver
from a2ml_tamp.backends.qp_solvers import qp_backend
from a2ml_tamp.language import parse, progress
from a2ml_tamp.scene import CollisionWorld, scene_from_data

SEGMENT = "Pw^p(linear, d=[0, 0, 1], S=0.1, T=2) +Pa Pw^-p(void, T=2)"
DT, DURATION, DISTANCE = 0.01, 2.0, 0.1
TARGETS = {"none": 0.3, "pairs": 0.5}


def pink_step_times(arm, solver: str) -> list[float]:  # type: ignore[no-untyped-def]
    """Per-step times [s] of pink on the wrist line."""
    import pink
    from pink.tasks import FrameTask, PostureTask

    model = arm.model.copy()
    data = model.createData()
    q0 = np.array(arm.home)
    pin.forwardKinematics(model, data, q0)
    pose = arm.pose(q0)
    wrist_with_hand = pin.SE3(pose.O_w, pose.wrist)
    model.addFrame(
        pin.Frame("bench_wrist", 7, data.oMi[7].inverse() * wrist_with_hand, pin.FrameType.OP_FRAME)
    )
    data = model.createData()
    configuration = pink.Configuration(model, data, q0)
    frame_task = FrameTask("bench_wrist", position_cost=1.0, orientation_cost=1.0)
    posture_task = PostureTask(cost=1e-3)
    posture_task.set_target(q0)
    start = configuration.get_transform_frame_to_world("bench_wrist").copy()
    tasks = [frame_task, posture_task]
    steps = round(DURATION / DT)
    sigma = progress(DT * np.arange(1, steps + 1), DURATION)[0]
    times = []
    for k in range(steps):
        began = time.perf_counter()
        target = start.copy()
        target.translation = start.translation + np.array([0.0, 0.0, DISTANCE * sigma[k]])
        frame_task.set_target(target)
        velocity = pink.solve_ik(configuration, tasks, DT, solver=solver)
        configuration.integrate_inplace(velocity, DT)
        times.append(time.perf_counter() - began)
    final = configuration.get_transform_frame_to_world("bench_wrist").translation
    error = np.linalg.norm(final - start.translation - np.array([0.0, 0.0, DISTANCE]))
    if error > 5e-3:
        raise SystemExit(f"pink did not track the line (end error {error:.4f} m)")
    return times


def worlds(arm) -> dict[str, tuple[CollisionWorld, float]]:  # type: ignore[no-untyped-def]
    """The two scenes: (world, influence distance [m])."""
    bare = CollisionWorld(arm)
    no_rows = CollisionWorld(arm, exclude=[pair.names for pair in bare.pairs])
    wrist = arm.pose(arm.home).wrist
    spheres = [
        {
            "name": f"ball{i}",
            "shape": "sphere",
            "radius": 0.02,
            "pose": {
                "xyz": (wrist + np.array([0.3 * math.cos(a), 0.3 * math.sin(a), 0.1])).tolist()
            },
        }
        for i, a in enumerate(np.linspace(0.0, 2.0 * math.pi, 4, endpoint=False))
    ]
    scene = scene_from_data({"obstacles": spheres})
    full = CollisionWorld(arm, scene)
    link_pairs = [pair.names for pair in full.pairs if pair.kind == "obstacle"]
    self_pairs = [pair.names for pair in full.pairs if pair.kind == "self"]
    excluded = self_pairs + link_pairs[: len(link_pairs) - 10]
    ten = CollisionWorld(arm, scene, exclude=excluded)
    if len(ten.pairs) != 10 or ten.clearance(arm.home) <= 0.0:
        raise SystemExit(f"the 10-pair scene has {len(ten.pairs)} pairs on {arm.name}")
    return {"none": (no_rows, 0.05), "pairs": (ten, 1.0)}


def ours(arm, world, influence: float, solver: str) -> dict[str, float]:  # type: ignore[no-untyped-def]
    result = QpSolver(solver=solver, influence_distance=influence).solve(
        arm, world, parse(SEGMENT), arm.home, time_budget=60.0
    )
    if not result.reached:
        raise SystemExit(f"our solver did not reach the line's end: {result.message}")
    stats = result.stats
    steps = stats["steps"]
    return {
        "step": stats["mean_step_us"],
        "rows": stats["mean_collision_rows"],
        "setup_ms": 1e3 * (stats["solve_s"] - 1e-6 * stats["mean_step_us"] * steps),
        "validation_ms": 1e3 * stats["validation_s"],
    }


def isolated(arm, worlds_: dict, solver: str) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Best-of timings [µs] of the step's parts in isolation (hot caches: a lower bound)."""

    def best(function, count: int = 2000) -> float:  # type: ignore[no-untyped-def]
        for _ in range(100):
            function()
        results = []
        for _ in range(5):
            began = time.perf_counter()
            for _ in range(count):
                function()
            results.append((time.perf_counter() - began) / count)
        return 1e6 * min(results)

    q = np.array(arm.home)
    kinematics = arm.evaluator("cpsa")
    weights = [10.0] * 7
    world, influence = worlds_["pairs"]
    # the QPs of a drifting Jacobian, so that every solve sees new data (as in the loop)
    rng = np.random.default_rng(0)
    base, drift = rng.normal(size=(7, 7)), rng.normal(size=(7, 7))
    problems = []
    for k in range(64):
        jacobian = base + 0.01 * math.sin(0.1 * k) * drift
        problems.append((jacobian.T @ jacobian + 1e-6 * np.eye(7), 0.1 * rng.normal(size=7)))
    backend = qp_backend(solver, 7, 0)
    backend.box[0], backend.box[1] = -4.0, 4.0
    cycle = iter(problems * 10_000)

    def solve() -> None:
        hessian, linear = next(cycle)
        backend.solve(hessian, linear)

    return {
        "Arm.differential": best(lambda: arm.differential(q, "cpsa")),
        "Arm.evaluator(cpsa).update": best(lambda: kinematics.update(q, weights)),
        "distance_rows (10 pairs)": best(lambda: world.distance_rows(q, influence)),
        f"{solver} solve (7 vars, new data)": best(solve),
    }


def summary(values: list[float]) -> str:
    return f"{statistics.median(values):6.1f} ({min(values):.1f}–{max(values):.1f})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--robot", default="coman_right_arm")
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--solvers", nargs="+", default=["daqp", "proxqp"])
    args = parser.parse_args()
    arm = load_arm(args.robot)
    scenes = worlds(arm)
    print(
        f"{arm.name}: wrist 0.1 m up in {DURATION:g} s at dt = {DT:g} s "
        f"({round(DURATION / DT)} steps), {args.repeats} repeats; µs per step, median (min–max)"
    )
    verdicts = []
    for solver in args.solvers:
        pink_means, mine = [], {"none": [], "pairs": []}
        extra: dict[str, dict[str, float]] = {}
        for _ in range(args.repeats):
            pink_means.append(1e6 * statistics.fmean(pink_step_times(arm, solver)[5:]))
            for scene, (world, influence) in scenes.items():
                extra[scene] = ours(arm, world, influence, solver)
                mine[scene].append(extra[scene]["step"])
        pink_median = statistics.median(pink_means)
        print(f"\n[{solver}]")
        print(f"  pink FrameTask + PostureTask      {summary(pink_means)}")
        for scene, label in (("none", "no collision rows"), ("pairs", "10 link–obstacle pairs")):
            ratio = statistics.median(mine[scene]) / pink_median
            ok = ratio <= TARGETS[scene]
            verdicts.append(ok)
            print(
                f"  ours, {label:<24}    {summary(mine[scene])}   ratio {ratio:.2f} "
                f"(target ≤ {TARGETS[scene]:.1f}: {'met' if ok else 'MISSED'}; "
                f"{extra[scene]['rows']:.0f} rows per QP)"
            )
        print(
            f"  ours, per segment: set-up {extra['none']['setup_ms']:.1f} ms, validation "
            f"{extra['none']['validation_ms']:.1f} ms (not in the step time)"
        )
        print("  parts in isolation (hot loop of one call, a lower bound):")
        for name, value in isolated(arm, scenes, solver).items():
            print(f"    {name:<36} {value:6.1f}")
    print("\nall targets met" if all(verdicts) else "\nsome targets missed (see above)")


if __name__ == "__main__":
    main()
