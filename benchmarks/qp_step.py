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

The 1 s segment: the same wrist line in T = 1 s; ours is the wall time of one
`QpSolver.solve` (set-up, steps, settle phase and validation), pink's the wall time of its
`Configuration` and tasks plus its loop over the same 1 s (100 steps).

Two scenes: no collision rows (a world that watches no pair), and 10 link–obstacle pairs
(four spheres around the arm, two pairs excluded, self pairs excluded, an influence
distance of 1 m so that all 10 are rows of every QP). Pink runs without collisions in
both. Same solver on both sides; the ratio is ours / pink's mean step time.

    python benchmarks/qp_step.py [--robot coman_right_arm] [--repeats 7] [--solvers daqp proxqp]

or as the `qp` suite of `python benchmarks/run.py` (proxqp and daqp, ours and pink interleaved).
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import numpy as np
import pinocchio as pin

from a2ml_tamp import load_arm
from a2ml_tamp.backends.qp.kernel import qp_backend
from a2ml_tamp.backends.qp.solver import QpSolver
from a2ml_tamp.language import parse, progress
from a2ml_tamp.scene import CollisionWorld, scene_from_data

SEGMENT = "Pw^p(linear, d=[0, 0, 1], S=0.1, T={T:g}) +Pa Pw^-p(void, T={T:g})"
DT, DURATION, DISTANCE = 0.01, 2.0, 0.1
SEGMENT_DURATION = 1.0  # [s] the whole-segment comparison
TARGETS = {"none": 0.3, "pairs": 0.5}
SUITE_SOLVERS = ("proxqp", "daqp")


def segment_text(duration: float = DURATION) -> str:
    """Our segment: the wrist centre 0.1 m up in `duration` s, the rest held."""
    return SEGMENT.format(T=duration)


def pink_model(arm):  # type: ignore[no-untyped-def]
    """The arm's model with a frame at the wrist centre carrying the hand's orientation."""
    model = arm.model.copy()
    data = model.createData()
    q0 = np.array(arm.home)
    pin.forwardKinematics(model, data, q0)
    pose = arm.pose(q0)
    wrist_with_hand = pin.SE3(pose.O_w, pose.wrist)
    model.addFrame(
        pin.Frame("bench_wrist", 7, data.oMi[7].inverse() * wrist_with_hand, pin.FrameType.OP_FRAME)
    )
    return model


def pink_run(arm, model, solver: str, duration: float = DURATION) -> tuple[list[float], float]:  # type: ignore[no-untyped-def]
    """Pink on the wrist line over `duration` s: (per-step times [s], total wall time [s]
    including its Configuration and tasks)."""
    import pink
    from pink.tasks import FrameTask, PostureTask

    began_total = time.perf_counter()
    q0 = np.array(arm.home)
    configuration = pink.Configuration(model, model.createData(), q0)
    frame_task = FrameTask("bench_wrist", position_cost=1.0, orientation_cost=1.0)
    posture_task = PostureTask(cost=1e-3)
    posture_task.set_target(q0)
    start = configuration.get_transform_frame_to_world("bench_wrist").copy()
    tasks = [frame_task, posture_task]
    steps = round(duration / DT)
    sigma = progress(DT * np.arange(1, steps + 1), duration)[0]
    times = []
    for k in range(steps):
        began = time.perf_counter()
        target = start.copy()
        target.translation = start.translation + np.array([0.0, 0.0, DISTANCE * sigma[k]])
        frame_task.set_target(target)
        velocity = pink.solve_ik(configuration, tasks, DT, solver=solver)
        configuration.integrate_inplace(velocity, DT)
        times.append(time.perf_counter() - began)
    total = time.perf_counter() - began_total
    final = configuration.get_transform_frame_to_world("bench_wrist").translation
    error = np.linalg.norm(final - start.translation - np.array([0.0, 0.0, DISTANCE]))
    if error > 5e-3:
        raise SystemExit(f"pink did not track the line (end error {error:.4f} m)")
    return times, total


def pink_step_times(arm, solver: str) -> list[float]:  # type: ignore[no-untyped-def]
    """Per-step times [s] of pink on the 2 s wrist line."""
    return pink_run(arm, pink_model(arm), solver)[0]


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


