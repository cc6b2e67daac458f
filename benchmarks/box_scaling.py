"""How the time of a task grows with its number of actions: n = 1, 2, 4, 8, 16 posts to push,
solved end to end through `a2ml_tamp.solve` (symbolic planning, grounding, decomposition, the
solvers, validation), Centauro's right arm, pyperplan.

    python benchmarks/box_scaling.py [--repeats R]   (or the `boxes` suite of run.py)

The task family is benchmarks/tasks/push_boxes.domain.pddl: per post, four actions (above
it, down, the push, up), 4n − 1 in a plan (the last lift is not needed). The posts (3 × 3 ×
16 cm, on a table 0.50 m below the shoulder) stand in rows 8.5 cm apart, 14 cm apart within
a row, each row shifted by half of that: the hand (a 9 cm ball) goes down behind a post
between the two posts of the row behind, and a post pushed 3 cm stays 1 cm clear of the
hand that pushes the post two rows ahead; so no push touches another post, whatever order
the planner picks, and no plan replans. The n-post problem holds the first n posts of
`POSTS` (rows from the near one, each from the right). The time is measured in a warm
process (the planner worker started, caches filled by one solve first); the sizes are
interleaved within each repeat. A line is fitted to the medians against the number of
actions (numpy.polyfit) and its R² says how linear the growth is.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import matplotlib.pyplot as plt
from obstacle_scaling import linear_fit, verdict

DOMAIN = Path(__file__).resolve().parent / "tasks" / "push_boxes.domain.pddl"
ROBOT = "centauro_right_arm"
COUNTS = (1, 2, 4, 8, 16)
TABLE_TOP = -0.50  # [m] below the shoulder centre
POST_SIZE = (0.03, 0.03, 0.16)  # [m]
ROWS: tuple[tuple[float, tuple[float, ...]], ...] = (
    # (x of the row, the posts' y), relative to the shoulder centre [m]
    (0.22, (-0.40, -0.26, 0.16, 0.30)),  # the middle of the near row is too close to the body
    (0.305, (-0.33, -0.19, -0.05, 0.09, 0.23)),
    (0.39, (-0.26, -0.12, 0.02, 0.16, 0.30)),
    (0.475, (-0.19, -0.05, 0.09)),
)
POSTS: tuple[tuple[float, float], ...] = tuple((x, y) for x, ys in ROWS for y in ys)
TIMEOUT = 300.0


def scene_data(count: int) -> dict:  # type: ignore[type-arg]
    """The scene of the `count`-post problem (the shoulder frame of push_box's scenes)."""
    width, depth, height = POST_SIZE
    return {
        "frame": "shoulder",
        "obstacles": [
            {
                "name": "table",
                "shape": "box",
                "size": [0.60, 1.20, 0.04],
                "pose": {"xyz": [0.50, -0.05, TABLE_TOP - 0.02]},
            }
        ],
        "objects": [
            {
                "name": f"post-{index}",
                "shape": "box",
                "size": [width, depth, height],
                "pose": {"xyz": [x, y, TABLE_TOP + height / 2]},
            }
            for index, (x, y) in enumerate(POSTS[:count])
        ],
    }


def problem_text(count: int) -> str:
    """The `count`-post problem: every post pushed."""
    posts = " ".join(f"post-{i}" for i in range(count))
    goal = " ".join(f"(pushed post-{i})" for i in range(count))
    return (
        f"(define (problem posts_{count}) (:domain push_boxes)\n"
        f"  (:objects {posts} - box)\n  (:init (hand-up))\n  (:goal (and {goal})))"
    )


def solve_posts(count: int, seed: int = 0):  # type: ignore[no-untyped-def]
    """The `count`-post task solved once (a TaskResult)."""
    from a2ml_tamp import solve

    return solve(
        DOMAIN,
        problem_text(count),
        scene=scene_data(count),
        robot=ROBOT,
        timeout_s=TIMEOUT,
        seed=seed,
        max_replans=0,
    )


def measure(repeats: int, counts: tuple[int, ...] = COUNTS) -> dict:  # type: ignore[type-arg]
    """Per count: total, symbolic and geometric timings, actions, replans, verification."""
    solve_posts(1)  # warm-up: the planner worker, the domain's parse tree
    symbolic: dict[int, list[float]] = {count: [] for count in counts}
    geometric: dict[int, list[float]] = {count: [] for count in counts}
    facts: dict[int, dict[str, object]] = {}

    def one(count: int) -> Callable[[int], float]:
        def sample(_: int) -> float:
            began = time.perf_counter()
            result = solve_posts(count)
            wall = time.perf_counter() - began
            if result.status != "solved" or result.replans or not result.verification["ok"]:
                raise RuntimeError(f"{count} posts: {result.status} {result.message}")
            symbolic[count].append(result.timings["symbolic_s"])
            geometric[count].append(result.timings["geometric_s"])
            facts[count] = {
                "actions": len(result.steps),
                "duration": result.trajectory.duration,
                "min_clearance": result.verification["min_clearance"],
            }
            return wall

        return sample

    timings = harness.interleaved({count: one(count) for count in counts}, repeats)
    return {
        "counts": list(counts),
        "total": [timings[count] for count in counts],
        "symbolic": [harness.Timing.of(symbolic[count]) for count in counts],
        "geometric": [harness.Timing.of(geometric[count]) for count in counts],
        "actions": [facts[count]["actions"] for count in counts],
        "duration": [facts[count]["duration"] for count in counts],
        "min_clearance": [facts[count]["min_clearance"] for count in counts],
    }


def plot(results: dict, path: Path) -> None:  # type: ignore[type-arg]
    """Total time against actions (median, min–max, fitted line) and its split."""
    actions = np.array(results["actions"])
    figure, axes = plt.subplots(1, 2, figsize=(10, 4))
    total = np.array([t.median for t in results["total"]])
    low = total - np.array([t.low for t in results["total"]])
    high = np.array([t.high for t in results["total"]]) - total
    axes[0].errorbar(actions, total, yerr=[low, high], fmt="o", capsize=3, label="median, min–max")
    slope, intercept, r2 = linear_fit(list(actions), list(total))
    line = np.linspace(0, actions.max(), 50)
    axes[0].plot(
        line, slope * line + intercept, "--", label=f"fit: {slope * 1e3:.0f} ms/action, R²={r2:.3f}"
    )
    axes[0].set_xlabel("actions in the plan (4 per post − 1)")
    axes[0].set_ylabel("wall time of one solve [s]")
    axes[0].set_title("push n posts, end to end (Centauro)")
    axes[0].legend(fontsize=8)
    for key, label in (("symbolic", "symbolic planning"), ("geometric", "geometric refinement")):
        axes[1].plot(actions, [t.median for t in results[key]], "o-", label=label)
    axes[1].set_xlabel("actions in the plan")
    axes[1].set_ylabel("time [s] (median)")
    axes[1].set_yscale("log")
    axes[1].set_title("where it goes")
    axes[1].legend(fontsize=8)
    for axis in axes:
        axis.grid(True, alpha=0.3)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def run(quick: bool, repeats: int | None = None) -> harness.SuiteResult:
    repeats = repeats or (1 if quick else 5)
    counts = (1, 4, 16) if quick else COUNTS
    results = measure(repeats, counts)
    suite = harness.SuiteResult("boxes", "Scaling with the number of actions (1–16 posts to push)")
    table = harness.Table(
        f"Wall time of one solve, median (min–max) over {repeats} repeats",
        ("posts", "actions", "total", "symbolic", "geometric", "per action", "motion", "clearance"),
    )
    for index, count in enumerate(counts):
        total = results["total"][index]
        actions = results["actions"][index]
        clearance = results["min_clearance"][index]
        table.add(
            count,
            actions,
            total,
            results["symbolic"][index],
            results["geometric"][index],
            harness.format_seconds(total.median / actions),
            f"{results['duration'][index]:.1f} s",
            harness.NO_VALUE if clearance is None else f"{1e3 * clearance:.1f} mm",
        )
    suite.tables.append(table)
    slope, intercept, r2 = linear_fit(results["actions"], [t.median for t in results["total"]])
    suite.notes.append(
        f"**End to end:** {harness.format_seconds(intercept)} + "
        f"{harness.format_seconds(slope)} per action (R² = {r2:.3f}): the time {verdict(r2)} "
        f"in the number of actions. Every run solved with no replan and a verified trajectory; "
        f"the symbolic share stays small (pyperplan's search over n independent posts)."
    )
    suite.rows.append(
        harness.Row(
            f"push {counts[-1]} posts ({results['actions'][-1]} actions), end to end",
            results["total"][-1],
            results["total"][0],
            f"(1 post, {results['actions'][0]} actions)",
            note=f"{harness.format_seconds(slope)} per action, R² {r2:.3f}",
        )
    )
    harness.FIGURES.mkdir(parents=True, exist_ok=True)
    path = harness.FIGURES / "box_scaling.png"
    plot(results, path)
    suite.figures.append(path)
    return suite


def main() -> None:
    harness.script_main(run, __doc__, "--repeats", 5)


if __name__ == "__main__":
    main()
