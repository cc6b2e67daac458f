"""The arm evaluated in one space at speed: state, state error and Jacobian (eq. 8).

`Arm.differential` builds a pose object, both Jacobians and the states at every call. A
velocity-level controller needs less: the state of ONE space as plain floats, its error to
a reference, and the 7×7 Jacobian of that space in a preallocated buffer. `SpaceEvaluator`
(`Arm.evaluator(space)`) computes exactly that from one `pinocchio.computeJointJacobians`
call, reading the joint placements and the world-frame joint Jacobian through numpy views
of pinocchio's Data (checked live on construction, with a slower fallback), so one update
costs a handful of numpy calls and some scalar arithmetic.

Conventions are this layer's (`model`, `swivel`), and the tests check every
number against `Arm.differential` / `Arm.states` on every shipped arm:

- CPSA state (13 floats): P_w = W − S [m] (3), O_w = R_7 H [f, p, f×p] row-major (9), θ_sw.
- HAT state (19 floats): O_s = [r, l, r×l] row-major (9), θ_e = α [rad], O_w (9).
- l = ±z_4 with the sign of sin ψ, ψ = remainder(ψ0 + q_4, 2π); α = |ψ| (a triangle tilted
  off the plane ⟂ z_4: `a2ml_tamp.arm.elbow`). S is read from link 3 (it moves with q1, q2
  when the shoulder axes miss; then P_w' subtracts its velocity).
- J_cs rows [P_w'; O_w'; θ_sw'] and J_tr rows [O_s'; θ_e'; O_w'] (eq. 8). With J the
  world-frame joint Jacobian (columns: joint twists [v_o; ω] at the base origin):
  P_w' = (J_v − [W]× J_ω) on joints 1–4, O_w' = J_ω, O_s' = J_ω on joints 1–3,
  θ_e' = (l·z_4) q_4', and θ_sw' = a_w·P_w' − x̂·O_s' (`swivel.swivel_terms`).

State error (the velocity layout of eq. 7, what velocity-based kinematic control
multiplies): positions x_ref − x [m]; orientations the rotation vector of R_ref Rᵀ [rad]
(base frame, like the angular velocities); θ_sw the difference wrapped to (−π, π]; θ_e the
plain difference.
"""

from __future__ import annotations

import ctypes
import math
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm.swivel import swivel_terms
from a2ml_tamp.errors import A2mlError

if TYPE_CHECKING:
    from a2ml_tamp.arm.model import Arm

_TWO_PI = 2.0 * math.pi
SPACES = ("cpsa", "hat")


def wrap_angle(angle: float) -> float:
    """`angle` [rad] wrapped to (−π, π]."""
    wrapped = math.remainder(angle, _TWO_PI)
    return math.pi if wrapped == -math.pi else wrapped


def rotation_error(reference: list[float], current: list[float]) -> tuple[float, float, float]:
    """The rotation vector [rad] of R_ref Rᵀ (both row-major, 9 floats): the rotation that
    takes the current frame onto the reference, in the base frame. Scalar arithmetic."""
    a0, a1, a2, a3, a4, a5, a6, a7, a8 = reference
    b0, b1, b2, b3, b4, b5, b6, b7, b8 = current
    # M = A Bᵀ: M_ij = row i of A · row j of B
    m00 = a0 * b0 + a1 * b1 + a2 * b2
    m11 = a3 * b3 + a4 * b4 + a5 * b5
    m22 = a6 * b6 + a7 * b7 + a8 * b8
    m01 = a0 * b3 + a1 * b4 + a2 * b5
    m10 = a3 * b0 + a4 * b1 + a5 * b2
    m02 = a0 * b6 + a1 * b7 + a2 * b8
    m20 = a6 * b0 + a7 * b1 + a8 * b2
    m12 = a3 * b6 + a4 * b7 + a5 * b8
    m21 = a6 * b3 + a7 * b4 + a8 * b5
    x, y, z = 0.5 * (m21 - m12), 0.5 * (m02 - m20), 0.5 * (m10 - m01)  # sin θ · axis
    sine = math.sqrt(x * x + y * y + z * z)
    cosine = 0.5 * (m00 + m11 + m22 - 1.0)
    if cosine > -0.99:
        if sine < 1e-12:
            return (x, y, z)
        scale = math.atan2(sine, cosine) / sine
        return (x * scale, y * scale, z * scale)
    # near π the skew part vanishes: the axis comes from the symmetric part, M + Mᵀ − 2 cos θ I
    # = 2 (1 − cos θ) u uᵀ; the sign of u from the (small) skew part
    angle = math.atan2(sine, cosine)
    one_minus = 1.0 - cosine
    diagonal = (m00 - cosine, m11 - cosine, m22 - cosine)
    k = max(range(3), key=lambda i: diagonal[i])
    sym = (
        (m00 - cosine, 0.5 * (m01 + m10), 0.5 * (m02 + m20)),
        (0.5 * (m01 + m10), m11 - cosine, 0.5 * (m12 + m21)),
        (0.5 * (m02 + m20), 0.5 * (m12 + m21), m22 - cosine),
    )[k]
    norm = math.sqrt(max(diagonal[k], 0.0) * one_minus)
    if norm == 0.0:
        return (0.0, 0.0, 0.0)
    u = (sym[0] / norm, sym[1] / norm, sym[2] / norm)
    length = math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])
    u = (u[0] / length, u[1] / length, u[2] / length)
    if u[0] * x + u[1] * y + u[2] * z < 0.0:
        u = (-u[0], -u[1], -u[2])
    return (u[0] * angle, u[1] * angle, u[2] * angle)


