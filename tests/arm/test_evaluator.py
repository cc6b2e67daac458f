"""The arm's fast evaluator (`a2ml_tamp.arm.evaluator`) against the arm's own maps, on
every shipped arm.

`SpaceEvaluator` recomputes the CPSA and HAT states and J_cs, J_tr (eq. 8) from raw
pinocchio data to save time; every number must equal `Arm.states` / `Arm.differential`
(themselves tested against finite differences in tests/arm).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from a2ml_tamp.arm.evaluator import rotation_error, wrap_angle
from a2ml_tamp.backends.qp.kinematics import residuals
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import Space
from tests.conftest import random_configurations


def _flat_cpsa(state):
    return np.concatenate([state.P_w, state.O_w.reshape(-1), [state.theta_sw]])


def _flat_hat(state):
    return np.concatenate([state.O_s.reshape(-1), [state.theta_e], state.O_w.reshape(-1)])


def test_states_and_jacobians_equal_the_arm_layer(arm):
    cpsa, hat = arm.evaluator("cpsa"), arm.evaluator("hat")
    rng = np.random.default_rng(7)
    for q in random_configurations(arm, 60, seed=3, margin=0.0):
        differential = arm.differential(q)
        cpsa_state, hat_state = arm.states(q)
        cpsa.update(q)
        hat.update(q)
        np.testing.assert_allclose(cpsa.jacobian, differential.J_cs, atol=1e-12)
        np.testing.assert_allclose(hat.jacobian, differential.J_tr, atol=1e-12)
        np.testing.assert_allclose(cpsa.state, _flat_cpsa(cpsa_state), atol=1e-12)
        np.testing.assert_allclose(hat.state, _flat_hat(hat_state), atol=1e-12)
        weights = rng.uniform(0.1, 10.0, 7).tolist()
        cpsa.update(q, weights)
        hat.update(q, weights)
        np.testing.assert_allclose(cpsa.jacobian, np.diag(weights) @ differential.J_cs, atol=1e-11)
        np.testing.assert_allclose(hat.jacobian, np.diag(weights) @ differential.J_tr, atol=1e-11)


def test_the_jacobian_can_live_in_a_caller_buffer(arm):
    buffer = np.zeros((14, 7))
    kinematics = arm.evaluator("cpsa", buffer[0:7])
    kinematics.update(np.array(arm.home), [2.0] * 7)
    np.testing.assert_allclose(buffer[0:7], 2.0 * arm.differential(arm.home).J_cs, atol=1e-12)
    assert not buffer[7:].any()
    with pytest.raises(A2mlError):
        arm.evaluator("cpsa", np.zeros((6, 7)))


def test_error_is_the_reference_minus_the_state_in_the_velocity_layout(arm):
    q = np.array(arm.home)
    kinematics = arm.evaluator("cpsa")
    kinematics.update(q)
    reference = list(kinematics.state)
    assert kinematics.error(reference) == pytest.approx([0.0] * 7, abs=1e-12)
    reference[0] += 0.01  # P_w 1 cm further along x
    reference[12] = wrap_angle(reference[12] + 3.0)  # θ_sw 3 rad further (may wrap)
    turn = Rotation.from_rotvec([0.0, 0.2, 0.0]).as_matrix()
    reference[3:12] = (turn @ np.reshape(kinematics.state[3:12], (3, 3))).reshape(-1).tolist()
    error = kinematics.error(reference)
    assert error[0:3] == pytest.approx([0.01, 0.0, 0.0], abs=1e-12)
    assert error[3:6] == pytest.approx([0.0, 0.2, 0.0], abs=1e-12)
    assert error[6] == pytest.approx(3.0, abs=1e-12)
    assert residuals(Space.CPSA, error) == pytest.approx(
        {"Pw": 0.01, "Ow": 0.2, "theta_sw": 3.0}, abs=1e-12
    )
    hat = arm.evaluator("hat")
    hat.update(q)
    shifted = list(hat.state)
    shifted[9] -= 0.1  # θ_e
    assert hat.error(shifted)[3] == pytest.approx(-0.1, abs=1e-12)
    assert set(residuals(Space.HAT, hat.error(shifted))) == {"Os", "theta_e", "Ow"}


@pytest.mark.parametrize("angle", [0.0, 1e-9, 0.3, 2.0, 3.0, math.pi - 1e-4, math.pi])
def test_rotation_error_is_the_rotation_vector_of_the_relative_rotation(angle):
    rng = np.random.default_rng(11)
    for _ in range(20):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        current = Rotation.random(random_state=rng).as_matrix()
        reference = Rotation.from_rotvec(angle * axis).as_matrix() @ current
        got = np.array(rotation_error(reference.reshape(-1).tolist(), current.reshape(-1).tolist()))
        if angle == math.pi:  # ±axis·π: the same rotation
            assert np.linalg.norm(got) == pytest.approx(math.pi, abs=1e-6)
            assert abs(abs(got @ axis) - math.pi) < 1e-6
        else:
            np.testing.assert_allclose(got, angle * axis, atol=1e-6)


def test_wrap_angle():
    assert wrap_angle(math.pi) == math.pi
    assert wrap_angle(-math.pi) == math.pi
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-0.25) == -0.25
