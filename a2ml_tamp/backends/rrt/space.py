"""The sampling spaces of the RRT backend (sec. 5.3.2).

(a) Joint space, for a segment whose primitives are all goal-directed: the 7 joints within
    their limits; the goal, a complete state of the segment's space, becomes one joint goal
    per IK branch within the limits.
(b) The constrained space of a segment with a path-constrained primitive: its coordinates
    are the path's progress σ (the path part of the segment moves by σ·S along its
    features: σ = 0 at the start, 1 at the segment's path end, and the search may go beyond,
    as in fig. 7 (b), within `SIGMA_RANGE`) and the free goal-directed variables of the
    segment's space (P_w as a point, O_s as a rotation, θ_sw as an angle, θ_e in [0, π]);
    held ('void') variables keep their start values. A free wrist orientation O_w is
    sampled in its own chart, the wrist joints (q5, q6, q7): given the arm's other joints
    they realise exactly one O_w each, so the constraint still holds by construction, and
    the search never meets the wrist's singularity or roll limits as folds of an
    orientation chart (a quaternion path through them forces q5/q7 round by π).

A sample maps to joints through the arm's IK, so the path constraint holds by construction
at every state. Which of the IK solutions (up to 8) a state maps to is decided by
continuity: along a motion, each configuration is the IK solution nearest the previous one
(so a motion may pass a wrist or shoulder singularity, where branches meet, as a joint-space
motion does), and each state of the search tree keeps the configuration it was reached
with. A sample without IK within the limits is an invalid state.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation as _Rotation

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.rrt.ompl_adapter import Angle, Component, RealInterval, Rotation3
from a2ml_tamp.errors import A2mlError, UnreachableError
from a2ml_tamp.language import (
    Kind,
    Linear,
    Monotonic,
    Rotation,
    Segment,
    StateVariable,
    Void,
)
from a2ml_tamp.language.features import path_unit
from a2ml_tamp.motion.state_values import goal_value, moved_value, state_of, state_values

SIGMA_RANGE = (-0.5, 1.5)  # how far before / beyond its end the path's progress may go
_IDENTITY = np.eye(3)


def quaternion_matrix(xyzw: np.ndarray) -> np.ndarray:
    """The rotation matrix of a quaternion (x, y, z, w), normalised first."""
    x, y, z, w = (float(v) for v in xyzw)
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def slerp(a: np.ndarray, b: np.ndarray, fraction: float) -> list[float]:
    """Spherical interpolation of unit quaternions, the short way round."""
    ax, ay, az, aw = (float(v) for v in a)
    bx, by, bz, bw = (float(v) for v in b)
    dot = ax * bx + ay * by + az * bz + aw * bw
    if dot < 0.0:
        bx, by, bz, bw, dot = -bx, -by, -bz, -bw, -dot
    if dot > 0.9995:
        wa, wb = 1.0 - fraction, fraction
    else:
        theta = math.acos(min(1.0, dot))
        sine = math.sin(theta)
        wa, wb = math.sin((1.0 - fraction) * theta) / sine, math.sin(fraction * theta) / sine
    q = [wa * ax + wb * bx, wa * ay + wb * by, wa * az + wb * bz, wa * aw + wb * bw]
    n = math.sqrt(sum(c * c for c in q))
    return [c / n for c in q]


@dataclass(frozen=True)
class _PathPart:
    """One path-constrained variable that moves: value(σ) from its start value."""

    variable: StateVariable
    start: object
    size: float
    unit: np.ndarray | None  # the direction (linear) or axis (rotation)

    def value(self, sigma: float) -> object:
        return moved_value(self.variable, self.start, self.unit, sigma * self.size)


def segment_is_all_goal(segment: Segment) -> bool:
    """Pattern 2 of sec. 5.3: MS = MP^g +Pa MP⁻^g (no path-constrained primitive at all)."""
    return segment.all_goal


class ConstrainedSpace:
    """Coordinates (σ, free goal variables) of a segment and their map to joints."""

    def __init__(self, arm: Arm, segment: Segment, q_start: np.ndarray) -> None:
        if not segment.is_complete():
            raise A2mlError("the segment has unknown parameters: complete it first")
        self.arm = arm
        self.space = segment.space
        self.q_start = np.asarray(q_start, dtype=float)
        start = state_values(arm, self.q_start)
        self.start_values = start
        self.fixed: dict[StateVariable, object] = {}
        self.moving: list[_PathPart] = []
        self.free: list[StateVariable] = []
        self.goal_values: dict[StateVariable, object] = {}
        shoulder = np.asarray(start[StateVariable.O_S])
        for basic in segment.basics:
            variable = basic.variable
            if basic.kind is Kind.GOAL:
                self.free.append(variable)
                self.goal_values[variable] = goal_value(basic.goal)
                continue
            feature, size = basic.feature, float(basic.size)  # type: ignore[arg-type]
            if isinstance(feature, Void) or size == 0.0:
                self.fixed[variable] = start[variable]
                continue
            if not isinstance(feature, Linear | Rotation | Monotonic):
                raise A2mlError(f"no sampling space for a {feature!r} path")
            unit = path_unit(feature, shoulder)
            self.moving.append(_PathPart(variable, start[variable], size, unit))
        self.components: list[Component] = []
        if self.moving:
            self.components.append(RealInterval([SIGMA_RANGE[0]], [SIGMA_RANGE[1]]))
        self.wrist_chart = StateVariable.O_W in self.free
        reach = arm.l_u + arm.l_f
        for variable in self.free:
            if variable is StateVariable.P_W:
                self.components.append(RealInterval([-reach] * 3, [reach] * 3))
            elif variable is StateVariable.O_W:
                self.components.append(
                    RealInterval(arm.lower[4:7].tolist(), arm.upper[4:7].tolist())
                )
            elif variable is StateVariable.O_S:
                self.components.append(Rotation3())
            elif variable is StateVariable.THETA_SW:
                self.components.append(Angle())
            else:
                self.components.append(RealInterval([0.0], [math.pi]))

    # -- coordinates ↔ values ------------------------------------------------------------
    def values(self, x: np.ndarray) -> dict[StateVariable, object]:
        values = dict(self.fixed)
        offset = 0
        if self.moving:
            sigma = float(x[0])
            for part in self.moving:
                values[part.variable] = part.value(sigma)
            offset = 1
        for variable in self.free:
            if variable is StateVariable.P_W:
                values[variable] = np.asarray(x[offset : offset + 3])
                offset += 3
            elif variable is StateVariable.O_W:
                values[variable] = np.asarray(x[offset : offset + 3])  # the wrist joints
                offset += 3
            elif variable is StateVariable.O_S:
                values[variable] = quaternion_matrix(x[offset : offset + 4])
                offset += 4
            else:
                values[variable] = float(x[offset])
                offset += 1
        return values

    def coordinates(
        self, values: dict[StateVariable, object], sigma: float, q: np.ndarray
    ) -> np.ndarray:
        """Coordinates of `values` at progress σ; a free O_w is read as q's wrist joints."""
        parts: list[Sequence[float] | np.ndarray] = [[sigma]] if self.moving else []
        for variable in self.free:
            value = values[variable]
            if variable is StateVariable.P_W:
                parts.append(np.asarray(value, dtype=float))
            elif variable is StateVariable.O_W:
                parts.append(np.asarray(q[4:7], dtype=float))
            elif variable is StateVariable.O_S:
                parts.append(_Rotation.from_matrix(np.asarray(value)).as_quat())
            elif variable is StateVariable.THETA_SW:
                # into OMPL's SO(2) bounds [-π, π]: a goal outside them (Opt1 gives θ_sw 3.237)
                # is never accepted, and the search spent its whole budget waiting for one
                parts.append([math.remainder(float(value), 2.0 * math.pi)])  # type: ignore[arg-type]
            else:
                parts.append([float(value)])  # type: ignore[arg-type]
        return np.concatenate([np.asarray(p, dtype=float) for p in parts])

    @property
    def start(self) -> np.ndarray:
        return self.coordinates(self.start_values, 0.0, self.q_start)

    def goal(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(coordinates, configuration) of the segment's goal: σ = 1 and the goal values,
        the IK solution nearest the start configuration; None if it has none."""
        values = {**self.start_values, **self.goal_values_at_end()}
        try:
            state = state_of(self.space, values, trusted=False)
            candidates = self.arm.ik_branches(state, self.q_start)
        except (UnreachableError, A2mlError):
            return None
        if not candidates:
            return None
        q = candidates[0].q
        return self.coordinates(values, 1.0, q), q

    def goal_values_at_end(self) -> dict[StateVariable, object]:
        values = dict(self.goal_values)
        for part in self.moving:
            values[part.variable] = part.value(1.0)
        values.update(self.fixed)
        return values

    # -- coordinates → joints --------------------------------------------------------------
    def configuration(self, x: np.ndarray, seed: np.ndarray | None = None) -> np.ndarray | None:
        """The IK solution of coordinates x within the limits nearest `seed` (default: the
        start configuration), or None."""
        seed = self.q_start if seed is None else seed
        values = self.values(x)
        try:
            if not self.wrist_chart:
                candidates = self.arm.ik_branches(state_of(self.space, values), seed)
                return candidates[0].q if candidates else None
            wrist = np.asarray(values.pop(StateVariable.O_W))
            values[StateVariable.O_W] = _IDENTITY  # ignored: the wrist joints are given
            arm_joints = self.arm.ik_arm_joints(state_of(self.space, values), seed)
        except (UnreachableError, A2mlError):
            return None
        if not arm_joints:
            return None
        return np.concatenate([arm_joints[0], wrist])

    def key_points(self, q: np.ndarray) -> np.ndarray:
        """(4, 3) elbow and wrist centres, the hand frame's origin and a point 5 cm further
        along f: how far the arm moves between two configurations."""
        pose = self.arm.pose(q)
        return np.stack(
            [pose.elbow, pose.wrist, pose.hand_position, pose.hand_position + 0.05 * pose.O_w[:, 0]]
        )

    def interpolate(self, x1: np.ndarray, x2: np.ndarray, fraction: float) -> np.ndarray:
        """The point `fraction` of the way from x1 to x2 (real parts linear, angles the short
        way, rotations by slerp), as OMPL interpolates the same components."""
        out = np.empty_like(x1)
        offset = 0
        for component in self.components:
            size = component.size
            a, b = x1[offset : offset + size], x2[offset : offset + size]
            if isinstance(component, RealInterval):
                out[offset : offset + size] = a + fraction * (b - a)
            elif isinstance(component, Angle):
                out[offset] = a[0] + fraction * math.remainder(b[0] - a[0], 2.0 * math.pi)
            else:
                out[offset : offset + size] = slerp(a, b, fraction)
            offset += size
        return out
