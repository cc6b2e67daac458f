"""Opt1 and Opt2 (eqs. 5, 6, 13, 14): the goal values the decomposition must compute.

Opt1(G1, G2): with G1's variables at G1, find the values G3 of the rest of G1's space that
bring the lower-priority goal G2 (of the other space) closest (eqs. 5, 13):
    G3 = argmin_x ‖f_{G2}(G1, x) − G2‖.
Opt2(G, P): find the path size S and the goal values G3 of the rest of the path's space so
that the end of the constrained motion comes closest to the goal G of the other space
(eqs. 6, 14):
    (S, G3) = argmin_{S, x} ‖f_{G}(P, S, x) − G‖.
`nearest_completion` gives type V's G4: the rest of G1's space that changes the arm's
configuration least from a given one.

f maps a complete state of one space to the other through the arm: IK (within the joint
limits, nearest the start configuration) and forward kinematics, so the paper's hard
constraints are hard here too: a candidate whose IK leaves the limits or whose configuration
is closer than `safety_distance` to an obstacle (or itself) is infeasible, and is only ever
returned with `feasible = False`. The search is global-then-local: a seeded set of starts
(a grid for single angles, the current values, the target's own values of shared variables,
random rotations and positions), the best few refined with Nelder–Mead (scipy), and the
best of all polished by one more Nelder–Mead run on a small fresh simplex to tight
tolerances (so a goal that is reachable exactly comes out with ~0 residual, not a few mrad).

The error ‖·‖ adds, per variable: position error / 0.1 m, rotation angle [rad], angle
difference [rad] (wrapped for θ_sw) — so 1 cm counts like 0.1 rad (5.7°). Residuals are
also reported per variable in SI units.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from a2ml_tamp.arm import Arm, CpsaState, HatState
from a2ml_tamp.errors import A2mlError, UnreachableError
from a2ml_tamp.language import (
    BasicPrimitive,
    Primitive,
    Space,
    StateVariable,
    complete_variables,
)
from a2ml_tamp.language.features import path_unit
from a2ml_tamp.motion.state_values import (
    Values,
    goal_values,
    moved_value,
    residuals,
    state_of,
    state_values,
    variable_error,
)
from a2ml_tamp.rotations import rotvec_matrix

POSITION_SCALE = 0.1  # [m] that count like 1 rad in the error
LIMIT_MARGIN = 0.005  # [rad] a computed goal keeps this far inside every limit (`narrowed_limits`)
ROUND_OFF = 1e-9
"""[rad] How much closer to a limit than the motion's start a computed goal may come where
the start lies within `LIMIT_MARGIN` of it: the IK's round-off on a joint the motion does not
move (`narrowed_limits`)."""
INFEASIBLE = 1e3  # added to the error of an infeasible candidate

ClearanceFunction = Callable[[np.ndarray], float]


def scaled(variable: StateVariable, error: float) -> float:
    return error / POSITION_SCALE if variable is StateVariable.P_W else error


def narrowed_limits(arm: Arm, start: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) [rad] per joint a computed configuration must lie between: the limits
    narrowed by `LIMIT_MARGIN`, but never past the motion's `start` (None: no start). A
    joint the start already has within the margin may end as close to its limit as it
    starts (less `ROUND_OFF`), no closer: where the motion cannot move that joint (a
    retract's shoulder turning about the vertical leaves the Panda's panda_joint2 where it
    is), the margin alone would rule out every end, the start's own included, for a
    configuration the arm is in."""
    low = arm.lower + LIMIT_MARGIN
    high = arm.upper - LIMIT_MARGIN
    if start is None:
        return low, high
    start = np.asarray(start, dtype=float)
    low = np.minimum(low, np.maximum(arm.lower, start - ROUND_OFF))
    high = np.maximum(high, np.minimum(arm.upper, start + ROUND_OFF))
    return low, high