_PLACEMENT_DOUBLES = 12  # a pinocchio SE3: rotation (9, column-major), then translation (3)


def _placement_rows(data: pin.Data) -> np.ndarray | None:
    """An (n_joints, 12) view [R column-major, t] of `data.oMi`, or None if the memory is not
    laid out that way. Checked against the accessors, so call it after a kinematics pass."""
    oMi = data.oMi
    rotations = [oMi[j].rotation for j in range(len(oMi))]
    addresses = [r.__array_interface__["data"][0] for r in rotations]
    stride = 8 * _PLACEMENT_DOUBLES
    if any(r.flags.owndata or not r.flags.f_contiguous for r in rotations) or any(
        address != addresses[0] + j * stride for j, address in enumerate(addresses)
    ):
        return None
    count = len(addresses) * _PLACEMENT_DOUBLES
    flat = np.ctypeslib.as_array((ctypes.c_double * count).from_address(addresses[0]))
    view = flat.reshape(len(addresses), _PLACEMENT_DOUBLES)
    for row, placement in zip(view, oMi, strict=True):
        expected = np.concatenate([placement.rotation.T.reshape(-1), placement.translation])
        if not np.array_equal(row, expected):
            return None
    return view


def _hand_axes_in_7(arm: Arm) -> tuple[float, ...]:
    """K with O_w = R_7 · K (row-major, 9 floats): the hand axes [f, p, f×p] in link 7."""
    descriptor = arm.descriptor
    hand = arm.model.frames[arm.model.getFrameId(descriptor.hand_frame)]
    if hand.parentJoint != 7:
        raise A2mlError(f"the hand frame {descriptor.hand_frame!r} must hang on joint 7")
    finger = np.asarray(descriptor.finger_axis, dtype=float)
    palm = np.asarray(descriptor.palm_axis, dtype=float)
    axes = np.column_stack([finger, palm, np.cross(finger, palm)])
    return tuple((hand.placement.rotation @ axes).reshape(-1).tolist())


