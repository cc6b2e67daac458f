"""Reference motions with the cosine speed profile of eq. 9."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation as R

from a2ml_tamp.errors import A2mlError, InputError
from a2ml_tamp.language import (
    Axis,
    BasicPrimitive,
    BasicReference,
    Linear,
    Monotonic,
    Orientation,
    Primitive,
    Rotation,
    Segment,
    SegmentReference,
    SpaceState,
    parse,
    progress,
)
from tests.language.names import Os, Ow, Pw, th_e, th_sw

T = 2.0
TIMES = np.linspace(0.0, T, 4001)


def integral(values: np.ndarray) -> float:
    return float(np.trapezoid(values, TIMES, axis=0))


def speed(rates: np.ndarray) -> np.ndarray:
    return np.linalg.norm(rates, axis=-1) if rates.ndim > 1 else np.abs(rates)


def test_progress_is_a_cosine_bell() -> None:
    sigma, rate = progress(TIMES, T)
    assert (sigma[0], sigma[-1]) == (0.0, 1.0)
    assert rate[0] == 0.0 and rate[-1] == pytest.approx(0.0, abs=1e-15)
    assert rate[2000] == pytest.approx(2.0 / T)  # the peak, at T/2
    assert sigma[2000] == pytest.approx(0.5)  # the bell is symmetric
    assert integral(rate) == pytest.approx(1.0, abs=1e-9)
    assert np.all(np.diff(sigma) >= 0.0)
    assert progress(-1.0, T)[0] == 0.0 and progress(3.0, T)[0] == 1.0


def check_profile(reference: BasicReference, distance: float) -> np.ndarray:
    """Eq. 9: v(0) = v(T) = 0, ∫|v| dt = D, the peak 2D/T at T/2; returns |v(t)|."""
    speeds = speed(np.asarray(reference.rate(TIMES)))
    assert reference.distance == pytest.approx(distance)
    assert speeds[0] == 0.0 and speeds[-1] == pytest.approx(0.0, abs=1e-14)
    assert integral(speeds) == pytest.approx(distance, rel=1e-8)
    assert np.argmax(speeds) == 2000
    assert speeds[2000] == pytest.approx(2 * distance / T) == reference.peak_speed
    return speeds


def test_a_wrist_goal_goes_the_straight_line() -> None:
    # from [0.2, -0.1, 0] to [0.5, 0.3, 0]: a 3-4-5 triangle, D = 0.5 m, peak 0.5 m/s
    start, goal = np.array([0.2, -0.1, 0.0]), np.array([0.5, 0.3, 0.0])
    reference = BasicReference(BasicPrimitive.goal_directed(Pw, goal, T), start)
    check_profile(reference, 0.5)
    path = reference.value(TIMES)
    np.testing.assert_allclose(path[-1], goal)
    np.testing.assert_allclose(path[2000], (start + goal) / 2)
    # every point on the segment between start and goal
    along = (path - start) @ (goal - start) / 0.25
    np.testing.assert_allclose(path, start + np.outer(along, goal - start), atol=1e-15)


def test_a_linear_path_runs_along_d_and_backwards_for_negative_S() -> None:
    start = np.array([0.3, 0.0, 0.1])
    basic = BasicPrimitive.path_constrained(Pw, Linear((0, 0, 2)), -0.1, T)
    reference = BasicReference(basic, start)
    check_profile(reference, 0.1)
    np.testing.assert_allclose(reference.value(T), [0.3, 0.0, 0.0], atol=1e-15)


def test_an_orientation_goal_takes_the_shortest_rotation() -> None:
    # a quarter turn about z_b: D = π/2, the angular velocity along z_b
    goal = Orientation.from_rpy(0, 0, math.pi / 2)
    reference = BasicReference(BasicPrimitive.goal_directed(Ow, goal, T), np.eye(3))
    check_profile(reference, math.pi / 2)
    rates = reference.rate(TIMES)
    np.testing.assert_allclose(rates[:, :2], 0.0, atol=1e-15)
    np.testing.assert_allclose(reference.value(T), goal.matrix, atol=1e-15)


def integrate(reference: BasicReference, start: np.ndarray) -> np.ndarray:
    """Ṙ = [ω]× R, stepped with the exact rotation of each ω dt (midpoint ω)."""
    middles = (TIMES[1:] + TIMES[:-1]) / 2
    steps = R.from_rotvec(reference.rate(middles) * np.diff(TIMES)[:, None]).as_matrix()
    frame = start
    for step in steps:
        frame = step @ frame
    return frame


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_orientation_references_stay_rotations_and_integrate_to_the_goal(seed: int) -> None:
    start, goal = R.random(2, random_state=seed).as_matrix()
    reference = BasicReference(BasicPrimitive.goal_directed(Os, goal, T), start)
    frames = reference.value(TIMES[::50])
    products = np.einsum("nji,njk->nik", frames, frames)
    np.testing.assert_allclose(products, np.broadcast_to(np.eye(3), products.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(frames), 1.0, atol=1e-12)
    np.testing.assert_allclose(reference.value(T), Orientation.from_matrix(goal).matrix, atol=1e-9)
    angle = np.linalg.norm(R.from_matrix(goal @ start.T).as_rotvec())
    assert reference.distance == pytest.approx(angle) and angle <= math.pi
    np.testing.assert_allclose(integrate(reference, start), reference.value(T), atol=1e-9)


def test_the_upper_arm_turning_about_itself_keeps_its_direction() -> None:
    # eq. 12 (a): O_s about r by 24.7°: r stays, l turns about it by 24.7°
    shoulder = R.from_euler("xyz", [0.3, -0.4, 1.0]).as_matrix()
    angle = math.radians(24.7)
    basic = BasicPrimitive.path_constrained(Os, Rotation(Axis.R), angle, T)
    reference = BasicReference(basic, shoulder)
    check_profile(reference, angle)
    frames = reference.value(TIMES[::100])
    np.testing.assert_allclose(
        frames[:, :, 0], np.broadcast_to(shoulder[:, 0], (41, 3)), atol=1e-14
    )
    turned = np.degrees(np.arccos(frames[-1][:, 1] @ shoulder[:, 1]))
    assert turned == pytest.approx(24.7)
    np.testing.assert_allclose(integrate(reference, shoulder), frames[-1], atol=1e-9)


def test_a_rotation_about_l_in_cpsa_needs_the_shoulder_frame() -> None:
    basic = BasicPrimitive.path_constrained(Ow, Rotation(Axis.L), 0.5, T)
    with pytest.raises(InputError, match="needs the initial O_s"):
        BasicReference(basic, np.eye(3))
    shoulder = R.from_euler("z", 0.7).as_matrix()  # l = its y axis
    reference = BasicReference(basic, np.eye(3), shoulder)
    np.testing.assert_allclose(reference.rate(T / 2), 2 * 0.5 / T * shoulder[:, 1])


def test_swivel_goals_take_the_short_way_round() -> None:
    # from 170° to −170°: 20° forwards, not 340° backwards
    start, goal = math.radians(170), math.radians(-170)
    reference = BasicReference(BasicPrimitive.goal_directed(th_sw, goal, T), start)
    check_profile(reference, math.radians(20))
    end = reference.value(T)
    assert math.remainder(end - goal, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    assert end == pytest.approx(math.radians(190))


def test_elbow_goals_do_not_wrap() -> None:
    reference = BasicReference(BasicPrimitive.goal_directed(th_e, 0.2, T), 3.0)
    check_profile(reference, 2.8)
    assert reference.value(T) == pytest.approx(0.2)


def test_monotonic_and_void() -> None:
    monotonic = BasicReference(BasicPrimitive.path_constrained(th_sw, Monotonic(), -0.6, T), 1.0)
    check_profile(monotonic, 0.6)
    assert monotonic.value(T) == pytest.approx(0.4)
    held = BasicReference(BasicPrimitive.held(Ow, T), np.eye(3))
    np.testing.assert_array_equal(held.rate(TIMES), 0.0)
    np.testing.assert_array_equal(held.value(1.0), np.eye(3))


def test_a_segment_reference_fills_the_velocity_layout_of_its_space() -> None:
    cpsa = parse(
        "Pw theta_sw^g(Pw=[0.5, 0.3, 0], theta_sw=1.0, T=2) +Pa Pw theta_sw^-p(void, T=2)",
        start="segment",
    )
    initial = SpaceState(P_w=np.array([0.2, -0.1, 0.0]), O_w=np.eye(3), theta_sw=0.5)
    reference = SegmentReference(cpsa, initial)
    v = reference.velocity(1.0)
    np.testing.assert_allclose(v[0:3], [0.3, 0.4, 0.0])  # peak 2/T = 1 times the change
    np.testing.assert_array_equal(v[3:6], 0.0)
    assert v[6] == pytest.approx(0.5)
    batch = reference.velocity(TIMES[::500])
    assert batch.shape == (9, 7)
    np.testing.assert_allclose(batch[4], v)
    state = reference.state(T)
    np.testing.assert_allclose(state.P_w, [0.5, 0.3, 0.0])
    assert state.theta_sw == pytest.approx(1.0) and state.O_s is None


def test_a_hat_segment_uses_rows_0_to_3_for_the_shoulder() -> None:
    segment = Segment(
        Primitive.of(BasicPrimitive.path_constrained(Os, Rotation(Axis.Z_B), 1.0, T)),
        Primitive.of(
            BasicPrimitive.path_constrained(th_e, Monotonic(), 0.4, T), BasicPrimitive.held(Ow, T)
        ),
    )
    initial = SpaceState(O_s=np.eye(3), theta_e=2.0, O_w=np.eye(3))
    v = SegmentReference(segment, initial).velocity(T / 2)
    np.testing.assert_allclose(v, [0, 0, 1.0, 0.4, 0, 0, 0])


def test_states_come_from_the_arms_state_objects() -> None:
    class Cpsa:
        P_w, O_w, theta_sw = np.zeros(3), np.eye(3), 0.1

    class Hat:
        O_s, theta_e, O_w = np.eye(3), 2.0, np.eye(3)

    state = SpaceState.from_states(Cpsa(), Hat())
    assert (state.theta_sw, state.theta_e) == (0.1, 2.0)
    with pytest.raises(InputError, match="shape"):
        SpaceState(P_w=np.zeros(2))


def test_references_need_complete_primitives() -> None:
    with pytest.raises(A2mlError, match="unknown parameters"):
        BasicReference(BasicPrimitive.goal_directed(th_sw, None, T), 0.0)
    with pytest.raises(A2mlError, match="unknown parameters"):
        SegmentReference(parse("Os^g +Pa Os^-p(void)"), SpaceState())
    with pytest.raises(InputError, match="not a rotation"):
        BasicReference(BasicPrimitive.held(Ow, T), np.diag([1.0, 1.0, -1.0]))