@dataclass
class ConfigurationSearch:
    """Complete space states → joint configurations within the limits, clear of obstacles."""

    arm: Arm
    clearance: ClearanceFunction | None
    safety_distance: float
    seed: np.ndarray
    evaluations: int = 0
    least_infeasibility: float = (
        math.inf
    )  # of the candidates so far: 2 reach, 1 limits, ≥0.5 clearance
    branch: tuple[int, int, int] | None = None
    """The IK branch (`Arm.branch_of`) every configuration must lie on; None: any."""
    start: np.ndarray | None = None
    """The configuration the motion starts from (`narrowed_limits`); None: the margin alone."""
    low: np.ndarray = field(init=False, repr=False)
    high: np.ndarray = field(init=False, repr=False)
    """The limits every configuration keeps within (`narrowed_limits`)."""

    def __post_init__(self) -> None:
        self.low, self.high = narrowed_limits(self.arm, self.start)

    @property
    def infeasibility_kind(self) -> str:
        """Why the best infeasible candidate failed: 'unreachable', 'limits' or 'collision'."""
        if self.least_infeasibility >= 2.0:
            return "unreachable"
        if self.least_infeasibility >= 1.0:
            return "limits"
        return "collision"

    def configuration(self, space: Space, values: Values) -> tuple[np.ndarray | None, float]:
        """(q, 0) for the first valid IK solution nearest the seed, or (None, how infeasible)."""
        q, infeasibility = self._configuration(space, values)
        if q is None:
            self.least_infeasibility = min(self.least_infeasibility, infeasibility)
        return q, infeasibility

    def _configuration(self, space: Space, values: Values) -> tuple[np.ndarray | None, float]:
        self.evaluations += 1
        elbow = values.get(StateVariable.THETA_E)
        if elbow is not None and not 0.0 < float(elbow) <= math.pi:  # type: ignore[arg-type]
            # outside θ_e's domain (the arm triangle's angle at the elbow): the IK would
            # read the reflected triangle, but the value could not be a segment's goal
            return None, 2.0
        try:
            state = state_of(space, values)
            # nearest the seed first (joint distance): the configuration a continuous motion
            # from the seed most plausibly ends in; found without solving every IK branch
            nearest = self._nearest(state)
        except (UnreachableError, A2mlError):
            return None, 2.0
        if nearest is None:
            return None, 1.0
        if self.clearance is None:
            return nearest, 0.0
        worst = self.clearance(nearest)
        if worst >= self.safety_distance:
            return nearest, 0.0
        # the nearest collides: the other solutions inside the limits, nearest first
        others = [
            c.q
            for c in self.arm.ik_branches(state, self.seed)
            if self._inside(c.q) and not np.array_equal(c.q, nearest)
        ]
        for q in others:
            gap = self.clearance(q)
            if gap >= self.safety_distance:
                return q, 0.0
            worst = max(worst, gap)
        return None, 0.5 + max(0.0, self.safety_distance - worst)

    def _inside(self, q: np.ndarray) -> bool:
        return bool(np.all(q >= self.low) and np.all(q <= self.high))

    def _nearest(self, state: CpsaState | HatState) -> np.ndarray | None:
        """The IK solution nearest the seed within `low`..`high` (on `branch`)."""
        if self.branch is None:
            return self.arm.ik_nearest(state, self.seed, within=(self.low, self.high))
        for candidate in self.arm.ik_branches(state, self.seed):
            if candidate.branch == self.branch and self._inside(candidate.q):
                return candidate.q
        return None


class _Parametrisation:
    """Free variables of one space as a flat vector: rotations as rotation vectors about a
    base rotation, positions and angles as themselves."""

    def __init__(self, variables: Sequence[StateVariable], base: Values) -> None:
        self.variables = tuple(variables)
        self.base = {v: base[v] for v in self.variables}
        self.sizes = [
            3 if v in (StateVariable.P_W, StateVariable.O_W, StateVariable.O_S) else 1
            for v in self.variables
        ]

    @property
    def size(self) -> int:
        return sum(self.sizes)

    def unpack(self, x: np.ndarray) -> Values:
        out: Values = {}
        offset = 0
        for variable, size in zip(self.variables, self.sizes, strict=True):
            part = x[offset : offset + size]
            if variable in (StateVariable.O_W, StateVariable.O_S):
                out[variable] = rotvec_matrix(part) @ self.base[variable]
            elif variable is StateVariable.P_W:
                out[variable] = np.asarray(self.base[variable]) + part
            else:
                out[variable] = float(self.base[variable]) + float(part[0])  # type: ignore[arg-type]
            offset += size
        return out

    def pack(self, values: Values) -> np.ndarray:
        parts = []
        for variable in self.variables:
            value, base = values[variable], self.base[variable]
            if variable in (StateVariable.O_W, StateVariable.O_S):
                parts.append(
                    Rotation.from_matrix(np.asarray(value) @ np.asarray(base).T).as_rotvec()
                )
            elif variable is StateVariable.P_W:
                parts.append(np.asarray(value) - np.asarray(base))
            else:
                parts.append(np.array([float(value) - float(base)]))  # type: ignore[arg-type]
        return np.concatenate(parts) if parts else np.zeros(0)