class SpaceEvaluator:
    """State, error and weighted Jacobian of `arm` in `space`, for a loop that calls `update`
    once per step. Holds its own pinocchio Data (the arm's is untouched); not thread-safe.

    After `update(q, weights)`: `jacobian` holds W J (W = diag(weights), J = J_cs or J_tr
    at q; J itself for weights None), in the 7×7 array given as `jacobian` (any writable
    view, e.g. part of a larger buffer) or an own one; `state` is the flat state (list of
    floats, layout in the module docstring).
    """

    def __init__(self, arm: Arm, space: str, jacobian: np.ndarray | None = None) -> None:
        if space not in SPACES:
            raise A2mlError(f"space must be one of {', '.join(SPACES)}, got {space!r}")
        if jacobian is None:
            jacobian = np.zeros((7, 7))
        elif jacobian.shape != (7, 7) or jacobian.dtype != np.float64:
            raise A2mlError("the Jacobian buffer must be a (7, 7) float64 array")
        self.arm = arm
        self.space = space
        self.jacobian = jacobian
        self._model = arm.model
        self._data = arm.model.createData()
        geometry = arm.geometry
        self._shoulder_in_3 = tuple(float(v) for v in geometry.shoulder_in_link3)
        self._shoulder_moves = bool(max(geometry.centres.shoulder_misses) > 1e-12)
        self._triangle = arm._ik.triangle
        self._shoulder_operator = np.zeros((4, 6))
        self._shoulder_entries = np.ravel_multi_index(
            (
                np.array([0, 1, 2, 0, 0, 1, 1, 2, 2, 3, 3, 3, 3, 3, 3]),
                np.array([0, 1, 2, 4, 5, 3, 5, 3, 4, 0, 1, 2, 3, 4, 5]),
            ),
            (4, 6),
        )
        self._wrist_in_4 = tuple(float(v) for v in geometry.wrist_in_link4)
        self._upper_arm_in_3 = tuple(float(v) for v in geometry.upper_arm_in_link3)
        self._elbow_axis_in_3 = tuple(float(v) for v in geometry.elbow_axis_in_link3)
        self._hand_axes = _hand_axes_in_7(arm)
        self._ones = [1.0] * 7
        self._product = np.empty((7, 7))
        self._operator = np.zeros((7, 6))
        self._operator_flat = self._operator.reshape(-1)
        self._compile_layout(space)
        pin.computeJointJacobians(self._model, self._data, np.asarray(arm.home, dtype=float))
        self._J = self._data.J  # world-frame joint Jacobian, a live view (checked below)
        self._placements = _placement_rows(self._data)
        # the joint-4 axis in link 4 (z_4 = R_4 · this), from the world Jacobian's column 4
        rotation_4 = self._data.oMi[4].rotation
        self._axis_4 = tuple((rotation_4.T @ self._J[3:6, 3]).tolist())
        self._check_views()

    def _compile_layout(self, space: str) -> None:
        """The state's length, which Jacobian entries a space's rows use (the mask) and
        where the operator's weighted entries go."""
        self._mask = np.zeros((7, 7))
        if space == "cpsa":
            # rows: P_w' = [I, −[W]×] J (joints 1–4); O_w' = [0, I] J; θ_sw' = a_w·P_w' − x̂·ω_s
            self._mask[0:3, 0:4] = 1.0
            self._mask[3:6, :] = 1.0
            self._mask[6, 0:4] = 1.0
            rows = [0, 1, 2, 0, 0, 1, 1, 2, 2, 3, 4, 5, 6, 6, 6, 6, 6, 6]
            cols = [0, 1, 2, 4, 5, 3, 5, 3, 4, 3, 4, 5, 0, 1, 2, 3, 4, 5]
            self.state: list[float] = [0.0] * 13
        else:
            # rows: O_s' = [0, I] J (joints 1–3); θ_e' = ±1 on joint 4; O_w' = [0, I] J
            self._mask[0:3, 0:3] = 1.0
            self._mask[4:7, :] = 1.0
            rows = [0, 1, 2, 4, 5, 6]
            cols = [3, 4, 5, 3, 4, 5]
            self.state = [0.0] * 19
        self._entries = np.ravel_multi_index((np.array(rows), np.array(cols)), (7, 6))

    def _check_views(self) -> None:
        """The Jacobian view must follow pinocchio's Data; the placements view, if any, too."""
        data = self._data
        for q in (self.arm.lower + 0.3 * (self.arm.upper - self.arm.lower), self.arm.home):
            pin.computeJointJacobians(self._model, data, np.asarray(q, dtype=float))
            if self._J.flags.owndata or not np.array_equal(self._J, data.J):
                raise A2mlError(
                    "this pinocchio build does not expose Data.J as a live view; the QP loop "
                    "needs it (pinocchio >= 3)"
                )
            if self._placements is not None and not np.array_equal(
                self._placements[4, 9:12], data.oMi[4].translation
            ):
                self._placements = None

    def _read_placements(self) -> list[list[float]]:
        """[R (column-major), t] of joints 3..7 as lists."""
        if self._placements is not None:
            return self._placements[3:8].tolist()
        oMi = self._data.oMi
        return [
            [*oMi[j].rotation.T.reshape(-1).tolist(), *oMi[j].translation.tolist()]
            for j in range(3, 8)
        ]

    def update(self, q: np.ndarray, weights: list[float] | None = None) -> None:
        """Kinematics at q [rad] (7,): fills `state` and `jacobian` (= W J)."""
        pin.computeJointJacobians(self._model, self._data, q)
        link3, link4, _, _, link7 = self._read_placements()
        c0, c1, c2, c3, c4, c5, c6, c7, c8 = link7[0:9]
        k0, k1, k2, k3, k4, k5, k6, k7, k8 = self._hand_axes
        o_w = [
            c0 * k0 + c3 * k3 + c6 * k6,
            c0 * k1 + c3 * k4 + c6 * k7,
            c0 * k2 + c3 * k5 + c6 * k8,
            c1 * k0 + c4 * k3 + c7 * k6,
            c1 * k1 + c4 * k4 + c7 * k7,
            c1 * k2 + c4 * k5 + c7 * k8,
            c2 * k0 + c5 * k3 + c8 * k6,
            c2 * k1 + c5 * k4 + c8 * k7,
            c2 * k2 + c5 * k5 + c8 * k8,
        ]
        elbow = self._triangle.at(float(q[3]))
        w = self._ones if weights is None else weights
        if self.space == "cpsa":
            self._update_cpsa(link3, link4, o_w, elbow, w)
        else:
            self._update_hat(link3, o_w, elbow, w)

    def _update_cpsa(
        self,
        link3: list[float],
        link4: list[float],
        o_w: list[float],
        elbow: tuple[float, float, float, float, float],
        w: list[float],
    ) -> None:
        """CPSA state x = (P_w, O_w, θ_sw) and W J_cs (eq. 8) from the link placements.

        Long because it is one straight-line numeric kernel on floats, run every QP step:
        split into calls, it would pay Python's call cost for each product."""
        _, c_z, c_y, _, turn = elbow
        d0, d1, d2, d3, d4, d5, d6, d7, d8, t0, t1, t2 = link3
        v0, v1, v2 = self._shoulder_in_3
        s0 = d0 * v0 + d3 * v1 + d6 * v2 + t0
        s1 = d1 * v0 + d4 * v1 + d7 * v2 + t1
        s2 = d2 * v0 + d5 * v1 + d8 * v2 + t2
        c0, c1, c2, c3, c4, c5, c6, c7, c8, p0, p1, p2 = link4
        u0, u1, u2 = self._wrist_in_4
        wx = c0 * u0 + c3 * u1 + c6 * u2 + p0
        wy = c1 * u0 + c4 * u1 + c7 * u2 + p1
        wz = c2 * u0 + c5 * u1 + c8 * u2 + p2
        a0, a1, a2 = self._axis_4
        z4x = c0 * a0 + c3 * a1 + c6 * a2
        z4y = c1 * a0 + c4 * a1 + c7 * a2
        z4z = c2 * a0 + c5 * a1 + c8 * a2
        if c_y == 0.0:
            lx, ly, lz = c_z * z4x, c_z * z4y, c_z * z4z
        else:  # a tilted triangle: l = c_z z_4 + c_y (r × z_4)
            u0, u1, u2 = self._upper_arm_in_3
            rx = d0 * u0 + d3 * u1 + d6 * u2
            ry = d1 * u0 + d4 * u1 + d7 * u2
            rz = d2 * u0 + d5 * u1 + d8 * u2
            lx = c_z * z4x + c_y * (ry * z4z - rz * z4y)
            ly = c_z * z4y + c_y * (rz * z4x - rx * z4z)
            lz = c_z * z4z + c_y * (rx * z4y - ry * z4x)
        x, y, z = wx - s0, wy - s1, wz - s2
        theta, (ux, uy, uz), (ax, ay, az) = swivel_terms(x, y, z, lx, ly, lz)
        state = self.state
        state[0], state[1], state[2] = x, y, z
        state[3:12] = o_w
        state[12] = theta
        w0, w1, w2, w3, w4, w5, w6 = w
        # the operator W [[I, −[W]×]; [0, I]; [a_w, W × a_w − x̂]] on the world Jacobian
        self._operator_flat[self._entries] = (
            w0,
            w1,
            w2,
            w0 * wz,
            -w0 * wy,
            -w1 * wz,
            w1 * wx,
            w2 * wy,
            -w2 * wx,
            w3,
            w4,
            w5,
            w6 * ax,
            w6 * ay,
            w6 * az,
            w6 * (wy * az - wz * ay - ux),
            w6 * (wz * ax - wx * az - uy),
            w6 * (wx * ay - wy * ax - uz),
        )
        self._operator.dot(self._J, out=self._product)
        jacobian = self.jacobian
        np.multiply(self._product, self._mask, out=jacobian)
        # ω_s leaves out joint 4: the row above took −x̂·z_4 on column 4; give it back
        jacobian[6, 3] += w6 * (ux * z4x + uy * z4y + uz * z4z)
        if turn != 0.0:  # ω_s gains turn·r on joint 4 (a tilted triangle)
            jacobian[6, 3] -= w6 * turn * (ux * rx + uy * ry + uz * rz)
        if self._shoulder_moves:  # P_w' = W' − S', S' = v + ω × S on joints 1–3
            # rows: W [I, −[S]×] and w6 a_w·[I, −[S]×] = [a_w, S × a_w] (weighted)
            self._shoulder_operator.reshape(-1)[self._shoulder_entries] = (
                w0, w1, w2, w0 * s2, -w0 * s1, -w1 * s2, w1 * s0, w2 * s1, -w2 * s0,
                w6 * ax, w6 * ay, w6 * az,
                w6 * (s1 * az - s2 * ay), w6 * (s2 * ax - s0 * az), w6 * (s0 * ay - s1 * ax),
            )  # fmt: skip
            correction = self._shoulder_operator.dot(self._J[:, 0:3])
            jacobian[0:3, 0:3] -= correction[0:3]
            jacobian[6, 0:3] -= correction[3]

    def _update_hat(
        self,
        link3: list[float],
        o_w: list[float],
        elbow: tuple[float, float, float, float, float],
        w: list[float],
    ) -> None:
        alpha, c_z, c_y, alpha_rate, turn = elbow
        c0, c1, c2, c3, c4, c5, c6, c7, c8 = link3[0:9]
        u0, u1, u2 = self._upper_arm_in_3
        rx = c0 * u0 + c3 * u1 + c6 * u2
        ry = c1 * u0 + c4 * u1 + c7 * u2
        rz = c2 * u0 + c5 * u1 + c8 * u2
        e0, e1, e2 = self._elbow_axis_in_3
        zx = c0 * e0 + c3 * e1 + c6 * e2
        zy = c1 * e0 + c4 * e1 + c7 * e2
        zz = c2 * e0 + c5 * e1 + c8 * e2
        lx, ly, lz = c_z * zx, c_z * zy, c_z * zz
        if c_y != 0.0:  # a tilted triangle: l = c_z z_4 + c_y (r × z_4)
            lx += c_y * (ry * zz - rz * zy)
            ly += c_y * (rz * zx - rx * zz)
            lz += c_y * (rx * zy - ry * zx)
        cx, cy, cz = ry * lz - rz * ly, rz * lx - rx * lz, rx * ly - ry * lx
        state = self.state
        state[0:9] = (rx, lx, cx, ry, ly, cy, rz, lz, cz)
        state[9] = alpha
        state[10:19] = o_w
        w0, w1, w2, w3, w4, w5, w6 = w
        self._operator_flat[self._entries] = (w0, w1, w2, w4, w5, w6)
        self._operator.dot(self._J, out=self._product)
        jacobian = self.jacobian
        np.multiply(self._product, self._mask, out=jacobian)
        jacobian[3, 3] = alpha_rate * w3  # θ_e' = (l · z_4) q_4' on a triangle ⟂ z_4
        if turn != 0.0:  # O_s turns about r with q4 on a tilted triangle
            jacobian[0, 3] = w0 * turn * rx
            jacobian[1, 3] = w1 * turn * ry
            jacobian[2, 3] = w2 * turn * rz

    def error(self, reference: list[float]) -> list[float]:
        """x_ref − x in the velocity layout of eq. 7 (7 floats) for a flat reference state of
        this space, at the configuration of the last `update`."""
        state = self.state
        if self.space == "cpsa":
            ex, ey, ez = rotation_error(reference[3:12], state[3:12])
            return [
                reference[0] - state[0],
                reference[1] - state[1],
                reference[2] - state[2],
                ex,
                ey,
                ez,
                wrap_angle(reference[12] - state[12]),
            ]
        sx, sy, sz = rotation_error(reference[0:9], state[0:9])
        wx, wy, wz = rotation_error(reference[10:19], state[10:19])
        return [sx, sy, sz, reference[9] - state[9], wx, wy, wz]
