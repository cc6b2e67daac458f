"""Analytic inverse kinematics from the HAT and CPSA spaces to the 7 joints.

The decomposition follows the arm's structure, for any axis arrangement of a 3-joint
spherical shoulder and a 3-joint spherical wrist:

1. CPSA → HAT by eqs. 10–11 (`a2ml_tamp.arm.mapping`).
2. O_s → link-3 orientation. r is fixed in link 3 and l = s·z_4 with s = ±1 (the two
   elbow branches: bent one way, or hyperextended through the straight arm), so
   R_3 = [r, s l, r × s l] [r₃, z₄, r₃ × z₄]ᵀ.
3. Shoulder joints: by the product of exponentials, R_3(q) = e^{ŵ₁q₁} e^{ŵ₂q₂} e^{ŵ₃q₃} R_3(0)
   (w_k the axes at q = 0), solved with the Paden–Kahan subproblems (2 then 1): up to 2
   solutions; one family at the shoulder's gimbal singularity (axes 1 and 3 aligned).
4. Elbow joint: the signed angle about z_4 from E→S to E→W (projected ⟂ z_4) is ψ = ψ0 + q₄;
   with the triangle ⟂ z_4, l = sign(sin ψ) z_4 and q₄ = s·α − ψ0; a tilted triangle (W off
   the plane ⟂ z_4 through E) has cos α = (b⊥/l_f) cos ψ and l = l(ψ) in link 3
   (`a2ml_tamp.arm.elbow`), so step 2 uses that l.
5. Wrist joints: R_hand = R_4(q₁..q₄) e^{ŵ₅q₅} e^{ŵ₆q₆} e^{ŵ₇q₇} M (axes in link 4), the
   same 3-axis problem: up to 2 solutions.

With the centres of `a2ml_tamp.arm.centres` (S, E fixed in link 3, W in link 4) every step
is exact for the real arm whether or not its axes meet: steps 3 and 5 are rotations only,
and the triangle depends on q4 alone. So up to 8 solutions; each joint value is shifted by
2π where that brings it into its limits (nearest the seed). Exactly aligned axes (a gimbal
singularity) leave one angle free: it takes the seed's value.

The kernel works on plain floats (3-vectors as tuples, 3×3 matrices as row-major
9-tuples): for 3×3 algebra, CPython floats are several times faster than numpy calls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from a2ml_tamp.arm.chain import ArmGeometry
from a2ml_tamp.arm.elbow import ElbowTriangle

_TWO_PI = 2.0 * math.pi
_SINGULAR = 1e-9

Vec = tuple[float, float, float]
Mat = tuple[float, float, float, float, float, float, float, float, float]


def _dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _mat(array: np.ndarray) -> Mat:
    return tuple(np.asarray(array, dtype=float).reshape(9).tolist())


def _vec(array: np.ndarray) -> Vec:
    return tuple(np.asarray(array, dtype=float).reshape(3).tolist())


def hand_rotation_of(f: Vec, p: Vec, hand_axes_t: Mat) -> Mat:
    """R_hand = O_w Hᵀ with O_w = [f, p, f×p] and H the hand-frame axes [f_h, p_h, f_h×p_h]."""
    g = _cross(f, p)
    o_w = (f[0], p[0], g[0], f[1], p[1], g[1], f[2], p[2], g[2])
    return _mm(o_w, hand_axes_t)


def _mv(m: Mat, v: Vec) -> Vec:
    return (
        m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
        m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
        m[6] * v[0] + m[7] * v[1] + m[8] * v[2],
    )


def _mm(a: Mat, b: Mat) -> Mat:
    a0, a1, a2, a3, a4, a5, a6, a7, a8 = a
    b0, b1, b2, b3, b4, b5, b6, b7, b8 = b
    return (
        a0 * b0 + a1 * b3 + a2 * b6,
        a0 * b1 + a1 * b4 + a2 * b7,
        a0 * b2 + a1 * b5 + a2 * b8,
        a3 * b0 + a4 * b3 + a5 * b6,
        a3 * b1 + a4 * b4 + a5 * b7,
        a3 * b2 + a4 * b5 + a5 * b8,
        a6 * b0 + a7 * b3 + a8 * b6,
        a6 * b1 + a7 * b4 + a8 * b7,
        a6 * b2 + a7 * b5 + a8 * b8,
    )


def _mtm(a: Mat, b: Mat) -> Mat:
    """aᵀ b."""
    a0, a1, a2, a3, a4, a5, a6, a7, a8 = a
    b0, b1, b2, b3, b4, b5, b6, b7, b8 = b
    return (
        a0 * b0 + a3 * b3 + a6 * b6,
        a0 * b1 + a3 * b4 + a6 * b7,
        a0 * b2 + a3 * b5 + a6 * b8,
        a1 * b0 + a4 * b3 + a7 * b6,
        a1 * b1 + a4 * b4 + a7 * b7,
        a1 * b2 + a4 * b5 + a7 * b8,
        a2 * b0 + a5 * b3 + a8 * b6,
        a2 * b1 + a5 * b4 + a8 * b7,
        a2 * b2 + a5 * b5 + a8 * b8,
    )


def _rodrigues(w: Vec, angle: float) -> Mat:
    """e^{ŵ angle} for a unit axis w."""
    x, y, z = w
    c, s = math.cos(angle), math.sin(angle)
    v = 1.0 - c
    return (
        c + x * x * v,
        x * y * v - z * s,
        x * z * v + y * s,
        y * x * v + z * s,
        c + y * y * v,
        y * z * v - x * s,
        z * x * v - y * s,
        z * y * v + x * s,
        c + z * z * v,
    )


def _angle_about(w: Vec, p: Vec, q: Vec) -> float:
    """Paden–Kahan subproblem 1: θ with e^{ŵθ} p = q (p and q at equal height along w)."""
    w0, w1, w2 = w
    p0, p1, p2 = p
    q0, q1, q2 = q
    wp = w0 * p0 + w1 * p1 + w2 * p2
    wq = w0 * q0 + w1 * q1 + w2 * q2
    a0, a1, a2 = p0 - w0 * wp, p1 - w1 * wp, p2 - w2 * wp
    b0, b1, b2 = q0 - w0 * wq, q1 - w1 * wq, q2 - w2 * wq
    sine = w0 * (a1 * b2 - a2 * b1) + w1 * (a2 * b0 - a0 * b2) + w2 * (a0 * b1 - a1 * b0)
    return math.atan2(sine, a0 * b0 + a1 * b1 + a2 * b2)


def _unit_perpendicular(w: Vec) -> Vec:
    helper = (1.0, 0.0, 0.0) if abs(w[0]) < 0.9 else (0.0, 1.0, 0.0)
    v = _cross(w, helper)
    size = math.sqrt(_dot(v, v))
    return (v[0] / size, v[1] / size, v[2] / size)


class SphericalJoint:
    """Three intersecting revolute axes: solve e^{ŵ₁θ₁} e^{ŵ₂θ₂} e^{ŵ₃θ₃} = R."""

    def __init__(self, axes: np.ndarray) -> None:
        columns = np.asarray(axes, dtype=float)
        self.w1, self.w2, self.w3 = (
            _vec(columns[:, k] / np.linalg.norm(columns[:, k])) for k in range(3)
        )
        self._k = _dot(self.w1, self.w2)
        self._w12 = _cross(self.w1, self.w2)
        self._w12_sq = _dot(self._w12, self._w12)
        self._w2p = _dot(self.w2, self.w3)
        self._v3 = _unit_perpendicular(self.w3)

    @property
    def singular_second(self) -> float | None:
        """θ₂ (mod π) at which moved axis 3 lies on axis 1, the gimbal singularity where the
        two solutions meet, for axes 1 and 3 ⟂ axis 2 (every shipped wrist: θ₂ = 0 where
        axes 1 and 3 coincide at zero, ±π/2 where they are ⟂ there); None otherwise."""
        if abs(_dot(self.w1, self.w2)) > 1e-6 or abs(self._w2p) > 1e-6:
            return None
        return _angle_about(self.w2, self.w3, self.w1) % math.pi

    def solve(self, rotation: Mat, preferred_first: float) -> list[tuple[float, float, float]]:
        """All (θ₁, θ₂, θ₃) with e^{ŵ₁θ₁} e^{ŵ₂θ₂} e^{ŵ₃θ₃} = rotation (0, 1 or 2)."""
        w1, w2, w3 = self.w1, self.w2, self.w3
        p = w3
        q = _mv(rotation, p)
        w1q = _dot(w1, q)
        off_axis = (q[0] - w1[0] * w1q, q[1] - w1[1] * w1q, q[2] - w1[2] * w1q)
        options: list[tuple[float, Vec]] = []
        if _dot(off_axis, off_axis) < _SINGULAR * _SINGULAR:
            # gimbal singularity: moved axis 3 lies on axis 1, so θ1 is free.
            options.append((preferred_first, _mv(_rodrigues(w1, -preferred_first), q)))
        else:
            k, w2p = self._k, self._w2p
            denominator = 1.0 - k * k
            alpha = (w1q - k * w2p) / denominator
            beta = (w2p - k * w1q) / denominator
            gamma_sq = (1.0 - alpha * alpha - beta * beta - 2.0 * alpha * beta * k) / self._w12_sq
            if gamma_sq < -1e-9:
                return []
            gamma = math.sqrt(max(gamma_sq, 0.0))
            w12 = self._w12
            for g in (gamma, -gamma) if gamma > 1e-12 else (0.0,):
                c = (
                    alpha * w1[0] + beta * w2[0] + g * w12[0],
                    alpha * w1[1] + beta * w2[1] + g * w12[1],
                    alpha * w1[2] + beta * w2[2] + g * w12[2],
                )
                options.append((_angle_about(w1, c, q), c))
        solutions = []
        v3 = self._v3
        for theta1, c in options:
            theta2 = _angle_about(w2, p, c)
            rest = _mtm(_mm(_rodrigues(w1, theta1), _rodrigues(w2, theta2)), rotation)
            moved_axis = _mv(rest, w3)
            if (
                abs(moved_axis[0] - w3[0]) + abs(moved_axis[1] - w3[1]) + abs(moved_axis[2] - w3[2])
                > 1e-6
            ):
                continue  # numerically inconsistent branch
            theta3 = _angle_about(w3, v3, _mv(rest, v3))
            solutions.append((theta1, theta2, theta3))
        return solutions


def wrap_into_limits(value: float, lower: float, upper: float, seed: float) -> tuple[float, float]:
    """(value + 2πk nearest `seed` inside [lower, upper], 0.0), or, if no shift fits,
    (the shift nearest the range, how far outside it lies)."""
    base = seed + math.remainder(value - seed, _TWO_PI)
    if lower <= base <= upper:
        return base, 0.0
    return _wrap_outside(base, lower, upper)


def _wrap_outside(base: float, lower: float, upper: float) -> tuple[float, float]:
    best, best_excess = base, max(lower - base, base - upper)
    for shift in (_TWO_PI, -_TWO_PI, 2 * _TWO_PI, -2 * _TWO_PI):
        candidate = base + shift
        excess = max(lower - candidate, candidate - upper)
        if excess <= 0.0:
            return candidate, 0.0
        if excess < best_excess:
            best, best_excess = candidate, excess
    return best, best_excess


@dataclass(frozen=True)
class IkCandidate:
    """One analytic solution: joint values and how far outside the limits it lies."""

    q: np.ndarray
    limit_excess: float  # 0 when within the limits [rad]
    branch: tuple[int, int, int]  # (elbow sign index, shoulder branch, wrist branch)


class AnalyticIk:
    """All analytic IK solutions of an anthropomorphic arm (see the module docstring)."""

    def __init__(self, geometry: ArmGeometry, lower: np.ndarray, upper: np.ndarray) -> None:
        self.geometry = geometry
        self.lower = tuple(float(x) for x in lower)
        self.upper = tuple(float(x) for x in upper)
        self.shoulder = SphericalJoint(geometry.shoulder_axes_zero)
        self.wrist = SphericalJoint(geometry.wrist_axes_in_link4)
        self._elbow_axis = _vec(geometry.elbow_axis_in_link3)
        self.triangle = ElbowTriangle(
            float(geometry.elbow_angle_offset),
            float(geometry.wrist_distance_from_elbow_axis),
            float(geometry.tilt),
        )
        r3 = geometry.upper_arm_in_link3
        z4 = geometry.elbow_axis_in_link3
        # link 3's r, z_4 and y = r × z_4 turned to the base frame at q = 0: with
        # l = c_z z_4 + c_y y in link 3, R_3 R_3(0)ᵀ = [r, l, r × l] · [r₀, l₀, r₀ × l₀]ᵀ
        # where r₀ × l₀ = c_z y₀ − c_y z₀
        rotation = geometry.link3_rotation_zero
        self._r0 = _vec(rotation @ r3)
        self._z0 = _vec(rotation @ z4)
        self._y0 = _vec(rotation @ np.cross(r3, z4))
        self._link3_zero = _mat(geometry.link3_rotation_zero)
        self._link4_in_link3 = _mat(geometry.link4_in_link3_zero)
        self._hand_zero_t = _mat(geometry.hand_in_link4_zero.T)

    def arm_candidates(
        self,
        r: Vec,
        l: Vec,
        alpha: float,
        seed: np.ndarray,
        *,
        within_limits_only: bool = False,
    ) -> list[tuple[list[float], float, Mat, int, int]]:
        """Steps 2–4: the shoulder and elbow joints (q1..q4) of upper-arm direction r, triangle
        normal l and elbow angle α, whatever the wrist does: (values, limit excess, R_4
        row-major, elbow sign index, shoulder branch) per solution."""
        lower, upper = self.lower, self.upper
        seed_values = seed.tolist()
        rl = _cross(r, l)
        frame = (r[0], l[0], rl[0], r[1], l[1], rl[1], r[2], l[2], rl[2])
        triangle = self.triangle
        r0, z0, y0 = self._r0, self._z0, self._y0
        out: list[tuple[list[float], float, Mat, int, int]] = []
        for s_index, s in enumerate((1.0, -1.0)):
            raw_q4 = triangle.q4_of(alpha, s)
            if raw_q4 is None:
                continue  # α outside the tilted triangle's range
            q4, excess4 = wrap_into_limits(raw_q4, lower[3], upper[3], seed_values[3])
            if within_limits_only and excess4 > 0.0:
                continue
            if triangle.flat:
                cz, cy = s, 0.0
            else:
                _, cz, cy, _, _ = triangle.at(q4)
            post = (
                r0[0], r0[1], r0[2],
                cz * z0[0] + cy * y0[0], cz * z0[1] + cy * y0[1], cz * z0[2] + cy * y0[2],
                cz * y0[0] - cy * z0[0], cz * y0[1] - cy * z0[1], cz * y0[2] - cy * z0[2],
            )  # fmt: skip
            shoulder_target = _mm(frame, post)
            elbow_rel = _mm(_rodrigues(self._elbow_axis, q4), self._link4_in_link3)
            # the shoulder solutions realise shoulder_target = R_3 R_3(0)ᵀ exactly
            rotation4 = _mm(_mm(shoulder_target, self._link3_zero), elbow_rel)
            for sh_index, angles in enumerate(self.shoulder.solve(shoulder_target, seed_values[0])):
                values = [0.0, 0.0, 0.0, q4]
                excess = excess4
                for j in range(3):
                    values[j], joint_excess = wrap_into_limits(
                        angles[j], lower[j], upper[j], seed_values[j]
                    )
                    excess = max(excess, joint_excess)
                if within_limits_only and excess > 0.0:
                    continue
                out.append((values, excess, rotation4, s_index, sh_index))
        return out

    def candidates(
        self,
        r: Vec,
        l: Vec,
        alpha: float,
        hand: Mat,
        seed: np.ndarray,
        *,
        within_limits_only: bool = False,
    ) -> list[IkCandidate]:
        """Every solution for upper-arm direction r, triangle normal l, elbow angle α and
        hand-frame rotation (row-major), sorted by limit excess then distance to `seed`.

        With `within_limits_only`, branches whose shoulder or elbow already leave the
        limits are not carried on to the wrist (the fast path of `Arm.ik_*`).
        """
        lower, upper = self.lower, self.upper
        seed_values = seed.tolist()
        out: list[IkCandidate] = []
        for arm_values, excess, rotation4, s_index, sh_index in self.arm_candidates(
            r, l, alpha, seed, within_limits_only=within_limits_only
        ):
            wrist_target = _mm(_mtm(rotation4, hand), self._hand_zero_t)
            for wr_index, wrist_angles in enumerate(self.wrist.solve(wrist_target, seed_values[4])):
                values = [*arm_values, 0.0, 0.0, 0.0]
                total = excess
                for j in range(3):
                    values[4 + j], joint_excess = wrap_into_limits(
                        wrist_angles[j], lower[4 + j], upper[4 + j], seed_values[4 + j]
                    )
                    total = max(total, joint_excess)
                if within_limits_only and total > 0.0:
                    continue
                out.append(IkCandidate(np.array(values), total, (s_index, sh_index, wr_index)))
        out.sort(key=lambda c: (c.limit_excess, float((c.q - seed) @ (c.q - seed))))
        return out

    def nearest(
        self,
        r: Vec,
        l: Vec,
        alpha: float,
        hand: Mat,
        seed: np.ndarray,
        margin: float = 0.0,
        within: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> np.ndarray | None:
        """The solution within the limits nearest `seed` (the first of `candidates(...,
        within_limits_only=True)`), or None: branch and bound, the shoulder–elbow branches
        taken nearest first, and a branch's wrist left unsolved once its q1..q4 alone lie
        farther from the seed than the best whole solution found. With `margin`, the first
        of those candidates that also keeps `margin` from every limit; with `within` (low,
        high), per joint, the first that also lies between those instead."""
        lower, upper = self.lower, self.upper
        if within is None:
            low = [x + margin for x in lower]
            high = [x - margin for x in upper]
        else:
            low, high = within[0].tolist(), within[1].tolist()
        narrowed = within is not None or margin > 0.0
        seed_values = seed.tolist()
        arms = []
        for arm_values, _, rotation4, _, _ in self.arm_candidates(
            r, l, alpha, seed, within_limits_only=True
        ):
            if narrowed and any(not low[j] <= arm_values[j] <= high[j] for j in range(4)):
                continue
            partial = sum((arm_values[j] - seed_values[j]) ** 2 for j in range(4))
            arms.append((partial, arm_values, rotation4))
        arms.sort(key=lambda item: item[0])
        best: list[float] | None = None
        best_distance = math.inf
        for partial, arm_values, rotation4 in arms:
            if partial >= best_distance:
                break
            wrist_target = _mm(_mtm(rotation4, hand), self._hand_zero_t)
            for wrist_angles in self.wrist.solve(wrist_target, seed_values[4]):
                distance = partial
                values = [*arm_values, 0.0, 0.0, 0.0]
                for j in range(3):
                    values[4 + j], excess = wrap_into_limits(
                        wrist_angles[j], lower[4 + j], upper[4 + j], seed_values[4 + j]
                    )
                    if excess > 0.0 or not low[4 + j] <= values[4 + j] <= high[4 + j]:
                        break
                    distance += (values[4 + j] - seed_values[4 + j]) ** 2
                else:
                    if distance < best_distance:
                        best, best_distance = values, distance
        return None if best is None else np.array(best)
