"""The transitional connection of eq. A.1."""

import math

import numpy as np
import pytest

from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import blend, transition_weight
from a2ml_tamp.trajectory import JointTrajectory

WEIGHTS = np.linspace(0.5, 1.5, 7)  # one per joint, so no two joints move alike


def sampled(q, qd, times: np.ndarray) -> JointTrajectory:
    return JointTrajectory(times, np.array([q(t) for t in times]), np.array([qd(t) for t in times]))


def first_q(t: float) -> np.ndarray:
    return np.sin(t) * WEIGHTS


def first_qd(t: float) -> np.ndarray:
    return np.cos(t) * WEIGHTS


def second_q(t: float) -> np.ndarray:
    return 0.3 + 0.5 * (t - 2.0) ** 2 * WEIGHTS


def second_qd(t: float) -> np.ndarray:
    return (t - 2.0) * WEIGHTS


def beta(t: float) -> tuple[float, float]:
    """eq. A.1 over the window [2, 3]."""
    return 0.5 * math.cos(math.pi * (t - 2.0)) + 0.5, -0.5 * math.pi * math.sin(math.pi * (t - 2.0))


def test_the_weight_falls_from_one_to_zero_with_flat_ends() -> None:
    b, rate = transition_weight([2.0, 2.5, 3.0, 1.0, 4.0], 2.0, 3.0)
    np.testing.assert_allclose(b, [1.0, 0.5, 0.0, 1.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(rate[[0, 2, 3, 4]], 0.0, atol=1e-15)
    assert rate[1] == pytest.approx(-math.pi / 2)  # the steepest point, mid-window
    times = np.linspace(2.0, 3.0, 1001)
    values, rates = transition_weight(times, 2.0, 3.0)
    np.testing.assert_allclose(np.gradient(values, times)[1:-1], rates[1:-1], atol=1e-5)
    with pytest.raises(A2mlError, match="t_s2 < t_e1"):
        transition_weight(0.0, 3.0, 2.0)


def test_blending_two_trajectories_on_different_grids() -> None:
    first = sampled(first_q, first_qd, np.linspace(0.0, 3.0, 301))  # ends at t_e1 = 3
    second = sampled(second_q, second_qd, np.linspace(2.0, 5.0, 232))  # starts at t_s2 = 2
    blended = blend(first, second, 2.0, 3.0)
    # outside the window, each trajectory's own samples
    before, after = blended.t < 2.0, blended.t > 3.0
    np.testing.assert_array_equal(blended.q[before], first.q[first.t < 2.0])
    np.testing.assert_array_equal(blended.q[after], second.q[second.t > 3.0])
    # inside, eq. A.1 and its derivative, sampled at both grids' times
    inside = (blended.t >= 2.0) & (blended.t <= 3.0)
    assert set(first.t[(first.t >= 2) & (first.t <= 3)]) <= set(blended.t[inside])
    for t, q, qd in zip(blended.t[inside], blended.q[inside], blended.qd[inside], strict=True):
        b, rate = beta(t)
        expected_q = b * first_q(t) + (1 - b) * second_q(t)
        expected_qd = b * first_qd(t) + (1 - b) * second_qd(t) + rate * (first_q(t) - second_q(t))
        np.testing.assert_allclose(q, expected_q, atol=1e-8)
        np.testing.assert_allclose(qd, expected_qd, atol=1e-6)


def test_position_and_velocity_are_continuous_across_both_ends() -> None:
    first = sampled(first_q, first_qd, np.linspace(0.0, 3.0, 61))
    second = sampled(second_q, second_qd, np.linspace(2.0, 5.0, 37))
    blended = blend(first, second, 2.0, 3.0)
    for end, q, qd in ((2.0, first_q, first_qd), (3.0, second_q, second_qd)):
        for side in (-1e-7, 0.0, 1e-7):
            position, velocity = blended.at(end + side)
            np.testing.assert_allclose(position, q(end + side), atol=1e-6)
            np.testing.assert_allclose(velocity, qd(end + side), atol=1e-4)
    # the velocity is the derivative of the position all through the blend
    times = np.linspace(1.5, 3.5, 2001)
    positions = np.array([blended.at(t)[0] for t in times])
    velocities = np.array([blended.at(t)[1] for t in times])
    np.testing.assert_allclose(
        np.gradient(positions, times, axis=0)[1:-1], velocities[1:-1], atol=2e-3
    )


def test_a_zero_window_is_a_sequential_connection() -> None:
    first = sampled(first_q, first_qd, np.linspace(0.0, 2.0, 21))
    second = JointTrajectory.stationary(first_q(2.0), t=2.0)
    joined = blend(first, second, 2.0, 2.0)
    assert joined.t_end == 2.0 and len(joined) == 21


def test_the_window_must_lie_inside_both_trajectories() -> None:
    first = sampled(first_q, first_qd, np.linspace(0.0, 3.0, 31))
    second = sampled(second_q, second_qd, np.linspace(2.0, 5.0, 31))
    with pytest.raises(A2mlError, match="first trajectory"):
        blend(first.window(0.0, 2.5), second, 2.0, 3.0)
    with pytest.raises(A2mlError, match="second trajectory"):
        blend(first, second.window(2.5, 5.0), 2.0, 3.0)
