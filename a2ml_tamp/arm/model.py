"""A 7-DoF anthropomorphic arm: forward maps to CPSA and HAT, their Jacobians, IK.

Built once from a descriptor and its URDF (pinocchio), then reused; an `Arm` holds one
pinocchio Data, so one Arm should not be shared between threads.

Conventions: everything in the base frame (z up), P_w = W − S, r = (E − S)/l_u,
l ∝ (W − E) × (E − S), α the angle at E, θ_sw full-circle (eq. 10). S, E, W are points fixed
in links 3, 3 and 4 (`a2ml_tamp.arm.centres`): on an arm whose axes miss (G1, TALOS, Panda)
S moves with q1, q2, and every state is their forward kinematics, exact for the real arm.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TypeVar

import numpy as np
import pinocchio as pin

from a2ml_tamp.arm.chain import ArmGeometry, analyse_chain
from a2ml_tamp.arm.collision_bodies import build_collision_model
from a2ml_tamp.arm.collision_exclusions import arm_exclusions
from a2ml_tamp.arm.descriptor import DEFAULT_ACCELERATION_LIMIT, ArmDescriptor
from a2ml_tamp.arm.evaluator import SpaceEvaluator
from a2ml_tamp.arm.ik import AnalyticIk, IkCandidate, Mat, Vec, hand_rotation_of
from a2ml_tamp.arm.mapping import cpsa_to_hat, hat_to_cpsa, triangle_of_cpsa
from a2ml_tamp.arm.states import CpsaState, HatState
from a2ml_tamp.arm.swivel import swivel_angle, swivel_jacobian_row
from a2ml_tamp.arm.unit_vectors import UP_TOLERANCE_DEG, up_rotation
from a2ml_tamp.errors import (
    A2mlError,
    Location,
    NotAnthropomorphicError,
    OutOfLimitsError,
    RobotModelError,
    UnreachableError,
)

_WRIST_FRAME = "a2ml_wrist_centre"
_SHOULDER_FRAME = "a2ml_shoulder_centre"


_State = TypeVar("_State", CpsaState, HatState)

IkProblem = tuple[Vec, Vec, float, Mat]
"""(r, l, α, hand rotation row-major): what the IK kernel solves."""


def _unchecked(cls: type[_State], **values: object) -> _State:
    """A state built from values the FK computed (already valid): skip re-validation."""
    state = object.__new__(cls)
    state.__dict__.update(values)
    return state


def _vec3(vector: np.ndarray) -> Vec:
    x, y, z = vector.tolist()
    return (x, y, z)


class ArmPose:
    """The arm's key points and frames at one configuration (base frame).

    q, shoulder S, elbow E, wrist W, hand_position, hand_rotation, O_w = [f, p, f×p],
    r, l, alpha (the triangle angle at E), elbow_axis z_4. Read-only by convention; built
    on every forward-kinematics call, so it is a plain slotted object.
    """

    __slots__ = (
        "O_w",
        "alpha",
        "elbow",
        "elbow_axis",
        "hand_position",
        "hand_rotation",
        "l",
        "q",
        "r",
        "shoulder",
        "wrist",
    )

    def __init__(
        self,
        q: np.ndarray,
        shoulder: np.ndarray,
        elbow: np.ndarray,
        wrist: np.ndarray,
        hand_position: np.ndarray,
        hand_rotation: np.ndarray,
        O_w: np.ndarray,
        r: np.ndarray,
        l: np.ndarray,
        alpha: float,
        elbow_axis: np.ndarray,
    ) -> None:
        self.q = q
        self.shoulder = shoulder
        self.elbow = elbow
        self.wrist = wrist
        self.hand_position = hand_position
        self.hand_rotation = hand_rotation
        self.O_w = O_w
        self.r = r
        self.l = l
        self.alpha = alpha
        self.elbow_axis = elbow_axis

    @property
    def P_w(self) -> np.ndarray:
        return self.wrist - self.shoulder


class ArmDifferential:
    """A pose with both 7×7 Jacobians (eq. 8): V_cs = J_cs Q', V_tr = J_tr Q'.

    J_cs rows: P_w' (0:3), O_w' (3:6), θ_sw' (6); J_tr rows: O_s' (0:3), θ_e' (3),
    O_w' (4:7). J_w (3×7): wrist-centre velocity; J_s (3×7): upper-arm angular velocity
    (joints 1–3); J_hand (3×7): hand angular velocity. `cpsa` and `hat` are the states.
    J_cs and J_w are None when only the HAT space was asked for.
    """

    __slots__ = ("J_cs", "J_hand", "J_s", "J_tr", "J_w", "_cpsa", "_hat", "pose")

    def __init__(self, pose: ArmPose, J_cs: np.ndarray | None, J_tr: np.ndarray) -> None:
        self.pose = pose
        self.J_cs = J_cs
        self.J_tr = J_tr
        self.J_w = J_cs[0:3] if J_cs is not None else None
        self.J_hand = J_tr[4:7]
        self.J_s = J_tr[0:3]
        self._cpsa: CpsaState | None = None
        self._hat: HatState | None = None

    @property
    def cpsa(self) -> CpsaState:
        if self._cpsa is None:
            self._cpsa = Arm._cpsa_of(self.pose)
        return self._cpsa

    @property
    def hat(self) -> HatState:
        if self._hat is None:
            self._hat = Arm._hat_of(self.pose)
        return self._hat


class Arm:
    """A 7-DoF anthropomorphic arm in both A²ML representation spaces."""

    def __init__(self, descriptor: ArmDescriptor) -> None:
        self.descriptor = descriptor
        self.name = descriptor.name
        self.description = descriptor.description
        self.notes: tuple[str, ...] = descriptor.notes
        """What the descriptor reading adjusted (normalised unit vectors), for the user."""
        self.urdf_text = descriptor.urdf_text
        warnings: list[str] = []
        self.model, self.collision_model = _build_models(descriptor, warnings)
        self.collision_exclude = arm_exclusions(descriptor, self.model, warnings)
        """(link, link) pairs never checked: the descriptor's and its SRDF's."""
        if descriptor.hand_axes_guessed:
            warnings.append(
                f"the hand axes of {descriptor.hand_frame!r} were guessed by `a2ml-tamp setup`: "
                "check finger_axis and palm_axis, then remove hand.axes_guessed"
            )
        self.warnings: tuple[str, ...] = tuple(warnings)
        """Notes on the model a user should see (CLI, plan results, GET /robots)."""
        self.data = self.model.createData()
        self.joint_names: tuple[str, ...] = tuple(self.model.names[1:8])
        self._read_limits(descriptor)
        self._hand_frame = self.model.getFrameId(descriptor.hand_frame)
        self._analyse_chain(descriptor)
        self._add_centre_frames()
        self.data = self.model.createData()
        self._compile_hand_and_link_columns(descriptor)
        self._ik = AnalyticIk(self.geometry, self.lower, self.upper)
        self._triangle = self._ik.triangle
        self._read_hand_size(descriptor)
        self._read_home(descriptor)

    def _read_limits(self, descriptor: ArmDescriptor) -> None:
        """Position and velocity limits from the URDF, acceleration and jerk limits from the
        descriptor (else the documented default; no jerk limit); all read-only."""
        self.lower = self.model.lowerPositionLimit.copy()
        self.upper = self.model.upperPositionLimit.copy()
        self.velocity_limit = self.model.velocityLimit.copy()
        self.acceleration_limit: np.ndarray = (
            np.array(descriptor.acceleration_limits, dtype=float)
            if descriptor.acceleration_limits is not None
            else np.full(7, DEFAULT_ACCELERATION_LIMIT)
        )  # [rad/s²] (descriptor `acceleration_limits`, else the documented default)
        self.jerk_limit: np.ndarray | None = (
            None if descriptor.jerk_limits is None else np.array(descriptor.jerk_limits)
        )  # [rad/s³] or None (not limited)
        for array in (self.lower, self.upper, self.velocity_limit, self.acceleration_limit):
            array.flags.writeable = False

    def _analyse_chain(self, descriptor: ArmDescriptor) -> None:
        """The arm's geometry (`analyse_chain`): l_u, l_f, its class and the shoulder centre;
        a chain that is not anthropomorphic is refused with the descriptor's name."""
        try:
            self.geometry: ArmGeometry = analyse_chain(
                self.model, self._hand_frame, descriptor.axis_tolerance, descriptor.source
            )
        except NotAnthropomorphicError as exc:
            raise NotAnthropomorphicError(
                f"{descriptor.name}: {exc.message}", Location(descriptor.source)
            ) from None
        g = self.geometry
        self.l_u = g.l_u
        self.l_f = g.l_f
        self.arm_class = g.arm_class
        """anthropomorphic / near, with the offsets found (`a2ml_tamp.arm.arm_class`)."""
        self.shoulder_centre = g.shoulder_centre.copy()
        """S at q = 0; it moves with q1, q2 only when the shoulder axes miss (ArmPose.shoulder)."""
        self.shoulder_centre.flags.writeable = False

    def _add_centre_frames(self) -> None:
        """Frames at the wrist centre W (on link 4) and the shoulder centre S (on link 3)."""
        g = self.geometry
        self._wrist_frame = self.model.addFrame(
            pin.Frame(_WRIST_FRAME, 4, pin.SE3(np.eye(3), g.wrist_in_link4), pin.FrameType.OP_FRAME)
        )
        self._shoulder_moves = bool(max(g.centres.shoulder_misses) > 1e-12)
        self._shoulder_frame = self.model.addFrame(
            pin.Frame(
                _SHOULDER_FRAME, 3, pin.SE3(np.eye(3), g.shoulder_in_link3), pin.FrameType.OP_FRAME
            )
        )

    def _compile_hand_and_link_columns(self, descriptor: ArmDescriptor) -> None:
        """The constant columns `pose` multiplies by the link placements: the hand frame and
        O_w = R_hand [f, p, f×p] in link 7; E, r, z_4, y = r × z_4 and S in link 3; W in 4."""
        g = self.geometry
        hand_placement = self.model.frames[self._hand_frame].placement
        axes = np.column_stack(
            [
                descriptor.finger_axis,
                descriptor.palm_axis,
                np.cross(descriptor.finger_axis, descriptor.palm_axis),
            ]
        )
        self._hand_axes_rows = tuple(axes.T.reshape(9).tolist())  # Hᵀ, row-major
        # link-7 columns: hand rotation (3), hand origin (1), O_w = R_hand [f, p, f×p] (3)
        self._hand_in_7 = np.zeros((4, 7))
        self._hand_in_7[0:3, 0:3] = hand_placement.rotation
        self._hand_in_7[0:3, 3] = hand_placement.translation
        self._hand_in_7[3, 3] = 1.0
        self._hand_in_7[0:3, 4:7] = hand_placement.rotation @ axes
        # link-3 columns: E, r, z_4, y = r × z_4, S
        self._link3_vectors = np.zeros((4, 5))
        self._link3_vectors[0:3] = np.column_stack(
            [
                g.elbow_in_link3,
                g.upper_arm_in_link3,
                g.elbow_axis_in_link3,
                np.cross(g.upper_arm_in_link3, g.elbow_axis_in_link3),
                g.shoulder_in_link3,
            ]
        )
        self._link3_vectors[3, 0] = 1.0
        self._link3_vectors[3, 4] = 1.0
        self._wrist_in_4 = np.append(g.wrist_in_link4, 1.0)

    def _read_hand_size(self, descriptor: ArmDescriptor) -> None:
        """The hand's length (the descriptor's, else wrist centre to hand frame) and depth."""
        pose = self.pose(np.zeros(7))  # the hand frame is rigid on the last link
        reach = float(np.linalg.norm(pose.hand_position - pose.wrist))
        self.hand_length: float = (
            descriptor.hand_length if descriptor.hand_length is not None else reach
        )
        """[m] wrist centre to the palm's centre along f."""
        self.hand_depth: float = descriptor.hand_depth
        """[m] palm centre to the palm's surface along p."""

    def _read_home(self, descriptor: ArmDescriptor) -> None:
        """The home configuration: the descriptor's (within the limits), else mid-range."""
        home = descriptor.home
        if home is not None:
            self._check_in_limits(home, "home")
            self.home = np.array(home, dtype=float)
        else:
            self.home = 0.5 * (self.lower + self.upper)
        self.home.flags.writeable = False

    def __repr__(self) -> str:
        return f"Arm({self.name!r}, l_u={self.l_u:.4f} m, l_f={self.l_f:.4f} m)"

    def summary(self) -> dict[str, object]:
        """Name, description, joints, their limits [rad, rad/s] and l_u, l_f [m] as plain
        JSON values (`a2ml-tamp robots --json`, GET /robots)."""
        return {
            "name": self.name,
            "description": self.description or "",
            "joint_names": list(self.joint_names),
            "lower": self.lower.tolist(),
            "upper": self.upper.tolist(),
            "velocity_limit": self.velocity_limit.tolist(),
            "acceleration_limit": self.acceleration_limit.tolist(),
            "jerk_limit": None if self.jerk_limit is None else self.jerk_limit.tolist(),
            "l_u": self.l_u,
            "l_f": self.l_f,
            "warnings": list(self.warnings),
        }

    # ------------------------------------------------------------------ limits
    def within_limits(self, q: np.ndarray, tolerance: float = 0.0) -> bool:
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self.lower - tolerance) and np.all(q <= self.upper + tolerance))

    def limit_violations(self, q: np.ndarray) -> tuple[tuple[str, float, float, float], ...]:
        """(joint, value, lower, upper) for every joint of q outside its limits."""
        return tuple(
            (name, float(value), float(lo), float(hi))
            for name, value, lo, hi in zip(self.joint_names, q, self.lower, self.upper, strict=True)
            if value < lo or value > hi
        )

    def _check_in_limits(self, q: np.ndarray, what: str) -> None:
        violations = self.limit_violations(q)
        if violations:
            text = ", ".join(
                f"{n} = {v:.4f} not in [{lo:.4f}, {hi:.4f}]" for n, v, lo, hi in violations
            )
            raise RobotModelError(f"{what} configuration outside the joint limits: {text}")

    def _as_q(self, q: np.ndarray | list[float]) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (7,) or not math.isfinite(math.fsum(q.tolist())):
            raise A2mlError(f"a configuration is 7 finite joint values, got {q!r}")
        return q

    # ------------------------------------------------------------------ forward maps
    def _pose_from_data(self, q: np.ndarray) -> ArmPose:
        data = self.data
        # one homogeneous product per link for all of its local points (w = 1) and
        # directions (w = 0): E, r, z_4 in link 3; W in link 4; the hand frame's axes,
        # origin and O_w = R_hand [f, p, f×p] in link 7
        link3 = data.oMi[3].homogeneous @ self._link3_vectors
        wrist = (data.oMi[4].homogeneous @ self._wrist_in_4)[0:3]
        link7 = data.oMi[7].homogeneous @ self._hand_in_7
        elbow_axis = link3[0:3, 2]
        # With a = S − E, b = W − E and ψ the signed angle from a to b about z_4: on a triangle
        # ⟂ z_4, l ∝ (W − E) × (E − S) = a × b = |a||b| sin ψ z_4; at sin ψ = 0 (arm straight
        # or folded) l is undefined and takes the value z_4. A tilted triangle: `elbow`.
        alpha, c_z, c_y, _, _ = self._triangle.at(float(q[3]))
        if c_y == 0.0:
            l_axis = -elbow_axis if c_z < 0.0 else elbow_axis
        else:
            l_axis = c_z * elbow_axis + c_y * link3[0:3, 3]
        return ArmPose(
            q,
            link3[0:3, 4],
            link3[0:3, 0],
            wrist,
            link7[0:3, 3],
            link7[0:3, 0:3],
            link7[0:3, 4:7],
            link3[0:3, 1],
            l_axis,
            alpha,
            elbow_axis,
        )

    def pose(self, q: np.ndarray | list[float]) -> ArmPose:
        """Key points S, E, W, the hand frame and the triangle at configuration q."""
        q = self._as_q(q)
        pin.forwardKinematics(self.model, self.data, q)
        return self._pose_from_data(q)

    @staticmethod
    def _cpsa_of(pose: ArmPose) -> CpsaState:
        P_w = pose.wrist - pose.shoulder
        return _unchecked(CpsaState, P_w=P_w, O_w=pose.O_w, theta_sw=swivel_angle(P_w, pose.l))

    @staticmethod
    def _hat_of(pose: ArmPose) -> HatState:
        frame = pose.O_w.T  # rows f, p, f×p
        return _unchecked(HatState, r=pose.r, l=pose.l, alpha=pose.alpha, f=frame[0], p=frame[1])

    def cpsa(self, q: np.ndarray | list[float]) -> CpsaState:
        """The CPSA state (P_w, O_w, θ_sw) at q (eq. 10; θ_sw conventions: `swivel`)."""
        return self._cpsa_of(self.pose(q))

    def cpsa_along(self, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """P_w (n, 3), O_w (n, 3, 3) and θ_sw (n,) at the configurations qs (n, 7): `cpsa` of
        each, with the links' frame products done for all of them at once (a path's
        variables, where one `cpsa` call per configuration would cost several times more)."""
        qs = np.asarray(qs, dtype=float).reshape(-1, 7)
        frames = np.empty((3, len(qs), 4, 4))
        model, data = self.model, self.data
        for k, q in enumerate(qs):
            pin.forwardKinematics(model, data, q)
            frames[0, k] = data.oMi[3].homogeneous
            frames[1, k] = data.oMi[4].homogeneous
            frames[2, k] = data.oMi[7].homogeneous
        link3 = frames[0] @ self._link3_vectors
        wrist = (frames[1] @ self._wrist_in_4)[:, 0:3]
        O_w = (frames[2] @ self._hand_in_7)[:, 0:3, 4:7]
        P_w = wrist - link3[:, 0:3, 4]
        theta_sw = np.empty(len(qs))
        for k, q4 in enumerate(qs[:, 3].tolist()):
            _, c_z, c_y, _, _ = self._triangle.at(q4)
            elbow_axis = link3[k, 0:3, 2]
            if c_y == 0.0:
                l_axis = -elbow_axis if c_z < 0.0 else elbow_axis
            else:
                l_axis = c_z * elbow_axis + c_y * link3[k, 0:3, 3]
            theta_sw[k] = swivel_angle(P_w[k], l_axis)
        return P_w, O_w, theta_sw

    def hat(self, q: np.ndarray | list[float]) -> HatState:
        """The HAT state (r, l, α, f, p) at q."""
        return self._hat_of(self.pose(q))

    def states(self, q: np.ndarray | list[float]) -> tuple[CpsaState, HatState]:
        """Both states from one forward-kinematics pass."""
        pose = self.pose(q)
        return self._cpsa_of(pose), self._hat_of(pose)

    # ------------------------------------------------------------------ Jacobians
    def differential(self, q: np.ndarray | list[float], space: str = "both") -> ArmDifferential:
        """Pose and Jacobians (eq. 8) from one pinocchio pass.

        space: "both", "cpsa" or "hat". With "hat", J_cs is not computed (it is None): the
        wrist-centre Jacobian and the swivel row are the costly part, and a HAT-space
        controller does not need them.
        """
        q = self._as_q(q)
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        pose = self._pose_from_data(q)
        hand_jacobian = pin.getJointJacobian(model, data, 7, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        J_tr = np.zeros((7, 7))
        J_tr[0:3, 0:3] = hand_jacobian[3:6, 0:3]  # O_s' = angular velocity of the upper arm
        _, _, _, alpha_rate, turn_rate = self._triangle.at(float(q[3]))
        J_tr[3, 3] = alpha_rate  # θ_e' = (l · z_4) q_4' on a triangle ⟂ z_4
        if turn_rate != 0.0:  # a tilted triangle: l turns about r with q4
            J_tr[0:3, 3] = turn_rate * pose.r
        J_tr[4:7] = hand_jacobian[3:6]
        if space == "hat":
            return ArmDifferential(pose, None, J_tr)
        wrist_jacobian = pin.getFrameJacobian(
            model, data, self._wrist_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )
        J_cs = np.empty((7, 7))
        J_cs[0:3] = wrist_jacobian[0:3]
        if self._shoulder_moves:  # P_w' = W' − S'
            J_cs[0:3] -= pin.getFrameJacobian(
                model, data, self._shoulder_frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            )[0:3]
        J_cs[3:6] = J_tr[4:7]
        J_cs[6] = swivel_jacobian_row(pose.wrist - pose.shoulder, pose.l, J_cs[0:3], J_tr[0:3])
        return ArmDifferential(pose, J_cs, J_tr)

    def evaluator(self, space: str, jacobian: np.ndarray | None = None) -> SpaceEvaluator:
        """A fast evaluator of one space ("cpsa" or "hat") for control loops: flat state,
        state error and Jacobian into a preallocated buffer (`a2ml_tamp.arm.evaluator`)."""
        return SpaceEvaluator(self, space, jacobian)

    def jacobian_cpsa(self, q: np.ndarray | list[float]) -> np.ndarray:
        """J_cs (7×7, eq. 8): [P_w'; O_w'; θ_sw'] = J_cs Q'."""
        J_cs = self.differential(q, "both").J_cs
        assert J_cs is not None  # computed for space "both"
        return J_cs

    def jacobian_hat(self, q: np.ndarray | list[float]) -> np.ndarray:
        """J_tr (7×7, eq. 8): [O_s'; θ_e'; O_w'] = J_tr Q'."""
        return self.differential(q).J_tr

    # ------------------------------------------------------------------ space maps
    def cpsa_to_hat(self, state: CpsaState) -> HatState:
        """Eqs. 10–11 with this arm's l_u, l_f."""
        return cpsa_to_hat(state, self.l_u, self.l_f)

    def hat_to_cpsa(self, state: HatState) -> CpsaState:
        return hat_to_cpsa(state, self.l_u, self.l_f)

    # ------------------------------------------------------------------ inverse kinematics
    def _seed(self, q_seed: np.ndarray | list[float] | None) -> np.ndarray:
        return self.home if q_seed is None else self._as_q(q_seed)

    def _hat_problem(self, state: HatState) -> IkProblem:
        """(r, l, α, hand rotation) of a HAT state, as the IK kernel takes them."""
        hand = hand_rotation_of(
            tuple(state.f.tolist()), tuple(state.p.tolist()), self._hand_axes_rows
        )
        return _vec3(state.r), _vec3(state.l), float(state.alpha), hand

    def _cpsa_problem(self, state: CpsaState) -> IkProblem:
        """(r, l, α, hand rotation) of a CPSA state: eqs. 10–11, then the hand frame."""
        r, l_axis, alpha = triangle_of_cpsa(
            tuple(state.P_w.tolist()), state.theta_sw, self.l_u, self.l_f
        )
        frame = state.O_w.T.tolist()  # rows f, p, f×p
        hand = hand_rotation_of(tuple(frame[0]), tuple(frame[1]), self._hand_axes_rows)
        return r, l_axis, alpha, hand

    def _hat_candidates(
        self, state: HatState, seed: np.ndarray, within_limits_only: bool
    ) -> list[IkCandidate]:
        return self._ik.candidates(
            *self._hat_problem(state), seed, within_limits_only=within_limits_only
        )

    def _cpsa_candidates(
        self, state: CpsaState, seed: np.ndarray, within_limits_only: bool
    ) -> list[IkCandidate]:
        return self._ik.candidates(
            *self._cpsa_problem(state), seed, within_limits_only=within_limits_only
        )

    def _solve(
        self,
        problem_of: Callable[[_State], IkProblem],
        candidates_of: Callable[[_State, np.ndarray, bool], list[IkCandidate]],
        state: _State,
        q_seed: np.ndarray | list[float] | None,
    ) -> np.ndarray:
        seed = self._seed(q_seed)
        nearest = self._ik.nearest(*problem_of(state), seed)
        if nearest is not None:
            return nearest
        candidates = candidates_of(state, seed, False)
        if not candidates:
            alpha = float(problem_of(state)[2])
            low, high = self._triangle.alpha_range()
            if not low <= alpha <= high:
                raise UnreachableError(
                    f"out of reach: the elbow angle {alpha:.4f} rad is outside this arm's "
                    f"range [{low:.4f}, {high:.4f}] (its arm triangle is tilted "
                    f"{1000 * self.geometry.tilt:.2f} mm off the plane ⟂ the elbow axis)"
                )
            raise UnreachableError("no joint configuration realises this state")
        violations = self.limit_violations(candidates[0].q)
        text = ", ".join(
            f"{n} = {v:.4f} not in [{lo:.4f}, {hi:.4f}]" for n, v, lo, hi in violations
        )
        raise OutOfLimitsError(
            f"the state is reachable only outside the joint limits (nearest solution: {text})",
            violations,
        )

    def ik_hat_all(
        self, state: HatState, q_seed: np.ndarray | list[float] | None = None
    ) -> list[np.ndarray]:
        """Every IK solution of a HAT state within the joint limits, nearest the seed first."""
        return [c.q for c in self._hat_candidates(state, self._seed(q_seed), True)]

    def ik_branches(
        self, state: CpsaState | HatState, q_seed: np.ndarray | list[float] | None = None
    ) -> list[IkCandidate]:
        """Every solution within the limits with its branch (elbow sign, shoulder branch,
        wrist branch), nearest the seed first. Along a continuous motion away from
        singularities the branch stays the same, so a planner can follow one branch."""
        seed = self._seed(q_seed)
        if isinstance(state, CpsaState):
            return self._cpsa_candidates(state, seed, True)
        return self._hat_candidates(state, seed, True)

    def ik_nearest(
        self,
        state: CpsaState | HatState,
        q_seed: np.ndarray | list[float] | None = None,
        margin: float = 0.0,
        within: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> np.ndarray | None:
        """The solution nearest the seed that keeps `margin` [rad] from every limit, or None:
        the first of `ik_branches` inside the narrowed limits, found without solving every
        branch (the optimisers' inner loop). `within` (low, high) [rad], per joint inside
        the limits, narrows them instead of `margin`."""
        seed = self._seed(q_seed)
        if isinstance(state, CpsaState):
            return self._ik.nearest(*self._cpsa_problem(state), seed, margin, within)
        return self._ik.nearest(*self._hat_problem(state), seed, margin, within)

    def ik_arm_joints(
        self, state: CpsaState | HatState, q_seed: np.ndarray | list[float] | None = None
    ) -> list[np.ndarray]:
        """The shoulder and elbow joints (q1..q4, within the limits, nearest the seed first)
        that realise the arm triangle of a state — P_w and θ_sw of a CPSA state, or O_s and
        θ_e of a HAT state — whatever the wrist does (the state's O_w is ignored)."""
        seed = self._seed(q_seed)
        if isinstance(state, CpsaState):
            r, l_axis, alpha = triangle_of_cpsa(
                tuple(state.P_w.tolist()), state.theta_sw, self.l_u, self.l_f
            )
        else:
            r, l_axis, alpha = _vec3(state.r), _vec3(state.l), float(state.alpha)
        found = self._ik.arm_candidates(r, l_axis, alpha, seed, within_limits_only=True)
        solutions = [np.array(values) for values, *_ in found]
        solutions.sort(key=lambda q4: float(np.sum((q4 - seed[0:4]) ** 2)))
        return solutions

    @property
    def wrist_singular_q6(self) -> float | None:
        """[rad] q6 (mod π) at which axes 5 and 7 lie in line, the wrist singularity where its
        two IK branches meet (q5, q7 flip by π between them): 0 for Centauro, 0 and π for the
        Panda (π within its limits), ±π/2 for COMAN and the human arms (at or outside their
        limits); None for a wrist whose axes 5 and 7 are not both ⟂ axis 6."""
        return self._ik.wrist.singular_second

    def branch_of(self, q: np.ndarray | list[float]) -> tuple[int, int, int]:
        """The IK branch configuration q lies on."""
        q = self._as_q(q)
        for candidate in self.ik_branches(self.cpsa(q), q):
            if float(np.max(np.abs(candidate.q - q))) < 1e-6:
                return candidate.branch
        raise A2mlError("internal error: a configuration is not among its own IK solutions")

    def ik_hat(self, state: HatState, q_seed: np.ndarray | list[float] | None = None) -> np.ndarray:
        """The IK solution of a HAT state within the limits nearest `q_seed` (default: home).

        Raises UnreachableError when no configuration realises the state, OutOfLimitsError
        when every one lies outside the joint limits (naming the joints of the nearest one).
        """
        return self._solve(self._hat_problem, self._hat_candidates, state, q_seed)

    def ik_cpsa_all(
        self, state: CpsaState, q_seed: np.ndarray | list[float] | None = None
    ) -> list[np.ndarray]:
        """Every IK solution of a CPSA state within the limits, nearest the seed first."""
        return [c.q for c in self._cpsa_candidates(state, self._seed(q_seed), True)]

    def ik_cpsa(
        self, state: CpsaState, q_seed: np.ndarray | list[float] | None = None
    ) -> np.ndarray:
        """The IK solution of a CPSA state nearest `q_seed`: eqs. 10–11, then as `ik_hat`.

        Raises UnreachableError when the wrist is out of reach, OutOfLimitsError as `ik_hat`.
        """
        return self._solve(self._cpsa_problem, self._cpsa_candidates, state, q_seed)


def _build_models(
    descriptor: ArmDescriptor, warnings: list[str]
) -> tuple[pin.Model, pin.GeometryModel]:
    """The 7-joint pinocchio model and collision model, rooted at the descriptor's base frame
    (collision bodies: `collision_bodies`); notes for the user are appended to `warnings`."""
    full = _read_urdf(descriptor)
    ids = _arm_joint_ids(full, descriptor)
    geometry = build_collision_model(full, descriptor, warnings)
    locked, reference = _locked_joints(full, ids, descriptor, warnings)
    if locked:
        model, geometry = pin.buildReducedModel(full, geometry, locked, reference)
    else:
        model = full
    base_id = _base_frame_id(model, descriptor)
    _reroot(model, geometry, _planning_frame(descriptor, model.frames[base_id].placement))
    _check_limits(model, descriptor.source)
    return model, geometry


def _read_urdf(descriptor: ArmDescriptor) -> pin.Model:
    """The full pinocchio model of the descriptor's URDF."""
    try:
        return pin.buildModelFromXML(descriptor.urdf_text)
    except (RuntimeError, ValueError) as exc:
        raise RobotModelError(
            f"cannot read URDF {descriptor.urdf_path}: {exc}", Location(descriptor.source)
        ) from None


def _arm_joint_ids(full: pin.Model, descriptor: ArmDescriptor) -> list[int]:
    """The ids of the descriptor's 7 joints, checked: in the URDF, in chain order from the
    shoulder, revolute; and the locked joints URDF joints outside the 7."""
    where = Location(descriptor.source)
    for name in descriptor.joints:
        if not full.existJointName(name):
            raise RobotModelError(
                f"joint {name!r} is not in the URDF; its joints: {', '.join(full.names[1:])}",
                where,
            )
    ids = [full.getJointId(name) for name in descriptor.joints]
    for previous, current, name in zip(ids, ids[1:], descriptor.joints[1:], strict=False):
        ancestor = full.parents[current]
        while ancestor != 0 and ancestor != previous and ancestor not in ids:
            ancestor = full.parents[ancestor]
        if ancestor != previous:
            raise RobotModelError(
                f"joints must be listed in chain order from the shoulder; {name!r} does not "
                f"follow {full.names[previous]!r}",
                where,
            )
    for name in descriptor.locked_joints:
        if not full.existJointName(name) or name in descriptor.joints:
            raise RobotModelError(f"locked joint {name!r} is not a URDF joint outside the 7", where)
    for joint_id, name in zip(ids, descriptor.joints, strict=True):
        joint = full.joints[joint_id]
        if joint.nq != 1 or not joint.shortname().startswith("JointModelR"):
            raise NotAnthropomorphicError(
                f"joint {name!r} is {joint.shortname()}; an anthropomorphic arm needs 7 "
                "revolute joints with limits (continuous or prismatic joints are refused)",
                where,
            )
    return ids


def _locked_joints(
    full: pin.Model, ids: list[int], descriptor: ArmDescriptor, warnings: list[str]
) -> tuple[list[int], np.ndarray]:
    """Every joint outside the 7, and the configuration they are locked at (the descriptor's
    `locked_joints`, else neutral); a locked value outside its limits is a warning."""
    reference = pin.neutral(full)
    locked = []
    for joint_id in range(1, full.njoints):
        name = full.names[joint_id]
        if joint_id in ids:
            continue
        joint = full.joints[joint_id]
        if name in descriptor.locked_joints:
            reference[joint.idx_q] = descriptor.locked_joints[name]
        if joint.nq == 1:
            value = float(reference[joint.idx_q])
            lo = float(full.lowerPositionLimit[joint.idx_q])
            hi = float(full.upperPositionLimit[joint.idx_q])
            if value < lo or value > hi:
                warnings.append(
                    f"locked joint {name!r} = {value:.4g} is outside its limits "
                    f"[{lo:.4g}, {hi:.4g}]"
                )
        locked.append(joint_id)
    return locked, reference


def _base_frame_id(model: pin.Model, descriptor: ArmDescriptor) -> int:
    """The base frame's id, checked with the hand frame: both frames of the URDF, the base
    fixed to the mount."""
    where = Location(descriptor.source)
    if not model.existFrame(descriptor.base_frame):
        raise RobotModelError(
            f"base_frame {descriptor.base_frame!r} is not a frame of the URDF", where
        )
    if not model.existFrame(descriptor.hand_frame):
        raise RobotModelError(
            f"hand frame {descriptor.hand_frame!r} is not a frame of the URDF", where
        )
    base_id = model.getFrameId(descriptor.base_frame)
    if model.frames[base_id].parentJoint != 0:
        raise RobotModelError(
            f"base_frame {descriptor.base_frame!r} is moved by the arm's joints; it must be "
            "fixed to the mount",
            where,
        )
    return int(base_id)


def _check_limits(model: pin.Model, where: str) -> None:
    """Every joint of the reduced model has finite position limits and a velocity limit."""
    for joint_id, name in enumerate(model.names[1:], start=1):
        lo, hi = model.lowerPositionLimit[joint_id - 1], model.upperPositionLimit[joint_id - 1]
        velocity = model.velocityLimit[joint_id - 1]
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise RobotModelError(
                f"joint {name!r} has no valid position limits [{lo}, {hi}]", Location(where)
            )
        if not (np.isfinite(velocity) and velocity > 0):
            raise RobotModelError(f"joint {name!r} has no positive velocity limit", Location(where))


def _planning_frame(descriptor: ArmDescriptor, base: pin.SE3) -> pin.SE3:
    """The base frame, turned so that its z is the descriptor's `up` (smallest rotation);
    without `up`, a base frame whose z is more than 10° from the URDF root's z is refused."""
    if descriptor.up is not None:
        return base * pin.SE3(up_rotation(descriptor.up), np.zeros(3))
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, float(base.rotation[2, 2])))))
    if tilt > UP_TOLERANCE_DEG:
        up_in_base = base.rotation.T @ np.array([0.0, 0.0, 1.0])
        raise RobotModelError(
            f"base_frame {descriptor.base_frame!r} is {tilt:.1f}° from z-up (the URDF root's z "
            f"is {np.round(up_in_base, 4).tolist()} in it); give its up direction as `up:` in "
            f"the descriptor (more than {UP_TOLERANCE_DEG:g}° needs it)",
            Location(descriptor.source),
        )
    return base


def _reroot(model: pin.Model, geometry: pin.GeometryModel, base: pin.SE3) -> None:
    """Express everything in the base frame: premultiply what hangs on the universe by base⁻¹."""
    if np.allclose(base.homogeneous, np.eye(4)):
        return
    inverse = base.inverse()
    for joint_id in range(1, model.njoints):
        if model.parents[joint_id] == 0:
            model.jointPlacements[joint_id] = inverse * model.jointPlacements[joint_id]
    for index in range(len(model.frames)):
        frame = model.frames[index]
        if frame.parentJoint == 0:
            frame.placement = inverse * frame.placement
            model.frames[index] = frame
    for index in range(len(geometry.geometryObjects)):
        item = geometry.geometryObjects[index]
        if item.parentJoint == 0:
            item.placement = inverse * item.placement
            geometry.geometryObjects[index] = item