@dataclass(frozen=True)
class OptimisationResult:
    """What an optimiser found: the values of its free variables (and S for Opt2), the
    configuration they give, the residual error, and whether every hard constraint holds."""

    name: str
    values: Mapping[StateVariable, object]
    size: float | None
    q: np.ndarray | None
    error: float
    residuals: Mapping[str, float]
    feasible: bool
    evaluations: int
    notes: tuple[str, ...] = field(default=())

    def approached_only(self, tolerance: float) -> bool:
        """Whether the target was only approached (residual above `tolerance`)."""
        return self.error > tolerance


def _other_space(space: Space) -> Space:
    return Space.HAT if space is Space.CPSA else Space.CPSA


def _starts(
    parametrisation: _Parametrisation,
    hints: Sequence[Values],
    rng: np.random.Generator,
    count: int,
) -> list[np.ndarray]:
    """Start vectors: the hints, a grid for one angle, random perturbations for the rest."""
    starts = [parametrisation.pack(h) for h in hints]
    if parametrisation.size == 0:
        return [np.zeros(0)]
    if parametrisation.variables in ((StateVariable.THETA_SW,), (StateVariable.THETA_E,)):
        starts += [np.array([a]) for a in np.linspace(-math.pi, math.pi, count, endpoint=False)]
        return starts
    for _ in range(count):
        parts = []
        for variable, size in zip(parametrisation.variables, parametrisation.sizes, strict=True):
            if variable in (StateVariable.O_W, StateVariable.O_S):
                parts.append(Rotation.random(random_state=rng).as_rotvec() * rng.uniform(0.2, 1.0))
            elif variable is StateVariable.P_W:
                parts.append(rng.normal(0.0, 0.1, 3))
            else:
                parts.append(np.array([rng.uniform(-math.pi, math.pi)]))
            del size
        starts.append(np.concatenate(parts))
    return starts


def _search(
    objective: Callable[[np.ndarray], float],
    starts: list[np.ndarray],
    refine: int,
    max_evaluations: int,
) -> tuple[np.ndarray, float]:
    scored = sorted(((objective(x), i) for i, x in enumerate(starts)), key=lambda t: t[0])
    best_x, best_f = starts[scored[0][1]], scored[0][0]
    if starts[0].size == 0:
        return best_x, best_f
    for _, index in scored[:refine]:
        result = minimize(
            objective,
            starts[index],
            method="Nelder-Mead",
            options={"maxfev": max_evaluations, "xatol": 1e-4, "fatol": 1e-8},
        )
        if result.fun < best_f:
            best_x, best_f = np.asarray(result.x), float(result.fun)
    if best_f < INFEASIBLE:
        best_x, best_f = _polish(objective, best_x, best_f)
    return best_x, best_f


POLISH_STEP = 1e-3  # [m or rad] edge of the polishing simplex
POLISH_EVALUATIONS = 150


def _polish(
    objective: Callable[[np.ndarray], float], x: np.ndarray, value: float
) -> tuple[np.ndarray, float]:
    """Nelder–Mead restarted at the best point on a small fresh simplex, to tight tolerances:
    a run that stopped on a collapsed simplex (or its loose tolerances) leaves residuals of
    a few mrad that are not the problem's — a goal reachable exactly would be reported as
    only approached."""
    simplex = np.vstack([x, x + POLISH_STEP * np.eye(x.size)])
    result = minimize(
        objective,
        x,
        method="Nelder-Mead",
        options={
            "maxfev": POLISH_EVALUATIONS,
            "xatol": 1e-7,
            "fatol": 1e-12,
            "initial_simplex": simplex,
        },
    )
    if result.fun < value:
        return np.asarray(result.x), float(result.fun)
    return x, value


def _outcome(
    name: str,
    arm: Arm,
    free: Sequence[StateVariable],
    values: Values,
    size: float | None,
    q: np.ndarray | None,
    error: float,
    target: Values,
    search: ConfigurationSearch,
) -> OptimisationResult:
    """An optimiser's result from its best candidate: the free variables' values, the error
    and the residuals against `target` (feasible only with a configuration q)."""
    feasible = q is not None
    return OptimisationResult(
        name=name,
        values={v: values[v] for v in free},
        size=size,
        q=q,
        error=math.sqrt(error) if feasible else math.inf,
        residuals=residuals(target, state_values(arm, q)) if q is not None else {},
        feasible=feasible,
        evaluations=search.evaluations,
    )


