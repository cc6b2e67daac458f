"""Per-query cost of the scene layer on every shipped arm: full distance sets, clearance,
collision test and distance rows (with their Jacobians), against 0, 10 and 64 obstacles.
Run: `python benchmarks/scene_distances.py [--calls N] [--repeats R]`.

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
import platform
import statistics
import time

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


def per_call_us(function, arguments, repeats: int) -> tuple[float, float, float]:
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for args in arguments:
            function(*args)
        samples.append((time.perf_counter() - start) / len(arguments) * 1e6)
    return statistics.median(samples), min(samples), max(samples)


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calls", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--influence", type=float, default=0.1, help="distance_rows [m]")
    options = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}"
    )
    print(
        f"{'robot':<20} {'obst':>4} {'pairs':>5} {'query':<22} "
        f"{'median µs':>9} {'min':>7} {'max':>7}"
    )
    rng = np.random.default_rng(0)
    for name in robot_names():
        arm = load_arm(name)
        qs = rng.uniform(arm.lower + 0.05, arm.upper - 0.05, size=(options.calls, 7))
        arguments = [(q,) for q in qs]
        for count in (0, 10, 64):
            scene = random_scene(arm, count, rng)
            world = CollisionWorld(arm, scene)
            rows = (
                ("distances (all pairs)", world.distances),
                ("clearance", world.clearance),
                ("in_collision", world.in_collision),
                (
                    f"distance_rows({options.influence})",
                    lambda q, w=world: w.distance_rows(q, options.influence),
                ),
            )
            near = np.mean([len(world.distance_rows(q, options.influence).pairs) for q in qs])
            free = [(q,) for q in qs if world.clearance(q) > 0.0]
            for query, function in (*rows, ("in_collision (free q)", world.in_collision)):
                chosen = free if query.endswith("(free q)") else arguments
                if not chosen:
                    continue
                median, low, high = per_call_us(function, chosen, options.repeats)
                print(
                    f"{name:<20} {count:>4} {len(world.pairs):>5} {query:<22} "
                    f"{median:>9.1f} {low:>7.1f} {high:>7.1f}"
                )
            print(
                f"{'':<20} {'':>4} {'':>5} mean rows within {options.influence} m: {near:.1f}; "
                f"collision-free configurations: {len(free)} of {len(qs)}"
            )


if __name__ == "__main__":
    main()
