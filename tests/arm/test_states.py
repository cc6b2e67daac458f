"""CPSA and HAT states against their geometric definitions (eqs. 10–11, fig. 2).

The reference values here are computed independently of the arm layer: S, E and W from
the joint axes at q (pinocchio joint placements and axes, least squares), the arm
triangle's normal by a cross product, α from a dot product, θ_sw by solving eq. 10's
R_tr(0) R_x(−θ) e_z = l for θ.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from tests.conftest import random_configurations


def _axis_lines(arm, q):
    data = arm.model.createData()
    pin.computeJointJacobians(arm.model, data, q)
    J = pin.getJointJacobian(arm.model, data, 7, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    return [(data.oMi[j].translation.copy(), J[3:6, j - 1].copy()) for j in range(1, 8)], data


def _meet(lines):
    A = np.zeros((3, 3))
    b = np.zeros(3)
    for origin, direction in lines:
        P = np.eye(3) - np.outer(direction, direction)
        A += P
        b += P @ origin
    return np.linalg.solve(A, b)


def _closest_on_second(line1, line2):
    (p1, d1), (p2, d2) = line1, line2
    w0 = p1 - p2
    a, b, c, d, e = d1 @ d1, d1 @ d2, d2 @ d2, d1 @ w0, d2 @ w0
    return p2 + (a * e - b * d) / (a * c - b * b) * d2


def geometric_states(arm, q):
    lines, data = _axis_lines(arm, q)
    S = _meet(lines[0:3])
    W = _meet(lines[4:7])
    E = _closest_on_second(lines[2], lines[3])
    l_vec = np.cross(W - E, E - S)
    l_vec /= np.linalg.norm(l_vec)
    a, b = S - E, W - E
    alpha = math.acos(np.clip(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)), -1, 1))
    P_w = W - S
    x_hat = P_w / np.linalg.norm(P_w)
    n = np.cross(P_w, [0.0, 0.0, -1.0])
    n /= np.linalg.norm(n)
    R_tr0 = np.column_stack([x_hat, np.cross(n, x_hat), n])
    local = R_tr0.T @ l_vec  # = R_x(−θ) e_z = (0, sin θ, cos θ)
    theta_sw = math.atan2(local[1], local[2])
    pin.updateFramePlacements(arm.model, data)
    hand = data.oMf[arm.model.getFrameId(arm.descriptor.hand_frame)].rotation
    f = hand @ arm.descriptor.finger_axis
    p = hand @ arm.descriptor.palm_axis
    return dict(
        S=S,
        E=E,
        W=W,
        P_w=P_w,
        r=(E - S) / np.linalg.norm(E - S),
        l=l_vec,
        alpha=alpha,
        theta_sw=theta_sw,
        f=f,
        p=p,
        local_x=local[0],
    )


def test_states_match_geometry(arm):
    for q in random_configurations(arm, 60, seed=3):
        ref = geometric_states(arm, q)
        cpsa, hat = arm.states(q)
        assert abs(ref["local_x"]) < 1e-9  # l ⟂ P_w: the triangle contains S and W
        np.testing.assert_allclose(cpsa.P_w, ref["P_w"], atol=1e-9)
        np.testing.assert_allclose(cpsa.f, ref["f"], atol=1e-12)
        np.testing.assert_allclose(cpsa.p, ref["p"], atol=1e-12)
        np.testing.assert_allclose(cpsa.O_w[:, 2], np.cross(ref["f"], ref["p"]), atol=1e-12)
        assert math.remainder(cpsa.theta_sw - ref["theta_sw"], 2 * math.pi) == pytest.approx(
            0, abs=1e-9
        )
        np.testing.assert_allclose(hat.r, ref["r"], atol=1e-9)
        np.testing.assert_allclose(hat.l, ref["l"], atol=1e-9)
        assert hat.alpha == pytest.approx(ref["alpha"], abs=1e-9)
        np.testing.assert_allclose(
            hat.O_s, np.column_stack([ref["r"], ref["l"], np.cross(ref["r"], ref["l"])]), atol=1e-9
        )
        assert hat.theta_e == hat.alpha


def test_link_lengths_are_constant(arm):
    for q in random_configurations(arm, 20, seed=4):
        ref = geometric_states(arm, q)
        assert np.linalg.norm(ref["E"] - ref["S"]) == pytest.approx(arm.l_u, abs=1e-9)
        assert np.linalg.norm(ref["W"] - ref["E"]) == pytest.approx(arm.l_f, abs=1e-9)
        np.testing.assert_allclose(ref["S"], arm.shoulder_centre, atol=1e-9)


def test_law_of_cosines_eq11(arm):
    # eq. 11: α = arccos((l_u² + l_f² − |P_w|²) / (2 l_u l_f))
    for q in random_configurations(arm, 20, seed=5):
        cpsa, hat = arm.states(q)
        d = np.linalg.norm(cpsa.P_w)
        expected = math.acos((arm.l_u**2 + arm.l_f**2 - d**2) / (2 * arm.l_u * arm.l_f))
        assert hat.alpha == pytest.approx(expected, abs=1e-9)


def test_swivel_sign_convention(arm):
    """Right arm, forearm forward, wrist ahead of the shoulder: elbow hanging down gives
    θ_sw ≈ 0; lifting the elbow out to the side (to −y) turns l from +y towards −z, i.e.
    θ_sw towards +90° (eq. 10: l = cos θ n + sin θ (n × x̂))."""
    cpsa = arm.cpsa(arm.home)
    hat = arm.hat(arm.home)
    n = np.cross(cpsa.P_w, [0, 0, -1.0])
    n /= np.linalg.norm(n)
    m = np.cross(n, cpsa.P_w / np.linalg.norm(cpsa.P_w))
    assert hat.l == pytest.approx(
        math.cos(cpsa.theta_sw) * n + math.sin(cpsa.theta_sw) * m, abs=1e-12
    )
    # home: elbow slightly out (shoulder abducted by 0.25 rad) → small positive swivel
    assert 0.0 < cpsa.theta_sw < math.radians(40)


def test_elbow_branches_of_the_offset_elbows():
    """COMAN's elbow axis lies 15 mm in front of both arm axes, so at q4 = 0 the triangle is
    bent backwards (α < π, l = −z_4) and passes straight (α = π) at q4 = ψ0 − π."""
    from a2ml_tamp import load_arm

    arm = load_arm("coman_right_arm")
    psi0 = arm.geometry.elbow_angle_offset
    straight = -(math.pi + psi0)  # ψ0 + q4 = −π
    assert straight == pytest.approx(-math.radians(9.17), abs=1e-3)
    for q4, sign in ((0.0, -1.0), (straight - 0.05, 1.0)):
        q = np.zeros(7)
        q[3] = q4
        pose = arm.pose(q)
        assert pose.l @ pose.elbow_axis == pytest.approx(sign)
    q = np.zeros(7)
    q[3] = straight
    assert arm.hat(q).alpha == pytest.approx(math.pi, abs=1e-9)


def test_states_are_frozen_and_validated():
    from a2ml_tamp import CpsaState, HatState
    from a2ml_tamp.errors import A2mlError

    with pytest.raises(A2mlError, match="unit vector"):
        HatState([1, 0, 0], [0, 2, 0], 1.0, [1, 0, 0], [0, 1, 0])
    with pytest.raises(A2mlError, match="perpendicular"):
        CpsaState.from_axes([0.2, 0, 0], [1, 0, 0], [0.6, 0.8, 0], 0.0)
    with pytest.raises(A2mlError, match="alpha"):
        HatState([1, 0, 0], [0, 1, 0], 4.0, [1, 0, 0], [0, 1, 0])
    state = CpsaState.from_axes([0.2, 0, 0], [1, 0, 0], [0, 1, 0], 0.5)
    with pytest.raises(ValueError):
        state.P_w[0] = 1.0
    np.testing.assert_allclose(state.O_w[:, 2], [0, 0, 1])


def test_the_cpsa_along_a_path_is_each_configurations_cpsa(arm):
    """`Arm.cpsa_along` (the frame products for many configurations at once) gives every
    configuration's P_w, O_w and θ_sw exactly as `Arm.cpsa` of it alone."""
    qs = random_configurations(arm, 64, seed=3)
    P_w, O_w, theta_sw = arm.cpsa_along(qs)
    assert P_w.shape == (64, 3) and O_w.shape == (64, 3, 3) and theta_sw.shape == (64,)
    for k, q in enumerate(qs):
        state = arm.cpsa(q)
        np.testing.assert_allclose(P_w[k], state.P_w, rtol=0.0, atol=1e-14)
        np.testing.assert_allclose(O_w[k], state.O_w, rtol=0.0, atol=1e-14)
        assert abs(theta_sw[k] - state.theta_sw) <= 1e-14
