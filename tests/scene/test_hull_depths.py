"""Penetration depths on a world with hulls are finite and are the full distance set's: coal's
EPA at GJK's 1e-10 tolerance ran out of iterations on some hull pairs and answered −DBL_MAX."""

from __future__ import annotations

import numpy as np

from a2ml_tamp.arm import load_arm
from a2ml_tamp.scene import Box, CollisionWorld, Cylinder, Obstacle, Pose, Scene, Sphere


def _cluttered(arm, count: int, seed: int) -> Scene:
    """`count` mixed obstacles 0.15–0.6 m from the shoulder."""
    rng = np.random.default_rng(seed)
    bodies = []
    for k in range(count):
        size = rng.uniform(0.02, 0.12, 3)
        shape = (Box(tuple(size)), Cylinder(size[0] / 2, size[1] * 3), Sphere(size[0] / 2))
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        centre = arm.shoulder_centre + rng.uniform(0.15, 0.6) * direction
        pose = Pose.from_xyz_rpy(centre, rng.uniform(-3, 3, 3))
        bodies.append(Obstacle(f"obstacle_{k}", shape[k % 3], pose))
    return Scene(obstacles=tuple(bodies))


def test_penetration_depths_on_hulls_are_finite_and_agree() -> None:
    arm = load_arm("g1_right_arm")  # its links' collision meshes, as convex hulls
    world = CollisionWorld(arm, _cluttered(arm, 10, 3))
    rng = np.random.default_rng(0)
    qs = rng.uniform(arm.lower + 0.05, arm.upper - 0.05, size=(300, 7))
    values = np.array([world.clearance(q) for q in qs])
    every = np.array([world.distances(q).distance.min() for q in qs])
    assert (values > 0).any() and (values < 0).sum() > 30  # penetrations are exercised
    assert np.all(np.abs(values) < 1.0) and np.all(np.abs(every) < 1.0)  # no −DBL_MAX
    np.testing.assert_allclose(values, every, atol=1e-5)
