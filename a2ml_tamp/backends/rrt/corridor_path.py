"""The A²ML path through a sampled corridor: the wrist follows the found path, every other
goal-directed variable of the segment moves straight from its start to its end value in
step with the wrist's progress, so that eq. 9's one timing σ(t) gives each of them one bell.

A sampling planner's path reaches the goal, but its variables progress unevenly: the hand
turns early and waits, the swivel angle swings out and back. Timed by any one progress
variable, such a path has one bell for that variable only. Along the corridor the path
found (configurations q_c, at least `CORRIDOR_POINTS` of them), s ∈ [0, 1] is the wrist's
arc-length fraction (the joints' where the wrist stands still) and the path is built in
the segment's own space (CPSA or HAT), state by state:

- P_w, and every variable the segment does not send to a goal (path-constrained or held),
  take the corridor's value at s: the corridor's constraint holds, and the wrist, moving at
  a constant rate in s, keeps the detour around the bodies the search found;
- each other goal-directed variable is the eq. 9 interpolation of its start and end value
  (slerp for O_w and O_s, the short way round for θ_sw, linear for θ_e), plus `blend` times
  the corridor's own deviation from it (0: straight; a larger share stays closer to the
  corridor when the straight one collides).

Each state maps to joints by the arm's analytic IK, the solution nearest the previous one
(the corridor's IK branch; a step of more than `MAX_JOINT_STEP` after `REFINEMENTS` halvings
is a branch jump, and no path); the cubic spline q(s) through them must end at the
corridor's end and pass the planner's own state check no coarser than `resolution` of point
motion (`path_timing.failing_pieces`), and each goal variable's speed under the bell must
have one peak by the likeness rule (`path_timing.wrist_peaks` on the variable's path length
along s), at the knots (first, the cheap test) and again on the spline between them
(`BETWEEN_KNOTS` points per interval, last, once every other check passed): the straight
variables have by construction, and P_w moves at a constant rate; what is checked is that
the IK realised them smoothly, and that the spline through the knots did.

Where the walk finds no IK within the limits (a joint starts at its limit and the straight
state leaves it), jumps between branches or ends in another one, the same states can be
tracked by differential IK instead (`tracked_path`, with `tracked`): seeded continuously and
bounded by the joint limits, the goal variables deviate from straight where a limit binds,
and the same checks (one peak each, the end, the state check) decide.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, RotationSpline

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.rrt.tracked_path import (
    TRACK_VARIANT,
    column_length,
    path_length,
    tracked_knots,
)
from a2ml_tamp.errors import A2mlError, UnreachableError
from a2ml_tamp.language import Space, StateVariable
from a2ml_tamp.motion.path_timing import MIN_WRIST_TRAVEL, failing_pieces, wrist_peaks
from a2ml_tamp.motion.state_values import state_of, state_values
from a2ml_tamp.trajectory import JointTrajectory

CORRIDOR_POINTS = 200
"""Configurations of the found path its corridor is read at (FK at each)."""
PATH_POINTS = 64
"""States of the A²ML path (the knots of its spline in s), before refinement. (200 until
the peaks were also counted on the spline between its knots, `BETWEEN_KNOTS`: the IK walk
was the largest part of the smoothing. The shipped flagship corridors move their fastest
joint 1.9-3.5 rad, 0.03-0.06 rad per knot at 64, under `MAX_JOINT_STEP`; where a step
is more, the walk refines it.)"""
BETWEEN_KNOTS = 4
"""The spline q(s) of a path that passes every other check is evaluated this many times
per knot interval (its knots among them), and each goal variable's peaks counted there
again: a second peak between two knots (a swivel angle swinging out and back within one
interval) refuses it as one at the knots does."""
MAX_JOINT_STEP = 0.08
"""[rad] the largest joint change between two knots; more after `REFINEMENTS` halvings of
the step in s is a jump between IK branches."""
REFINEMENTS = 5
END_TOLERANCE = 1e-4
"""[rad] how close the path's last configuration must come to the corridor's."""

Values = dict[StateVariable, object]
_ROTATIONS = (StateVariable.O_W, StateVariable.O_S)


@dataclass(frozen=True)
class CorridorPath:
    """The A²ML path q(s) (a cubic spline, s ∈ [0, 1] the eq. 9 progress), how it was
    built (`corridor_path`'s options), and the speed peaks under the bell of each goal
    variable (at most one: a path with more is refused)."""

    spline: CubicSpline
    blend: float
    wrist_joints: bool
    own_rate: bool
    peaks: dict[str, int]
    tracked: bool = False

    @property
    def unimodal(self) -> bool:
        return all(p <= 1 for p in self.peaks.values())


class Corridor:
    """The found path's states as functions of the wrist's arc-length fraction s (from
    configurations of it, in order; FK at each); `knots`, the states its A²ML path is
    built at before refinement (a part of a corridor, `via_path`, fewer: as dense in s as
    the whole's); `values`, the states of the configurations if known already (a part's,
    from the whole corridor's `values`)."""

    def __init__(
        self,
        arm: Arm,
        q: np.ndarray,
        knots: int = PATH_POINTS,
        values: Sequence[Values] | None = None,
    ) -> None:
        self.knots = knots
        self.wrist_singular_q6 = arm.wrist_singular_q6  # where its wrist's branches meet
        q = np.asarray(q, dtype=float)
        if values is None or len(values) != len(q):
            values = [state_values(arm, qi) for qi in q]
        wrist = np.array([v[StateVariable.P_W] for v in values])
        steps = np.linalg.norm(np.diff(wrist, axis=0), axis=1)
        if float(np.sum(steps)) < MIN_WRIST_TRAVEL:
            steps = np.linalg.norm(np.diff(q, axis=0), axis=1)
        s = np.concatenate([[0.0], np.cumsum(steps)])
        keep = np.concatenate([[True], np.diff(s) > 1e-12 * s[-1]])
        if int(np.sum(keep)) < 2:
            raise A2mlError("Corridor: the configurations do not move (fewer than two apart)")
        if not keep[-1]:  # the path's own last configuration, not one just before it
            keep[int(np.flatnonzero(keep)[-1])], keep[-1] = False, True
            if int(np.sum(keep)) < 2:
                raise A2mlError("Corridor: the configurations do not move (fewer than two apart)")
        self.s = s[keep] / s[-1]
        self.q = q[keep]  # its first and last the found path's own, bit for bit
        kept = [v for v, k in zip(values, keep, strict=True) if k]
        self.values = kept  # the states of `q`
        self.start, self.end = kept[0], kept[-1]
        # smooth in s (C² splines: a kink of the read-off corridor would be a kink of q(s))
        self._points = CubicSpline(self.s, [v[StateVariable.P_W] for v in kept], axis=0)
        # built when first asked for (a try that moves a variable straight needs none)
        self._rotations: dict[StateVariable, RotationSpline] = {}
        self._own: dict[StateVariable, np.ndarray] = {}  # a rotation's own arc-length fraction
        self._turns: dict[StateVariable, np.ndarray] = {}  # a rotation's start to end
        self._angles: dict[StateVariable, CubicSpline] = {}  # θ_sw (unwrapped) and θ_e

    def _rotation(self, variable: StateVariable) -> RotationSpline:
        """The corridor's rotation spline of O_w or O_s in s."""
        if variable not in self._rotations:
            rotations = Rotation.from_matrix([v[variable] for v in self.values])
            self._rotations[variable] = RotationSpline(self.s, rotations)
        return self._rotations[variable]

    def value(self, variable: StateVariable, s: np.ndarray) -> np.ndarray:
        """The corridor's values of `variable` at the progresses s (n,): (n, 3) points,
        (n, 3, 3) rotations or (n,) angles."""
        if variable is StateVariable.P_W:
            return np.asarray(self._points(s))
        if variable in _ROTATIONS:
            return self._rotation(variable)(s).as_matrix()
        return np.asarray(self._angle(variable)(s))

    def _angle(self, variable: StateVariable) -> CubicSpline:
        """The corridor's spline of θ_sw (unwrapped) or θ_e in s."""
        if variable not in self._angles:
            angles = [float(v[variable]) for v in self.values]  # type: ignore[arg-type]
            if variable is StateVariable.THETA_SW:
                angles = np.unwrap(angles).tolist()
            self._angles[variable] = CubicSpline(self.s, angles)
        return self._angles[variable]

    def at_own_rate(self, variable: StateVariable, s: np.ndarray) -> np.ndarray:
        """The corridor's own values of a rotation where it has turned the fractions s of
        its whole turn: the corridor's orientation path at a constant rate in s."""
        if variable not in self._own:
            turned = path_length(variable, self.values)
            self._own[variable] = turned / turned[-1] if turned[-1] > 1e-3 else self.s
        return self.value(variable, np.interp(s, self._own[variable], self.s))

    def straight(self, variable: StateVariable, s: np.ndarray) -> np.ndarray:
        """eq. 9's interpolation of `variable` from the corridor's start to its end value
        (rotations by slerp: a constant angular velocity; θ_sw the short way round)."""
        a, b = self.start[variable], self.end[variable]
        if variable in _ROTATIONS:
            if variable not in self._turns:  # the start-to-end rotation vector, once
                turn = Rotation.from_matrix(np.asarray(b) @ np.asarray(a).T).as_rotvec()
                self._turns[variable] = turn
            turn = self._turns[variable]
            return Rotation.from_rotvec(np.outer(s, turn)).as_matrix() @ np.asarray(a)
        change = float(b) - float(a)  # type: ignore[arg-type]
        if variable is StateVariable.THETA_SW:
            change = math.remainder(change, 2.0 * math.pi)
        return float(a) + s * change  # type: ignore[arg-type]

    def blended(self, variable: StateVariable, s: np.ndarray, blend: float) -> np.ndarray:
        """The straight values plus `blend` of the corridor's deviation from them."""
        straight = self.straight(variable, s)
        if blend == 0.0:
            return straight
        own = self.value(variable, s)
        if variable in _ROTATIONS:
            deviation = Rotation.from_matrix(np.einsum("nji,njk->nik", straight, own))
            turn = Rotation.from_rotvec(blend * deviation.as_rotvec()).as_matrix()
            return np.einsum("nij,njk->nik", straight, turn)
        difference = own - straight
        if variable is StateVariable.THETA_SW:
            difference = np.remainder(difference + math.pi, 2.0 * math.pi) - math.pi
        return straight + blend * difference


_CPSA = {StateVariable.P_W, StateVariable.O_W, StateVariable.THETA_SW}


def goal_peaks(
    arm: Arm, q: np.ndarray, s: np.ndarray, variables: Sequence[StateVariable]
) -> dict[str, int]:
    """The speed peaks under eq. 9's bell along s of each of `variables` (configurations q
    at s; the likeness rule's prominence), a held variable (below 1 mrad or 1 mm of travel)
    none."""
    if set(variables) <= _CPSA:  # one pass along the configurations
        P_w, O_w, theta_sw = arm.cpsa_along(q)
        columns = {StateVariable.P_W: P_w, StateVariable.O_W: O_w, StateVariable.THETA_SW: theta_sw}
    else:
        values = [state_values(arm, qi) for qi in q]
        columns = {v: np.asarray([x[v] for x in values], dtype=float) for v in variables}
    out = {}
    for variable in variables:
        length = column_length(variable, columns[variable])
        out[variable.symbol] = 0 if length[-1] < 1e-3 else wrist_peaks(s, length)
    return out


def bell_goal_peaks(
    arm: Arm, trajectory: JointTrajectory, variables: Sequence[StateVariable]
) -> dict[str, int]:
    """`goal_peaks` of a trajectory timed by eq. 9's bell over its whole duration (the
    spline's `bell_timed` result): its samples at their progress σ(t / T), so that the
    spline's bell is judged by the very rule an A²ML path must pass."""
    t = np.asarray(trajectory.t, dtype=float)
    tau = (t - t[0]) / (t[-1] - t[0])
    sigma = np.clip(tau - np.sin(2.0 * math.pi * tau) / (2.0 * math.pi), 0.0, 1.0)
    return goal_peaks(arm, np.asarray(trajectory.q), sigma, variables)


def acting_options(
    space: Space,
    goal_variables: Sequence[StateVariable],
    blend: float,
    wrist_joints: bool,
    own_rate: bool,
) -> tuple[float, bool, bool]:
    """`corridor_path`'s (blend, wrist_joints, own_rate) as they act on a segment: own_rate
    only with a goal O_w or O_s, wrist_joints only with a goal O_w and not own_rate, blend
    only with a goal variable besides P_w. Two tries with the same acting options build the
    same path."""
    straight = [v for v in goal_variables if v is not StateVariable.P_W and v in space.variables]
    own_rate = own_rate and any(v in straight for v in (StateVariable.O_W, StateVariable.O_S))
    wrist_joints = wrist_joints and not own_rate and StateVariable.O_W in straight
    return (blend if straight else 0.0), wrist_joints, own_rate


class _PathBuilder:
    """The states of the A²ML path on its grid in s and their joints, knot by knot
    (`corridor_path` with its acting options)."""

    def __init__(
        self,
        arm: Arm,
        space: Space,
        straight: Sequence[StateVariable],
        corridor: Corridor,
        blend: float,
        wrist_joints: bool,
        own_rate: bool,
    ) -> None:
        self.arm, self.space, self.straight, self.corridor = arm, space, straight, corridor
        self.blend, self.wrist_joints, self.own_rate = blend, wrist_joints, own_rate
        self.first, self.last = corridor.q[0, 4:7], corridor.q[-1, 4:7]
        self.grid = np.linspace(0.0, 1.0, corridor.knots)
        self.on_grid = dict(zip(self.grid.tolist(), self.targets(self.grid), strict=True))
        self.knots: list[float] = [0.0]
        self.points: list[np.ndarray] = [corridor.q[0]]

    def targets(self, s: np.ndarray) -> list[Values]:
        """The path's states at the progresses s: the corridor's values, a goal rotation at
        its own rate, or the straight values with `blend` of the corridor's deviation."""
        path = self.corridor
        columns = {}
        for variable in self.space.variables:
            if variable not in self.straight:
                columns[variable] = path.value(variable, s)
            elif self.own_rate and variable in (StateVariable.O_W, StateVariable.O_S):
                columns[variable] = path.at_own_rate(variable, s)
            else:
                columns[variable] = path.blended(variable, s, self.blend)
        return [{v: column[j] for v, column in columns.items()} for j in range(len(s))]

    def configuration(self, s: float, seed: np.ndarray) -> np.ndarray | None:
        """The joints of the state at s nearest `seed` (with `wrist_joints`, the arm's other
        joints for the wrist joints moved straight), or None without IK."""
        values = self.on_grid.get(s)
        if values is None:
            values = self.targets(np.array([s]))[0]
        values = dict(values)
        try:
            if not self.wrist_joints:
                return self.arm.ik_nearest(state_of(self.space, values), seed)
            values[StateVariable.O_W] = np.eye(3)  # ignored: the wrist joints are given
            arm_joints = self.arm.ik_arm_joints(state_of(self.space, values), seed)
        except (UnreachableError, A2mlError):
            return None
        if not arm_joints:
            return None
        first, last, path = self.first, self.last, self.corridor
        wrist = first + s * (last - first)
        if self.blend > 0.0:
            own = np.array([np.interp(s, path.s, path.q[:, k]) for k in range(4, 7)])
            wrist = wrist + self.blend * (own - wrist)
        return np.concatenate([arm_joints[0], wrist])

    def reach(self, s_a: float, s_b: float, depth: int) -> str | None:
        """The knot at s_b (halving the step up to `REFINEMENTS` times while the joints
        jump more than `MAX_JOINT_STEP`), or why there is none."""
        points = self.points
        q = self.configuration(s_b, points[-1])
        if q is not None and float(np.max(np.abs(q - points[-1]))) <= MAX_JOINT_STEP:
            self.knots.append(s_b)
            points.append(q)
            return None
        if depth >= REFINEMENTS:
            if q is None:
                return f"no IK within the limits at s = {s_b:.3f}"
            return f"the IK branch jumps at s = {s_b:.3f}"
        if depth == 0:  # the states of every refinement of this step, in one evaluation
            inner = _midpoints(s_a, s_b, 0)
            self.on_grid.update(zip(inner, self.targets(np.array(inner)), strict=True))
        middle = 0.5 * (s_a + s_b)
        return self.reach(s_a, middle, depth + 1) or self.reach(middle, s_b, depth + 1)

    def walk(self, deadline: float | None) -> str | None:
        """Every knot of the grid in s, or why not (past `deadline`, no IK, a jump)."""
        for s_a, s_b in itertools.pairwise(self.grid):
            if deadline is not None and time.perf_counter() > deadline:
                return f"the time budget ran out at s = {s_a:.3f}"
            failure = self.reach(float(s_a), float(s_b), 0)
            if failure is not None:
                return failure
        return None


def _midpoints(s_a: float, s_b: float, depth: int) -> list[float]:
    """The progresses `_PathBuilder.reach` may refine the step s_a → s_b at, from `depth`
    on (its halvings, the same floats)."""
    if depth >= REFINEMENTS:
        return []
    middle = 0.5 * (s_a + s_b)
    return [middle, *_midpoints(s_a, middle, depth + 1), *_midpoints(middle, s_b, depth + 1)]


def _walked(
    builder: _PathBuilder, variables: Sequence[StateVariable], deadline: float | None
) -> tuple[np.ndarray, np.ndarray, dict[str, int]] | str:
    """The knots (s, q) of the A²ML path by the analytic IK walk (`_PathBuilder.walk`) and
    its goal peaks (`goal_peaks` of `variables`), or why there are none."""
    corridor = builder.corridor
    failure = builder.walk(deadline)
    if failure is not None:
        return failure
    points = builder.points
    miss = float(np.max(np.abs(points[-1] - corridor.q[-1])))
    if miss > END_TOLERANCE:  # another configuration of the end state
        return f"it ends {miss:.3g} rad from the corridor's end configuration"
    points[0], points[-1] = corridor.q[0], corridor.q[-1]
    s, q = np.asarray(builder.knots), np.asarray(points)
    return s, q, goal_peaks(builder.arm, q, s, variables)


def _tracked(
    builder: _PathBuilder,
    variables: Sequence[StateVariable],
    deadline: float | None,
    state_is_valid: Callable[[np.ndarray], bool],
) -> tuple[np.ndarray, np.ndarray, dict[str, int]] | str:
    """The knots (s, q) of the A²ML path by differential IK (`tracked_path.tracked_knots`
    on the grid in s: the joint limits bound it, the goal variables deviate from straight
    where one binds, the joints are pulled towards the corridor's; a knot that fails
    `state_is_valid` ends it) and its goal peaks, or why there are none."""
    corridor, grid = builder.corridor, builder.grid
    postures = np.column_stack([np.interp(grid, corridor.s, corridor.q[:, k]) for k in range(7)])
    postures[0], postures[-1] = corridor.q[0], corridor.q[-1]
    targets = [builder.on_grid[s] for s in grid.tolist()]
    tracked = tracked_knots(
        builder.arm,
        builder.space,
        builder.straight,
        targets,
        postures,
        TRACK_VARIANT,
        deadline,
        state_is_valid,
    )
    if isinstance(tracked, str):
        return tracked
    return grid, tracked, goal_peaks(builder.arm, tracked, grid, variables)


def corridor_path(
    arm: Arm,
    space: Space,
    goal_variables: Sequence[StateVariable],
    corridor: Corridor,
    state_is_valid: Callable[[np.ndarray], bool],
    radii: np.ndarray,
    resolution: float,
    blend: float = 0.0,
    wrist_joints: bool = False,
    own_rate: bool = False,
    refuse: Callable[[CubicSpline], str | None] | None = None,
    deadline: float | None = None,
    tracked: bool = False,
) -> CorridorPath | str:
    """The A²ML path through `corridor` (module docstring) keeping `blend` of its goal
    variables' deviation, or why there is none: a state has no IK within the limits, the IK
    branch jumps, the path misses the corridor's end, a goal variable has more than one
    peak, or a piece fails `state_is_valid`. With `wrist_joints`, a goal O_w moves straight in
    the wrist joints (q5, q6, q7, from the corridor's first to its last) instead of by slerp,
    and the arm's other joints realise the rest of the state (`Arm.ik_arm_joints`): within
    the wrist's limits by construction, where a slerp may leave them. With `own_rate`, a goal
    O_w or O_s keeps the corridor's own orientation path, at a constant rate in s (one bell,
    closer to the found path than a slerp). `refuse`, a cheaper test of the spline q(s) run
    before the state check (a bound on its duration), gives a reason to refuse it or None.
    Past `deadline` (time.perf_counter()), looked at every step of the grid in s, there is
    no path: the time is the segment's. With `tracked`, the states' joints come from
    differential IK (`_tracked`: within the joint limits and on the corridor's IK branch
    where the analytic walk has no IK or jumps), the goal variables straight where the
    limits let them."""
    if not 0.0 <= blend < 1.0:
        raise A2mlError(f"corridor_path: blend must be in [0, 1), got {blend!r}")
    straight = [v for v in goal_variables if v is not StateVariable.P_W and v in space.variables]
    blend, wrist_joints, own_rate = acting_options(
        space, goal_variables, blend, wrist_joints, own_rate
    )
    builder = _PathBuilder(arm, space, straight, corridor, blend, wrist_joints, own_rate)
    if tracked:
        knots = _tracked(builder, goal_variables, deadline, state_is_valid)
    else:
        knots = _walked(builder, goal_variables, deadline)
    if isinstance(knots, str):
        return knots
    s, q, peaks = knots
    spline = CubicSpline(s, q, axis=0)
    if any(p > 1 for p in peaks.values()):
        return f"peaks {peaks}"
    refusal = None if refuse is None else refuse(spline)
    if refusal is not None:
        return refusal
    failing = failing_pieces(spline, s, state_is_valid, radii, resolution, first_only=True)
    if failing:
        return f"it fails the state check near s = {s[failing[0]]:.3f}"
    dense = between_knots(s)
    peaks = goal_peaks(arm, spline(dense), dense, goal_variables)
    if any(p > 1 for p in peaks.values()):
        return f"peaks between the knots {peaks}"
    return CorridorPath(spline, blend, wrist_joints, own_rate, peaks, tracked)


def between_knots(s: np.ndarray) -> np.ndarray:
    """The progresses s with `BETWEEN_KNOTS` − 1 more, evenly, in each interval."""
    s = np.asarray(s, dtype=float)
    fractions = np.arange(BETWEEN_KNOTS) / BETWEEN_KNOTS
    inner = s[:-1, None] + np.diff(s)[:, None] * fractions
    return np.concatenate([inner.ravel(), s[-1:]])
