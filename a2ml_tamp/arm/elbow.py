"""The elbow's arm triangle as a function of q4: angle α, normal l and their rates.

In link 3 (see `a2ml_tamp.arm.centres`): E on the elbow axis z_4, a = S − E ⟂ z_4 with
|a| = l_u, x = a/l_u = −r, y = z_4 × x. W turns about z_4 with q4: W − E = b⊥(cos ψ x +
sin ψ y) + h z_4, ψ = ψ0 + q4, b⊥ its distance from the elbow axis, h the triangle's tilt,
l_f² = b⊥² + h². Then

    cos α = (b⊥/l_f) cos ψ,   l ∝ a × b = l_u (b⊥ sin ψ z_4 − h y),  N = √(b⊥² sin²ψ + h²),

so α = atan2(N, b⊥ cos ψ), l = (b⊥ sin ψ z_4 − h y)/N, dα/dψ = b⊥ sin ψ / N, and l turns
about x = −r at dφ/dψ = −h b⊥ cos ψ / N². With h = 0 (every ideal arm) this is α = |ψ|,
l = sign(sin ψ) z_4 (z_4 where sin ψ = 0), the paper's arm triangle ⟂ the elbow axis; then
α spans [0, π]. With h ≠ 0, α spans [acos(b⊥/l_f), π − acos(b⊥/l_f)] and l is smooth.
"""

from __future__ import annotations

import math

_TWO_PI = 2.0 * math.pi


class ElbowTriangle:
    """α, l (in link-3 coordinates as z_4 and y coefficients) and their q4-rates."""

    def __init__(self, offset: float, b_perp: float, tilt: float) -> None:
        self.offset = offset  # ψ0
        self.b_perp = b_perp
        self.tilt = tilt
        self.l_f = math.hypot(b_perp, tilt)
        self.flat = tilt == 0.0

    def psi(self, q4: float) -> float:
        return math.remainder(self.offset + q4, _TWO_PI)

    def at(self, q4: float) -> tuple[float, float, float, float, float]:
        """(α, c_z, c_y, dα/dq4, ω_r) with l = c_z z_4 + c_y y and the O_s frame's angular
        velocity from q4 equal to ω_r·r (r = −x) per unit q4'."""
        psi = self.psi(q4)
        if self.flat:
            sign = -1.0 if math.sin(psi) < 0.0 else 1.0
            return abs(psi), sign, 0.0, sign, 0.0
        b, h = self.b_perp, self.tilt
        s, c = math.sin(psi), math.cos(psi)
        n = math.sqrt(b * b * s * s + h * h)
        return math.atan2(n, b * c), b * s / n, -h / n, b * s / n, h * b * c / (n * n)

    def q4_of(self, alpha: float, sign: float) -> float | None:
        """q4 (before wrapping into the limits) of elbow angle α on the branch sign(sin ψ) =
        `sign`, or None if α is outside the range this tilt allows."""
        if self.flat:
            return sign * alpha - self.offset
        cosine = self.l_f * math.cos(alpha) / self.b_perp
        if abs(cosine) > 1.0 + 1e-12:
            return None
        return sign * math.acos(max(-1.0, min(1.0, cosine))) - self.offset

    def alpha_range(self) -> tuple[float, float]:
        low = 0.0 if self.flat else math.acos(min(1.0, self.b_perp / self.l_f))
        return low, math.pi - low
