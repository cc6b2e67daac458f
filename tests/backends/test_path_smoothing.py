"""Corner rounding keeps the ends and every check, and smooths the turns it may smooth."""

from __future__ import annotations

import itertools
import math

import numpy as np

from a2ml_tamp.backends.rrt.path_smoothing import linear, round_corners, shortcut

FAR = math.inf


def _turns(path: list[np.ndarray]) -> list[float]:
    """The angle [rad] between consecutive segments at each interior vertex."""
    out = []
    for a, b, c in zip(path, path[1:], path[2:], strict=False):
        u, v = b - a, c - b
        out.append(math.acos(np.clip(u @ v / np.linalg.norm(u) / np.linalg.norm(v), -1, 1)))
    return out


def test_a_right_angle_is_cut_into_small_turns_that_stay_near_the_corner():
    path = [np.array([0.0, 0.0]), np.array([1.0, 0.0]), np.array([1.0, 1.0])]
    rounded = round_corners(path, lambda a, b: True, linear, FAR, passes=6)
    np.testing.assert_array_equal(rounded[0], path[0])
    np.testing.assert_array_equal(rounded[-1], path[-1])
    assert max(_turns(rounded)) < math.radians(90) / 8  # each pass roughly halves the turns
    # the curve is the quadratic B-spline of the three vertices: it passes (0.75, 0.25) at
    # its middle, between the corner (1, 0) and the chord's midpoint (0.5, 0.5)
    middle = min(rounded, key=lambda p: abs(p[0] + p[1] - 1.0))
    np.testing.assert_allclose(middle, [0.75, 0.25], atol=0.02)


def test_a_chord_the_check_refuses_keeps_its_corner():
    # an obstacle at the inside of the corner: no chord may cross the square x > 0.6, y < 0.4
    def blocked(a: np.ndarray, b: np.ndarray) -> bool:
        samples = [a + t * (b - a) for t in np.linspace(0.0, 1.0, 50)]
        return any(p[0] > 0.6 and p[1] < 0.4 and p[1] > 0.0 and p[0] < 1.0 for p in samples)

    path = [np.array([0.0, 0.0]), np.array([1.0, 0.0]), np.array([1.0, 1.0])]
    checked: list[tuple[np.ndarray, np.ndarray]] = []

    def motion_is_valid(a: np.ndarray, b: np.ndarray) -> bool:
        checked.append((a, b))
        return not blocked(a, b)

    rounded = round_corners(path, motion_is_valid, linear, FAR, passes=4)
    assert any(np.array_equal(p, [1.0, 0.0]) for p in rounded)  # the corner stays
    for a, b in itertools.pairwise(rounded):
        assert not blocked(a, b)
    assert checked  # every chord went through the check


def test_shortcut_then_rounding_with_no_time_left_changes_nothing_it_cannot_check():
    path = [np.array([0.0]), np.array([1.0]), np.array([0.5]), np.array([2.0])]
    assert len(shortcut(path, lambda a, b: True, FAR)) == 2
    unchanged = round_corners(path, lambda a, b: True, linear, deadline=0.0, passes=3)
    # past the deadline every corner is kept (the cuts beside it lie on checked segments)
    assert all(any(np.array_equal(p, q) for q in unchanged) for p in path)