def ours(arm, world, influence: float, solver: str, duration: float = DURATION) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Our solver on the wrist line: mean step [µs], collision rows, set-up and validation
    [ms], and the wall time of the whole `solve` [s]."""
    segment = parse(segment_text(duration))
    began = time.perf_counter()
    result = QpSolver(solver=solver, influence_distance=influence).solve(
        arm, world, segment, arm.home, time_budget=60.0
    )
    wall = time.perf_counter() - began
    if not result.reached:
        raise SystemExit(f"our solver did not reach the line's end: {result.message}")
    stats = result.stats
    steps = stats["steps"]
    return {
        "wall_s": wall,
        "steps": steps,
        "step": stats["mean_step_us"],
        "rows": stats["mean_collision_rows"],
        "setup_ms": 1e3 * (stats["solve_s"] - 1e-6 * stats["mean_step_us"] * steps),
        "validation_ms": 1e3 * stats["validation_s"],
    }


def isolated(arm, worlds_: dict, solver: str, count: int = 2000) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Best-of timings [µs] of the step's parts in isolation (hot caches: a lower bound)."""

    def best(function, count: int = count) -> float:  # type: ignore[no-untyped-def]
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


def run(quick: bool) -> harness.SuiteResult:
    """Proxqp and daqp: the step and the 1 s segment, ours and pink interleaved."""
    repeats = 2 if quick else 7
    arm = load_arm("coman_right_arm")
    scenes = worlds(arm)
    model = pink_model(arm)
    suite = harness.SuiteResult("qp", "QP (eq. 7) beside pin-pink: one step and a 1 s segment")
    steps = harness.Table(
        f"{arm.name}, wrist 0.1 m up, dt = {DT:g} s; median (min–max) over {repeats} repeats",
        ("solver", "figure", "ours", "pink", "ratio", "ours: detail"),
    )
    parts = harness.Table(
        "Parts of our step in isolation (hot loop of one call, best of 5: a lower bound)",
        ("solver", "part", "µs per call"),
    )
    segment_s = SEGMENT_DURATION
    for solver in SUITE_SOLVERS:
        last: dict[str, dict[str, float]] = {}

        def mine(
            key: str, scene: str, duration: float, solver: str = solver, last: dict = last
        ) -> float:
            world, influence = scenes[scene]
            last[key] = ours(arm, world, influence, solver, duration)
            return last[key]["wall_s"] if key.startswith("segment") else 1e-6 * last[key]["step"]

        def theirs(duration: float, whole: bool, solver: str = solver) -> float:
            times, total = pink_run(arm, model, solver, duration)
            return total if whole else statistics.fmean(times[5:])

        timings = harness.interleaved(
            {
                "pink step": lambda _, f=theirs: f(DURATION, False),
                "step none": lambda _, f=mine: f("step none", "none", DURATION),
                "step pairs": lambda _, f=mine: f("step pairs", "pairs", DURATION),
                "pink segment": lambda _, f=theirs: f(segment_s, True),
                "segment none": lambda _, f=mine: f("segment none", "none", segment_s),
                "segment pairs": lambda _, f=mine: f("segment pairs", "pairs", segment_s),
            },
            repeats,
        )
        figures = (
            ("step", "step none", "pink step", "one step, no collision rows"),
            ("step", "step pairs", "pink step", "one step, 10 link–obstacle pairs"),
            ("segment", "segment none", "pink segment", f"{segment_s:g} s segment, no pairs"),
            ("segment", "segment pairs", "pink segment", f"{segment_s:g} s segment, 10 pairs"),
        )
        for kind, key, peer_key, label in figures:
            row = harness.Row(f"QP {label} ({solver})", timings[key], timings[peer_key], "(pink)")
            suite.rows.append(row)
            info = last[key]
            detail = (
                f"{info['rows']:.0f} rows per QP"
                if kind == "step"
                else f"{info['steps']:.0f} steps (incl. settle), set-up {info['setup_ms']:.1f} ms, "
                f"validation {info['validation_ms']:.1f} ms"
            )
            steps.add(
                solver,
                label,
                timings[key],
                timings[peer_key],
                harness.format_ratio(row.ratio),
                detail,
            )
        for name, value in isolated(arm, scenes, solver, 300 if quick else 2000).items():
            parts.add(solver, name, f"{value:.1f}")
    suite.tables += [steps, parts]
    suite.notes.append(
        "Pink: a `FrameTask` at the wrist centre with the hand's orientation (costs 1) plus a "
        "`PostureTask` (1e-3), default limits, no collisions. Ours: `QpSolver` on "
        f"`{segment_text(segment_s)}`. The step figure is the mean step of the {DURATION:g} s "
        "line (ours: the solver's own step clock, set-up and validation apart; pink: the loop "
        f"body). The segment figure is the wall time of the whole {segment_s:g} s motion: ours "
        "one `QpSolver.solve` (set-up, steps, settle phase, validation of the trajectory), "
        f"pink its `Configuration` and tasks plus {round(segment_s / DT)} steps. Same QP solver "
        "on both sides."
    )
    return suite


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