def opt1(
    arm: Arm,
    primary: Primitive,
    primary_space: Space,
    secondary: Primitive,
    search: ConfigurationSearch,
    *,
    rng_seed: int = 0,
    starts: int = 24,
) -> OptimisationResult:
    """Eqs. 5 / 13: the rest of G1's space that best achieves G2, with G1 held."""
    g1 = goal_values(primary)
    g2 = goal_values(secondary)
    free = [v for v in complete_variables(primary_space) if v not in g1]
    current = state_values(arm, search.seed)
    parametrisation = _Parametrisation(free, current)
    other = _other_space(primary_space)
    del other

    def evaluate(x: np.ndarray) -> tuple[float, np.ndarray | None, Values]:
        values = {**g1, **parametrisation.unpack(x)}
        q, infeasibility = search.configuration(primary_space, values)
        if q is None:
            return INFEASIBLE * (1.0 + infeasibility), None, values
        achieved = state_values(arm, q)
        error = sum(
            scaled(v, variable_error(v, achieved[v], target)) ** 2 for v, target in g2.items()
        )
        return error, q, values

    rng = np.random.default_rng(rng_seed)
    hints = [current]
    x, _ = _search(lambda x: evaluate(x)[0], _starts(parametrisation, hints, rng, starts), 3, 400)
    error, q, values = evaluate(x)
    return _outcome("Opt1", arm, free, values, None, q, error, g2, search)


class PathEnd:
    """The values of a path primitive's variables after moving along their features by S
    from `initial` (what eq. 9's reference reaches at T), for many S: the axes and
    directions are resolved once (r, l of the initial O_s)."""

    def __init__(self, path: Primitive, initial: Values) -> None:
        self.parts: list[tuple[StateVariable, object, np.ndarray | None, bool]] = []
        shoulder = np.asarray(initial[StateVariable.O_S])
        for basic in path.basics:
            moves = not _is_void(basic)
            unit = path_unit(basic.feature, shoulder) if moves else None
            self.parts.append((basic.variable, initial[basic.variable], unit, moves))

    def values(self, size: float) -> Values:
        return {
            variable: moved_value(variable, start, unit, size) if moves else start
            for variable, start, unit, moves in self.parts
        }


def path_end_values(path: Primitive, size: float, initial: Values) -> Values:
    """The values of the path's variables after moving along their features by `size` (the
    same S for every non-void part; a void part stays), from `initial`."""
    return PathEnd(path, initial).values(size)


def _is_void(basic: BasicPrimitive) -> bool:
    from a2ml_tamp.language import Void

    return isinstance(basic.feature, Void)


def size_bounds(arm: Arm, path: Primitive, initial: Values) -> tuple[float, float]:
    """A range of S worth searching: along a line, the part inside the arm's reach; about an
    axis, a full turn either way; for an angle, the angle's range."""
    for basic in path.basics:
        if _is_void(basic):
            continue
        variable = basic.variable
        if variable is StateVariable.P_W:
            start = np.asarray(initial[variable])
            d = np.asarray(basic.feature.direction, dtype=float)  # type: ignore[union-attr]
            d = d / np.linalg.norm(d)
            reach = arm.l_u + arm.l_f
            # |start + s d| ≤ reach  ⇔  s² + 2 (start·d) s + |start|² − reach² ≤ 0
            b, c = float(start @ d), float(start @ start) - reach * reach
            disc = max(b * b - c, 0.0)
            return -b - math.sqrt(disc), -b + math.sqrt(disc)
        if variable is StateVariable.THETA_E:
            alpha = float(initial[variable])  # type: ignore[arg-type]
            return -alpha, math.pi - alpha
        return -math.pi, math.pi
    return 0.0, 0.0


