"""J_cs and J_tr (eq. 8, B.4) against central finite differences of the states.

Orientation rows are compared with log(R(q + h e_i) R(q − h e_i)ᵀ) / 2h (world-frame
angular velocity), the swivel row with the wrapped difference of θ_sw.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from a2ml_tamp.arm.swivel import swivel_jacobian_row_b4
from tests.conftest import random_configurations

H = 1e-6


def _log(Ra, Rb):
    return Rotation.from_matrix(Ra @ Rb.T).as_rotvec()


def finite_difference_jacobians(arm, q):
    J_cs = np.zeros((7, 7))
    J_tr = np.zeros((7, 7))
    for i in range(7):
        step = np.zeros(7)
        step[i] = H
        cp, hp = arm.states(q + step)
        cm, hm = arm.states(q - step)
        J_cs[0:3, i] = (cp.P_w - cm.P_w) / (2 * H)
        J_cs[3:6, i] = _log(cp.O_w, cm.O_w) / (2 * H)
        J_cs[6, i] = math.remainder(cp.theta_sw - cm.theta_sw, 2 * math.pi) / (2 * H)
        J_tr[0:3, i] = _log(hp.O_s, hm.O_s) / (2 * H)
        J_tr[3, i] = (hp.alpha - hm.alpha) / (2 * H)
        J_tr[4:7, i] = _log(hp.O_w, hm.O_w) / (2 * H)
    return J_cs, J_tr


def test_jacobians_match_finite_differences(arm):
    worst_cs = worst_tr = 0.0
    for q in random_configurations(arm, 100, seed=11):
        d = arm.differential(q)
        fd_cs, fd_tr = finite_difference_jacobians(arm, q)
        scale = max(1.0, float(np.max(np.abs(fd_cs[6]))))  # θ_sw' grows near a vertical wrist
        worst_cs = max(worst_cs, float(np.max(np.abs(d.J_cs - fd_cs))) / scale)
        worst_tr = max(worst_tr, float(np.max(np.abs(d.J_tr - fd_tr))))
    assert worst_cs < 1e-6
    assert worst_tr < 1e-6


def test_facade_jacobians_are_the_same(arm):
    q = arm.home
    np.testing.assert_array_equal(arm.jacobian_cpsa(q), arm.differential(q).J_cs)
    np.testing.assert_array_equal(arm.jacobian_hat(q), arm.differential(q).J_tr)


def test_hat_jacobian_structure(arm):
    """Eq. 8: O_s' depends on joints 1–3 only, θ_e' = (l · z_4) q_4' with l · z_4 = ±1."""
    for q in random_configurations(arm, 20, seed=12):
        J = arm.jacobian_hat(q)
        np.testing.assert_array_equal(J[0:3, 3:7], 0.0)
        assert abs(J[3, 3]) == 1.0
        np.testing.assert_array_equal(np.delete(J[3], 3), 0.0)


def test_smooth_swivel_row_equals_paper_b4(arm):
    """Where sin θ_sw ≠ 0, our smooth row equals sign(sin θ_sw) × eq. B.4 as printed."""
    checked = 0
    for q in random_configurations(arm, 100, seed=13):
        d = arm.differential(q)
        theta = arm.cpsa(q).theta_sw
        if abs(math.sin(theta)) < 0.05:
            continue
        b4 = swivel_jacobian_row_b4(d.pose.P_w, d.pose.l, d.J_w, d.J_s)
        np.testing.assert_allclose(d.J_cs[6], b4, atol=1e-9 * max(1.0, np.max(np.abs(b4))))
        checked += 1
    assert checked > 50


def test_swivel_row_is_finite_where_b4_divides_by_zero(arm):
    """At θ_sw = 0 (elbow in the vertical plane) B.4's 1/√(1 − (n·l)²) blows up; the
    full-circle angle is smooth there and so is our row."""
    from a2ml_tamp.arm.states import CpsaState

    state = arm.cpsa(arm.home)
    level = CpsaState(state.P_w, state.O_w, 0.0)
    q = arm.ik_cpsa(level, arm.home)
    assert arm.cpsa(q).theta_sw == pytest.approx(0.0, abs=1e-12)
    J = arm.jacobian_cpsa(q)
    fd, _ = finite_difference_jacobians(arm, q)
    np.testing.assert_allclose(J[6], fd[6], atol=1e-6)
