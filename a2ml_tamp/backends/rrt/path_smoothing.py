"""Post-processing of a sampled path that keeps every check the planner made: greedy
shortcutting, then corner rounding (Chaikin's corner cutting, 1974), each new straight
motion accepted only if the planner's own motion check passes.

An RRT path is a polyline: traversed at a non-zero speed, each corner is a jump of the joint
velocities. Corner cutting replaces the corner at p_i by the chord from ¼ before it to ¼
after it (R = ¾ p_i + ¼ p_{i−1}, Q = ¾ p_i + ¼ p_{i+1}); the two pieces left of the old
segments are parts of motions already validated, so only the chord is checked, and a chord
that fails keeps its corner. Repeated, the turn at each vertex roughly halves per pass: the
polyline tends to the quadratic B-spline of its vertices, whose tangent is continuous.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

MotionCheck = Callable[[np.ndarray, np.ndarray], bool]
Interpolate = Callable[[np.ndarray, np.ndarray, float], np.ndarray]


def linear(x1: np.ndarray, x2: np.ndarray, fraction: float) -> np.ndarray:
    """The straight-line interpolation of joint space."""
    return x1 + fraction * (x2 - x1)


def shortcut(
    path: list[np.ndarray], motion_is_valid: MotionCheck, deadline: float
) -> list[np.ndarray]:
    """Greedy shortcutting with the planner's own motion check (so it keeps the path
    constraint): from each kept waypoint, jump to the farthest one it connects to directly."""
    kept = [path[0]]
    i = 0
    while i < len(path) - 1:
        j = len(path) - 1
        while (
            j > i + 1 and time.perf_counter() < deadline and not motion_is_valid(path[i], path[j])
        ):
            j -= 1
        if time.perf_counter() >= deadline:
            j = i + 1
        kept.append(path[j])
        i = j
    return kept


def round_corners(
    path: list[np.ndarray],
    motion_is_valid: MotionCheck,
    interpolate: Interpolate,
    deadline: float,
    passes: int = 6,
) -> list[np.ndarray]:
    """`passes` rounds of corner cutting (see the module docstring); the ends stay where they
    are, and a round stops short (corners kept) once `deadline` [perf_counter] is reached."""
    for _ in range(passes):
        if len(path) < 3:
            return path
        rounded = [path[0]]
        for i in range(1, len(path) - 1):
            before, corner, after = path[i - 1], path[i], path[i + 1]
            # a quarter of each neighbouring segment, half of it for an end segment, so the
            # cuts of two neighbouring corners never overlap
            enter = interpolate(corner, before, 0.5 if i == 1 else 0.25)
            leave = interpolate(corner, after, 0.5 if i == len(path) - 2 else 0.25)
            if time.perf_counter() < deadline and motion_is_valid(enter, leave):
                rounded += [enter, leave]
            else:
                rounded += [enter, corner, leave]
        rounded.append(path[-1])
        path = rounded
    return path