def opt2(
    arm: Arm,
    target: Values,
    target_space: Space,
    path: Primitive,
    path_space: Space,
    search: ConfigurationSearch,
    *,
    rng_seed: int = 0,
    starts: int = 32,
    then_reachable: Values | None = None,
) -> OptimisationResult:
    """Eqs. 6 / 14: the size S of the path and the goal of the rest of its space that bring
    the end of the constrained motion closest to `target` (values of the other space).

    `then_reachable` (type VII): goal values G1 the next segment moves to while it holds the
    rest of their space where this path ends; an end from which that state is out of reach
    is infeasible (a hard constraint, like the joint limits)."""
    initial = state_values(arm, search.seed)
    free = [v for v in complete_variables(path_space) if v not in path.variables]
    hints_values: Values = dict(initial)
    for variable in free:  # a shared variable (O_w) starts at the target's own value
        if variable in target:
            hints_values[variable] = target[variable]
    parametrisation = _Parametrisation(free, initial)
    low, high = size_bounds(arm, path, initial)
    evaluate = _PathEndObjective(
        arm=arm,
        search=search,
        target=target,
        target_space=target_space,
        path_space=path_space,
        then_reachable=then_reachable,
        ends=PathEnd(path, initial),
        parametrisation=parametrisation,
        low=low,
        high=high,
    )
    rng = np.random.default_rng(rng_seed)
    free_starts = _starts(parametrisation, [initial, hints_values], rng, max(4, starts // 4))
    sizes = np.linspace(low, high, 9) if high > low else np.array([0.0])
    candidates = [np.concatenate([[s], f]) for s in sizes for f in free_starts]
    # 300 per refinement + the polish: the residuals of 400 without it, or smaller, at +5 % time
    x, _ = _search(lambda x: evaluate(x)[0], candidates, 2, 300)
    error, q, size, values = evaluate(x)
    return _outcome("Opt2", arm, free, values, size, q, error, target, search)


@dataclass(frozen=True)
class _PathEndObjective:
    """Opt2's objective (eq. 14) at x = [S, free values]: the scaled squared error of the
    path's end to the target, plus a penalty for S outside [low, high]; an end without a
    feasible configuration (or, type VII, from which G1 is out of reach) costs INFEASIBLE."""

    arm: Arm
    search: ConfigurationSearch
    target: Values
    target_space: Space
    path_space: Space
    then_reachable: Values | None
    ends: PathEnd
    parametrisation: _Parametrisation
    low: float
    high: float

    def unpack(self, x: np.ndarray) -> tuple[float, Values]:
        """S (clipped to its bounds) and the state values at the path's end."""
        low, high = self.low, self.high
        size = float(np.clip(x[0], low, high)) if high > low else 0.0
        values = {**self.ends.values(size), **self.parametrisation.unpack(x[1:])}
        return size, values

    def __call__(self, x: np.ndarray) -> tuple[float, np.ndarray | None, float, Values]:
        """(cost, the end's configuration or None, S, the end's values)."""
        low, high = self.low, self.high
        size, values = self.unpack(x)
        q, infeasibility = self.search.configuration(self.path_space, values)
        penalty = (
            0.0 if low <= x[0] <= high or high <= low else (abs(x[0] - np.clip(x[0], low, high)))
        )
        if q is None:
            return INFEASIBLE * (1.0 + infeasibility) + penalty, None, size, values
        achieved = state_values(self.arm, q)
        if self.then_reachable is not None:
            following = {v: achieved[v] for v in complete_variables(self.target_space)}
            following.update(self.then_reachable)
            q_next, later = self.search.configuration(self.target_space, following)
            if q_next is None:
                return INFEASIBLE * (0.5 + 0.5 * later) + penalty, None, size, values
        error = sum(
            scaled(v, variable_error(v, achieved[v], value)) ** 2
            for v, value in self.target.items()
        )
        return error + penalty, q, size, values


def nearest_completion(
    arm: Arm,
    goal: Values,
    space: Space,
    reference_q: np.ndarray,
    search: ConfigurationSearch,
) -> OptimisationResult:
    """Type V's G4: the rest of G1's space whose configuration (with G1) is nearest, in
    joint space, to `reference_q` (the end of MS1)."""
    free = [v for v in complete_variables(space) if v not in goal]
    current = state_values(arm, reference_q)
    parametrisation = _Parametrisation(free, current)

    def evaluate(x: np.ndarray) -> tuple[float, np.ndarray | None, Values]:
        values = {**goal, **parametrisation.unpack(x)}
        q, infeasibility = search.configuration(space, values)
        if q is None:
            return INFEASIBLE * (1.0 + infeasibility), None, values
        return float(np.sum((q - reference_q) ** 2)), q, values

    rng = np.random.default_rng(0)
    x, _ = _search(lambda x: evaluate(x)[0], _starts(parametrisation, [current], rng, 12), 2, 300)
    error, q, values = evaluate(x)
    return OptimisationResult(
        name="G4 (nearest configuration)",
        values={v: values[v] for v in free},
        size=None,
        q=q,
        error=math.sqrt(error) if q is not None else math.inf,
        residuals={},
        feasible=q is not None,
        evaluations=search.evaluations,
    )
