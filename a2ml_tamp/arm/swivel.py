"""The swivel angle θ_sw and its Jacobian row J_sw (eq. 10, appendix B).

Eq. 10 builds the frame {tr} at the shoulder: x_tr = P_w/|P_w|, z_tr(0) = n =
(P_w × (−z_b))/|P_w × (−z_b)| (the normal of the vertical plane through S and W),
y_tr(0) = n × x_tr, and R_tr(θ) = R_tr(0) R_x(−θ). Its z axis is the arm-plane normal:

    l = cos θ · n + sin θ · m,   m = n × x̂,

so θ_sw = atan2(l·m, l·n) is the full-circle angle, in (−π, π]. Appendix B (eq. B.2)
differentiates arccos(n·l), which is |θ_sw|; with the full-circle angle the row is
J_sw = sign(sin θ_sw) · (B.4). That form divides by |sin θ_sw| although θ_sw itself is
smooth there, so `swivel_jacobian_row` uses the equivalent smooth form derived from the
same two facts B.3 uses (n turns about z_b at (v_w·n)/ρ; l turns with the upper arm):

    θ' = −x̂·ω_s + (v_w·n/ρ)(cos θ (z_b×n)·(x̂×l) − sin θ (z_b×n)·l)
         + cos θ (l×n)·(I − x̂x̂ᵀ) v_w / |P_w|,

with ρ = |P_w × z_b|. `swivel_jacobian_row_b4` is the paper's B.4 as printed (times the
sign), kept to test that both agree wherever sin θ_sw ≠ 0.

Where θ_sw is undefined: with the wrist straight above or below the shoulder (ρ = 0) the
vertical plane through S and W is not unique; n is then taken as its limit for a wrist
approaching from the front (+x_b), n = y_b, so θ_sw has a value, but J_sw is singular
there (its ρ is clamped to `VERTICAL_TOLERANCE`). With the arm straight (α = π) l itself is
undefined; see `a2ml_tamp.arm.model`.
"""

from __future__ import annotations

import math

import numpy as np

Z_BASE = np.array([0.0, 0.0, 1.0])
VERTICAL_TOLERANCE = 1e-9  # [m] horizontal wrist offset below which P_w counts as vertical


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def swivel_reference(P_w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(x̂, n, m, ρ) of eq. 10 / B.1 for wrist position P_w (relative to S, base frame)."""
    x, y = float(P_w[0]), float(P_w[1])
    rho = math.hypot(x, y)
    d = math.sqrt(x * x + y * y + float(P_w[2]) ** 2)
    x_hat = P_w / d
    if rho > VERTICAL_TOLERANCE:
        # n = P_w × (−z_b) / |·| = (−y, x, 0)/ρ
        n = np.array([-y / rho, x / rho, 0.0])
    else:
        n = np.array([0.0, 1.0, 0.0])
        rho = VERTICAL_TOLERANCE
    m = _cross(n, x_hat)
    return x_hat, n, m, rho


def swivel_angle(P_w: np.ndarray, l: np.ndarray) -> float:
    """θ_sw [rad] in (−π, π] of the arm-plane normal l (eq. 10, full circle)."""
    return swivel_terms(*P_w.tolist(), *l.tolist())[0]


def arm_plane_normal(P_w: np.ndarray, theta_sw: float) -> np.ndarray:
    """l = z_tr(θ_sw) = R_tr(0) R_x(−θ_sw) e_z = cos θ n + sin θ m (eq. 10)."""
    _, n, m, _ = swivel_reference(P_w)
    return math.cos(theta_sw) * n + math.sin(theta_sw) * m


def swivel_terms(
    x: float, y: float, z: float, lx: float, ly: float, lz: float
) -> tuple[float, tuple[float, float, float], tuple[float, float, float]]:
    """θ_sw and the two vectors of its rate, θ_sw' = a_w · v_w − x̂ · ω_s (the smooth
    full-circle form of eq. B.4; see the module docstring), for P_w = (x, y, z) and the
    arm-plane normal l: (θ_sw, x̂, a_w). Scalar arithmetic: it runs in every control step."""
    rho = math.hypot(x, y)
    if rho > VERTICAL_TOLERANCE:
        nx, ny = -y / rho, x / rho
    else:
        nx, ny, rho = 0.0, 1.0, VERTICAL_TOLERANCE
    d = math.sqrt(x * x + y * y + z * z)
    ux, uy, uz = x / d, y / d, z / d  # x̂
    mx, my, mz = ny * uz, -nx * uz, nx * uy - ny * ux  # m = n × x̂
    cos_t = lx * nx + ly * ny
    sin_t = lx * mx + ly * my + lz * mz
    zx, zy = -ny, nx  # z_b × n (z component 0)
    cx, cy = uy * lz - uz * ly, uz * lx - ux * lz  # x̂ × l
    c1 = cos_t * (zx * cx + zy * cy) - sin_t * (zx * lx + zy * ly)
    tx, ty, tz = -lz * ny, lz * nx, lx * ny - ly * nx  # l × n (n_z = 0)
    along = ux * tx + uy * ty + uz * tz
    k_n, k_t = c1 / rho, cos_t / d
    a_w = (
        nx * k_n + (tx - ux * along) * k_t,
        ny * k_n + (ty - uy * along) * k_t,
        (tz - uz * along) * k_t,
    )
    return math.atan2(sin_t, cos_t), (ux, uy, uz), a_w


def swivel_jacobian_row(
    P_w: np.ndarray, l: np.ndarray, J_w: np.ndarray, J_s: np.ndarray
) -> np.ndarray:
    """J_sw (7,): θ_sw' = J_sw Q' (smooth full-circle form of eq. B.4).

    J_w (3×7) maps Q' to the wrist-centre velocity, J_s (3×k, k ≤ 7) to the angular
    velocity of the upper arm (the shoulder columns; missing or zero columns for the
    elbow and wrist joints).
    """
    _, (ux, uy, uz), a_w = swivel_terms(*P_w.tolist(), *l.tolist())
    if J_s.shape[1] == J_w.shape[1]:
        # one product: [a_w, −x̂] · [J_w; J_s]
        return np.array([*a_w, -ux, -uy, -uz]) @ np.concatenate((J_w, J_s))
    row = np.array(a_w) @ J_w
    row[: J_s.shape[1]] -= np.array([ux, uy, uz]) @ J_s
    return row


def swivel_jacobian_row_b4(
    P_w: np.ndarray, l: np.ndarray, J_w: np.ndarray, J_s: np.ndarray
) -> np.ndarray:
    """The paper's eq. B.4 as printed, times sign(sin θ_sw) for the full-circle angle."""
    _, n, m, rho = swivel_reference(P_w)
    n_dot_l = float(n @ l)
    sin_t = float(l @ m)
    scale = -1.0 / math.sqrt(max(1.0 - n_dot_l * n_dot_l, 1e-300))
    zb_x_n = np.array([-n[1], n[0], 0.0])
    row = np.empty(J_w.shape[1])
    for i in range(J_w.shape[1]):
        term_n = (float(J_w[:, i] @ n) / rho) * float(zb_x_n @ l)
        term_l = float(n @ _cross(J_s[:, i], l))
        row[i] = scale * (term_n + term_l)
    return math.copysign(1.0, sin_t) * row
