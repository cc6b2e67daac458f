"""How the time of one segment grows with the number of obstacles: a QP segment and an RRT
segment against 0, 1, 2, 4, 8, 16, 32, 64 spheres placed away from the path.
Run: `python benchmarks/obstacle_scaling.py [--repeats R]` (or as the `obstacles` suite of run.py).

The segments are those of the QP and RRT comparisons (`qp_step.py`, `rrt_vs_ompl.py`) without
their obstacles: the wrist 0.1 m up in 1 s (QP, proxqp, default options) and COMAN from home to
the RRT task's goal (RRT, full solve). The spheres (radius 3 cm, seeded) are drawn 0.15–0.7 m
from the shoulder and kept only if they stay at least 12 cm from every arm body along both
motions (the QP's trajectory without obstacles and the straight joint-space motion of the RRT
task), so they never become damper rows or block a motion: what grows is the cost of watching
them. The n-obstacle scene holds the first n spheres. A line is fitted to the medians
(numpy.polyfit) and its R² says how linear the growth is.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import matplotlib
import numpy as np

matplotlib.use("Agg")
import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import matplotlib.pyplot as plt
import qp_step
import rrt_vs_ompl
from rrt_vs_ompl import TIME_BUDGET

from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.qp.solver import QpSolver
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.language import parse
from a2ml_tamp.scene import CollisionWorld, scene_from_data

COUNTS = (0, 1, 2, 4, 8, 16, 32, 64)
RADIUS = 0.03  # [m]
MARGIN = 0.12  # [m] least distance of a sphere to the arm along both motions
QP_DURATION = 1.0


def spheres_away_from(arm: Arm, motions: list[np.ndarray], count: int, seed: int = 0) -> list:
    """`count` spheres (scene data) at least MARGIN from the arm at every configuration of
    `motions` (an (n, 7) array of samples each)."""
    rng = np.random.default_rng(seed)
    samples = np.vstack(motions)
    kept: list[dict] = []
    while len(kept) < count:
        candidates = []
        for k in range(4 * count):
            direction = rng.normal(size=3)
            direction /= np.linalg.norm(direction)
            centre = arm.shoulder_centre + rng.uniform(0.15, 0.7) * direction
            candidates.append(
                {
                    "name": f"sphere_{len(kept)}_{k}",
                    "shape": "sphere",
                    "radius": RADIUS,
                    "pose": {"xyz": centre.tolist()},
                }
            )
        world = CollisionWorld(arm, scene_from_data({"obstacles": candidates}))
        nearest = {c["name"]: np.inf for c in candidates}
        for q in samples:
            distances = world.distances(q)
            for distance, pair in zip(distances.distance.tolist(), distances.pairs, strict=True):
                if pair.kind == "obstacle":
                    nearest[pair.other_body] = min(nearest[pair.other_body], distance)
        for candidate in candidates:
            if nearest[candidate["name"]] >= MARGIN and len(kept) < count:
                candidate["name"] = f"sphere_{len(kept)}"
                kept.append(candidate)
    return kept


def linear_fit(counts: list[int], medians: list[float]) -> tuple[float, float, float]:
    """(slope [s per obstacle], intercept [s], R²) of the least-squares line."""
    slope, intercept = np.polyfit(counts, medians, 1)
    fitted = np.polyval([slope, intercept], counts)
    residual = float(np.sum((np.asarray(medians) - fitted) ** 2))
    total = float(np.sum((np.asarray(medians) - np.mean(medians)) ** 2))
    return float(slope), float(intercept), 1.0 - residual / total if total > 0 else 1.0


def measure(repeats: int, counts: tuple[int, ...] = COUNTS) -> dict:  # type: ignore[type-arg]
    """Per count: QP and RRT timings (interleaved), pairs, and outcomes."""
    arm = load_arm(rrt_vs_ompl.ROBOT)
    q_start, q_goal, _ = rrt_vs_ompl.task(arm)
    qp_segment = parse(qp_step.segment_text(QP_DURATION))
    rrt_segment = rrt_vs_ompl.goal_segment(arm, q_goal)
    qp_solver, rrt_solver = QpSolver(), get_solver("rrt")
    free = qp_solver.solve(arm, None, qp_segment, q_start, time_budget=30.0)
    straight = np.linspace(q_start, q_goal, 40)
    spheres = spheres_away_from(arm, [free.trajectory.q[::5], straight], max(counts))
    worlds = {
        count: CollisionWorld(arm, scene_from_data({"obstacles": spheres[:count]}))
        for count in counts
    }
    outcomes: dict[int, set[str]] = {count: set() for count in counts}

    def qp(count: int) -> Callable[[int], float]:
        def sample(_: int) -> float:
            began = time.perf_counter()
            result = qp_solver.solve(arm, worlds[count], qp_segment, q_start, time_budget=30.0)
            outcomes[count].add(f"qp {result.status.value}")
            return time.perf_counter() - began

        return sample

    def rrt(count: int) -> Callable[[int], float]:
        def sample(seed: int) -> float:
            began = time.perf_counter()
            result = rrt_solver.solve(
                arm, worlds[count], rrt_segment, q_start, time_budget=TIME_BUDGET, seed=seed
            )
            outcomes[count].add(f"rrt {result.status.value}")
            return time.perf_counter() - began

        return sample

    # every count and both solvers in each repeat: a slow phase of the machine hits them alike
    runs = {
        (kind, count): make(count) for count in counts for kind, make in (("qp", qp), ("rrt", rrt))
    }
    timings = harness.interleaved(runs, repeats)
    return {
        "counts": list(counts),
        "qp": [timings[("qp", count)] for count in counts],
        "rrt": [timings[("rrt", count)] for count in counts],
        "pairs": [len(worlds[count].pairs) for count in counts],
        "outcomes": [", ".join(sorted(outcomes[count])) for count in counts],
    }


def plot(results: dict, path) -> None:  # type: ignore[no-untyped-def, type-arg]
    """Median with min–max bars and the fitted line, one panel per solver."""
    figure, axes = plt.subplots(1, 2, figsize=(10, 4))
    counts = results["counts"]
    for axis, key, title in zip(
        axes, ("qp", "rrt"), ("QP segment (1 s)", "RRT segment"), strict=True
    ):
        timings = results[key]
        medians = np.array([t.median for t in timings]) * 1e3
        low = medians - np.array([t.low for t in timings]) * 1e3
        high = np.array([t.high for t in timings]) * 1e3 - medians
        axis.errorbar(
            counts, medians, yerr=[low, high], fmt="o", capsize=3, label="median, min–max"
        )
        slope, intercept, r2 = linear_fit(counts, list(medians))
        line = np.linspace(0, max(counts), 50)
        axis.plot(
            line, slope * line + intercept, "--", label=f"fit: {slope:.2f} ms/obstacle, R²={r2:.3f}"
        )
        axis.set_xlabel("obstacles (spheres away from the path)")
        axis.set_ylabel("wall time of one solve [ms]")
        axis.set_title(title)
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def verdict(r2: float) -> str:
    """What R² says of a line fitted to the medians."""
    if r2 >= 0.95:
        return "grows linearly"
    if r2 >= 0.8:
        return "grows roughly linearly (the fixed cost and the machine's noise blur the line)"
    return "is not well described by a line"


def run(quick: bool, repeats: int | None = None) -> harness.SuiteResult:
    repeats = repeats or (2 if quick else 25)
    counts = (0, 4, 16, 64) if quick else COUNTS
    results = measure(repeats, counts)
    suite = harness.SuiteResult("obstacles", "Scaling with the number of obstacles (0–64)")
    table = harness.Table(
        f"Wall time of one solve, median (min–max) over {repeats} repeats "
        f"(RRT: seeds 0–{repeats - 1})",
        ("obstacles", "pairs watched", "QP segment", "RRT segment", "outcomes"),
    )
    for count, pairs, qp, rrt, outcome in zip(
        counts, results["pairs"], results["qp"], results["rrt"], results["outcomes"], strict=True
    ):
        table.add(count, pairs, qp, rrt, outcome)
    suite.tables.append(table)
    for key, label in (("qp", "QP segment"), ("rrt", "RRT segment")):
        timings = results[key]
        slope, intercept, r2 = linear_fit(list(counts), [t.median for t in timings])
        suite.notes.append(
            f"**{label}:** {harness.format_seconds(intercept)} + "
            f"{harness.format_seconds(slope)} per obstacle (R² = {r2:.3f}): the time "
            f"{verdict(r2)} in the number of obstacles; 64 obstacles cost "
            f"{timings[-1].median / timings[0].median:.1f}× the empty scene."
        )
        suite.rows.append(
            harness.Row(
                f"{label} with {counts[-1]} obstacles",
                timings[-1],
                timings[0],
                "(the same, 0 obstacles)",
                note=f"slope {harness.format_seconds(slope)} per obstacle, R² {r2:.3f}",
            )
        )
    harness.FIGURES.mkdir(parents=True, exist_ok=True)
    path = harness.FIGURES / "obstacle_scaling.png"
    plot(results, path)
    suite.figures.append(path)
    return suite


def main() -> None:
    harness.script_main(run, __doc__, "--repeats", 25)


if __name__ == "__main__":
    main()
