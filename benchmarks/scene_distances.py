"""Per-query cost of the scene layer on every shipped arm: full distance sets, clearance,
collision test and distance rows (with their Jacobians), against 0, 10 and 64 obstacles.
Run: `python benchmarks/scene_distances.py [--calls N] [--repeats R]` (or as the `scene` suite
of run.py).

Each figure is the median over R repeats of N calls at N random configurations inside the
limits (min and max shown), in µs per call. Obstacles (boxes, cylinders, spheres, capsules
in turn, random sizes 2–12 cm and orientations) are placed at random in the arm's reach:
centres 0.15–0.6 m from the shoulder, so some are near the arm and most are not. Many random
configurations are in collision (the arm with itself, or with an obstacle), and the collision
test stops at the first colliding pair; `in_collision (free q)` times it on the
collision-free configurations alone, where it must test every pair.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Iterator
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import numpy as np

from a2ml_tamp import load_arm, robot_names
from a2ml_tamp.scene import (
    Box,
    Capsule,
    CollisionWorld,
    Cylinder,
    Obstacle,
    Pose,
    Scene,
    Sphere,
)

COUNTS = (0, 10, 64)
MAIN_ROBOT = "coman_right_arm"


def random_scene(arm, count: int, rng: np.random.Generator) -> Scene:
    """`count` obstacles of mixed shapes, centred 0.15–0.6 m from the shoulder."""
    obstacles = []
    for k in range(count):
        size = rng.uniform(0.02, 0.12, 3)
        shape = (
            Box(tuple(size)),
            Cylinder(size[0] / 2, size[1] * 3),
            Sphere(size[0] / 2),
            Capsule(size[0] / 2, size[1] * 2),
        )[k % 4]
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        centre = arm.shoulder_centre + rng.uniform(0.15, 0.6) * direction
        obstacles.append(
            Obstacle(f"obstacle_{k}", shape, Pose.from_xyz_rpy(centre, rng.uniform(-3, 3, 3)))
        )
    return Scene(obstacles=tuple(obstacles))


def measure(
    calls: int, repeats: int, influence: float
) -> Iterator[tuple[str, int, int, str, harness.Timing | None, str]]:
    """(robot, obstacles, pairs, query, timing, remark) for every arm, scene and query; a
    remark line (timing None) after each scene."""
    rng = np.random.default_rng(0)
    for name in robot_names():
        arm = load_arm(name)
        qs = rng.uniform(arm.lower + 0.05, arm.upper - 0.05, size=(calls, 7))
        arguments = [(q,) for q in qs]
        for count in COUNTS:
            scene = random_scene(arm, count, rng)
            world = CollisionWorld(arm, scene)
            queries: tuple[tuple[str, Callable[..., Any]], ...] = (
                ("distances (all pairs)", world.distances),
                ("clearance", world.clearance),
                ("in_collision", world.in_collision),
                (f"distance_rows({influence})", lambda q, w=world: w.distance_rows(q, influence)),
                ("in_collision (free q)", world.in_collision),
            )
            near = np.mean([len(world.distance_rows(q, influence).pairs) for q in qs])
            free = [(q,) for q in qs if world.clearance(q) > 0.0]
            for query, function in queries:
                chosen = free if query.endswith("(free q)") else arguments
                if chosen:
                    timing = harness.per_call_seconds(function, chosen, repeats)
                    yield name, count, len(world.pairs), query, timing, ""
            remark = (
                f"mean rows within {influence} m: {near:.1f}; "
                f"collision-free configurations: {len(free)} of {len(qs)}"
            )
            yield name, count, len(world.pairs), "", None, remark


MAIN_QUERIES = ("distance_rows(0.1)", "in_collision (free q)")


def run(quick: bool) -> harness.SuiteResult:
    """Every arm at 0, 10, 64 obstacles; COMAN's rows and free-q collision test at 10 and 64 go
    to the main table (no peer: coal through pinocchio is already the reference library)."""
    calls, repeats = (100, 2) if quick else (1000, 7)
    suite = harness.SuiteResult("scene", "Scene queries: distances, clearance, collision test")
    table = harness.Table(
        f"Per query, {calls} random configurations, median (min–max) over {repeats} repeats",
        ("robot", "obstacles", "pairs", "query", "time per call", "remark"),
    )
    for robot, count, pairs, query, timing, remark in measure(calls, repeats, 0.1):
        table.add(robot, count, pairs, query or harness.NO_VALUE, timing or "", remark)
        if robot == MAIN_ROBOT and count > 0 and query in MAIN_QUERIES and timing is not None:
            suite.rows.append(harness.Row(f"scene: {query}, {count} obstacles, {robot}", timing))
    suite.tables.append(table)
    suite.notes.append(
        "Obstacles: boxes, cylinders, spheres and capsules in turn, 2–12 cm, centred 0.15–0.6 m "
        "from the shoulder at random. Many random configurations collide, and the collision "
        "test stops at the first colliding pair; `in_collision (free q)` times it on the "
        "collision-free configurations alone, where it tests every pair."
    )
    return suite


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calls", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--influence", type=float, default=0.1, help="distance_rows [m]")
    options = parser.parse_args()
    print(f"machine: {harness.machine()}")
    print(f"{'robot':<20} {'obst':>4} {'pairs':>5} {'query':<22} {'median (min–max)':>26}")
    for robot, count, pairs, query, timing, remark in measure(
        options.calls, options.repeats, options.influence
    ):
        if timing is None:
            print(f"{'':<20} {'':>4} {'':>5} {remark}")
        else:
            print(f"{robot:<20} {count:>4} {pairs:>5} {query:<22} {timing!s:>26}")


if __name__ == "__main__":
    main()
