"""The self-collision matrix, found by sampling as MoveIt's setup assistant does.

Candidate pairs: every two collision bodies of the arm (by link) of which at least one moves
and that are not on the same joint. Each is classified as
  * adjacent: on neighbouring joints (j, j + 1; the static surroundings count as joint 0),
    which the collision world never checks anyway;
  * always: in contact in at least `ALWAYS_FRACTION` of the sampled configurations
    (links that overlap by construction, e.g. the forearm and the hand around a spherical
    wrist, whose hulls stay within millimetres of each other whatever the wrist does);
  * never: in contact in none of them (checking them would only cost time);
and every other pair stays checked. "In contact" is closer than `margin` (default: the
planner's default safety distance, 1 cm): a pair the planner would always find too close is
one it could never move away from, and a pair never that close cannot stop a plan.
Configurations are drawn uniformly within the joint limits by numpy's default generator
seeded with `seed`, so a seed gives one matrix.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm.model import Arm

DEFAULT_SAMPLES = 10_000
DEFAULT_MARGIN = 0.01  # [m]: the action planner's default safety distance
ALWAYS_FRACTION = 0.95


@dataclass(frozen=True)
class CollisionMatrix:
    """Disabled pairs (link, link, reason) and the sampling that found them."""

    disabled: tuple[tuple[str, str, str], ...]
    checked: tuple[tuple[str, str], ...]
    samples: int
    seed: int
    margin: float = DEFAULT_MARGIN


def _link_of(arm: Arm, item: pin.GeometryObject) -> str:
    return str(arm.model.frames[item.parentFrame].name)


def sample_collision_matrix(
    arm: Arm, samples: int = DEFAULT_SAMPLES, seed: int = 0, margin: float = DEFAULT_MARGIN
) -> CollisionMatrix:
    """Classify every candidate self pair of `arm` by sampling (module docstring)."""
    geometry = arm.collision_model.copy()
    geometry.removeAllCollisionPairs()
    objects = list(geometry.geometryObjects)
    link_pairs: dict[tuple[str, str], list[int]] = {}
    adjacent: set[tuple[str, str]] = set()
    for i, first in enumerate(objects):
        for j in range(i + 1, len(objects)):
            second = objects[j]
            low, high = sorted((first, second), key=lambda item: int(item.parentJoint))
            if low.parentJoint == high.parentJoint:
                continue
            key = (_link_of(arm, low), _link_of(arm, high))
            if key[0] == key[1]:
                continue
            if high.parentJoint - low.parentJoint == 1:
                adjacent.add(key)
                continue
            geometry.addCollisionPair(pin.CollisionPair(i, j))
            link_pairs.setdefault(key, []).append(len(geometry.collisionPairs) - 1)
    data = arm.model.createData()
    geometry_data = geometry.createData()
    for request in geometry_data.collisionRequests:
        request.security_margin = margin  # "in contact": closer than the margin
    keys = list(link_pairs)
    hits = np.zeros(len(keys), dtype=int)
    active = list(range(len(keys)))  # pairs still possibly "always" or "never"
    rng = np.random.default_rng(seed)
    lower, upper = arm.lower, arm.upper
    for sample in range(samples):
        q = lower + rng.random(7) * (upper - lower)
        pin.updateGeometryPlacements(arm.model, data, geometry, geometry_data, q)
        still = []
        for k in active:
            collided = any(
                pin.computeCollision(geometry, geometry_data, index)
                for index in link_pairs[keys[k]]
            )
            hits[k] += int(collided)
            # a pair seen both free and colliding beyond the "always" tolerance stays checked
            free = sample + 1 - hits[k]
            if hits[k] > 0 and free > (1.0 - ALWAYS_FRACTION) * samples:
                continue
            still.append(k)
        active = still
    disabled = [(a, b, "adjacent") for a, b in sorted(adjacent)]
    checked = []
    for k, key in enumerate(keys):
        if hits[k] == 0:
            disabled.append((*key, "never"))
        elif hits[k] >= ALWAYS_FRACTION * samples:
            disabled.append((*key, "always"))
        else:
            checked.append(key)
    return CollisionMatrix(tuple(disabled), tuple(checked), samples, seed, margin)
