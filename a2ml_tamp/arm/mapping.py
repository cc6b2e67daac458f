"""The map between the CPSA and HAT spaces (eqs. 10–11, fig. 4) and its inverse.

O_w is common to both spaces; only (P_w, θ_sw) ↔ (r, l, α) needs the arm's two link
lengths l_u = |E − S| and l_f = |W − E|.
"""

from __future__ import annotations

import math

import numpy as np

from a2ml_tamp.arm.states import CpsaState, HatState
from a2ml_tamp.arm.swivel import VERTICAL_TOLERANCE, _cross, swivel_angle, swivel_reference
from a2ml_tamp.errors import UnreachableError

REACH_TOLERANCE = 1e-9  # [m]


def reach_interval(l_u: float, l_f: float) -> tuple[float, float]:
    """The distances |P_w| the arm triangle can span: [|l_u − l_f|, l_u + l_f]."""
    return abs(l_u - l_f), l_u + l_f


def _clamped_acos(value: float) -> float:
    return math.acos(min(1.0, max(-1.0, value)))


def triangle_angles(distance: float, l_u: float, l_f: float) -> tuple[float, float]:
    """(β, α) of eq. 11 for a wrist at `distance` from the shoulder; raises if unreachable.

    β: angle between the upper arm and the shoulder–wrist line; α: the angle at the elbow.
    """
    near, far = reach_interval(l_u, l_f)
    if not (near - REACH_TOLERANCE <= distance <= far + REACH_TOLERANCE):
        raise UnreachableError(
            f"the wrist centre is {distance:.4f} m from the shoulder centre; "
            f"this arm spans {near:.4f}–{far:.4f} m"
        )
    beta = _clamped_acos((l_u * l_u + distance * distance - l_f * l_f) / (2.0 * l_u * distance))
    alpha = _clamped_acos((l_u * l_u + l_f * l_f - distance * distance) / (2.0 * l_u * l_f))
    return beta, alpha


def triangle_of_cpsa(
    P_w: tuple[float, float, float], theta_sw: float, l_u: float, l_f: float
) -> tuple[tuple[float, float, float], tuple[float, float, float], float]:
    """(r, l, α) of eqs. 10–11 in plain floats (the IK's fast path; same maths as cpsa_to_hat)."""
    x, y, z = P_w
    distance = math.sqrt(x * x + y * y + z * z)
    beta, alpha = triangle_angles(distance, l_u, l_f)
    rho = math.hypot(x, y)
    if rho > VERTICAL_TOLERANCE:
        nx, ny = -y / rho, x / rho
    else:
        nx, ny = 0.0, 1.0
    ux, uy, uz = x / distance, y / distance, z / distance
    mx, my, mz = ny * uz, -nx * uz, nx * uy - ny * ux
    c, s = math.cos(theta_sw), math.sin(theta_sw)
    l_axis = (c * nx + s * mx, c * ny + s * my, s * mz)
    y_tr = (c * mx - s * nx, c * my - s * ny, c * mz)
    cb, sb = math.cos(beta), math.sin(beta)
    r = (cb * ux + sb * y_tr[0], cb * uy + sb * y_tr[1], cb * uz + sb * y_tr[2])
    return r, l_axis, alpha


def cpsa_to_hat(state: CpsaState, l_u: float, l_f: float) -> HatState:
    """Eqs. 10–11: r = R_tr(θ_sw)[cos β, sin β, 0]ᵀ, l = R_tr(θ_sw)[0, 0, 1]ᵀ, α."""
    P_w = state.P_w
    distance = math.sqrt(float(P_w @ P_w))
    beta, alpha = triangle_angles(distance, l_u, l_f)
    x_hat, n, m, _ = swivel_reference(P_w)
    c, s = math.cos(state.theta_sw), math.sin(state.theta_sw)
    l_axis = c * n + s * m  # z_tr(θ)
    y_tr = c * m - s * n  # y_tr(θ) = z_tr × x_tr
    r = math.cos(beta) * x_hat + math.sin(beta) * y_tr
    return HatState(r, l_axis, alpha, state.f, state.p)


def hat_to_cpsa(state: HatState, l_u: float, l_f: float) -> CpsaState:
    """The inverse of eqs. 10–11: W = S + l_u r + l_f b̂, b̂ the forearm direction.

    With â = −r (elbow to shoulder), the forearm direction that makes the triangle angle α
    and keeps l ∝ (W − E) × (E − S) = â × b̂ is b̂ = cos α â + sin α (l × â).
    """
    r, l_axis = state.r, state.l
    a_hat = -r
    b_hat = math.cos(state.alpha) * a_hat + math.sin(state.alpha) * _cross(l_axis, a_hat)
    P_w = l_u * r + l_f * b_hat
    theta_sw = swivel_angle(P_w, l_axis)
    return CpsaState(P_w, state.O_w, theta_sw)


def elbow_point(state: HatState, l_u: float) -> np.ndarray:
    """E − S = l_u r."""
    return l_u * state.r
