"""The one module that imports OMPL: sampling-based planning over a flat parameter vector.

Callers describe a space as components — bounded real intervals, SO(2) angles, SO(3)
rotations (as unit quaternions x, y, z, w) — and give plain-Python callbacks on flat
numpy vectors: state validity and motion validity. The adapter owns every OMPL object
(OMPL 2.0's nanobind bindings differ from older examples: states come from
`space.allocState()`, compound sub-states are indexed, some introspection calls are
missing), runs the planner within a time budget, simplifies the path by whole rounds of
OMPL's simplifier (units of work, not of time: the same path on any machine) with the same
motion check (so shortcuts keep whatever the callbacks enforce), and returns data.

Failure is a result: `SamplingResult.status` says whether a path was found, and the
counters say how hard the planner tried.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from a2ml_tamp.errors import UnknownNameError

# OMPL reports through its own log; failures come back as results here, so keep it quiet
ou.setLogLevel(ou.LogLevel.LOG_NONE)

PLANNERS: dict[str, Callable[[ob.SpaceInformation], ob.Planner]] = {
    "rrtconnect": og.RRTConnect,
    "rrt": og.RRT,
    "rrtstar": og.RRTstar,
    "informedrrtstar": og.InformedRRTstar,
    "prm": og.PRM,
}
ASYMPTOTICALLY_OPTIMAL = frozenset({"rrtstar", "informedrrtstar"})
OMPL_RESOLUTION = 0.01
"""OMPL's default state-validity checking resolution: a fraction of the space's extent."""


@dataclass(frozen=True)
class RealInterval:
    """`dims` real coordinates, each in [low, high]."""

    low: Sequence[float]
    high: Sequence[float]

    @property
    def size(self) -> int:
        return len(self.low)


@dataclass(frozen=True)
class Angle:
    """One SO(2) angle in (−π, π]."""

    size: int = 1


@dataclass(frozen=True)
class Rotation3:
    """One SO(3) rotation, as a unit quaternion (x, y, z, w)."""

    size: int = 4


Component = RealInterval | Angle | Rotation3


@dataclass
class SamplingProblem:
    """What to plan: the space, the start, one or more goals, and the two checks.

    `is_valid(x)` and `motion_is_valid(x1, x2)` take flat vectors laid out as the
    components in order. The motion check must validate the whole motion (OMPL's own
    discrete check steps a fraction of the space's extent, which misses thin obstacles).
    `motion_is_valid=None` leaves OMPL's default in place — `is_valid` at every
    `OMPL_RESOLUTION` of the space's extent along the motion — for comparisons with plain
    OMPL only (benchmarks/rrt_segment.py).
    """

    components: Sequence[Component]
    start: np.ndarray
    goals: Sequence[np.ndarray]
    is_valid: Callable[[np.ndarray], bool]
    motion_is_valid: Callable[[np.ndarray, np.ndarray], bool] | None
    weights: Sequence[float] | None = None  # distance weight of each component
    planner_range: float | None = None  # RRT step length in the space's metric
    before_simplifying: Callable[[], None] | None = None
    """If given, the found path is simplified twice: first with the search's checks (the
    result's `tight_path`), then — after this call, which makes the checks stricter (a
    clearance margin) — a copy of the search's path again (the result's `path`)."""


@dataclass
class SamplingResult:
    """What the planner did. `path` is the simplified list of states (start first)."""

    status: str  # "exact" | "approximate" | "not_found" | "invalid_start" | "invalid_goal"
    path: list[np.ndarray] = field(default_factory=list)
    planning_time: float = 0.0
    simplification_time: float = 0.0
    states_checked: int = 0
    invalid_states: int = 0
    motions_checked: int = 0
    invalid_motions: int = 0
    planner: str = "rrtconnect"
    tight_path: list[np.ndarray] | None = None
    """The path simplified with the search's own checks, when `before_simplifying` made
    them stricter for `path`."""

    @property
    def found(self) -> bool:
        return self.status == "exact"


def planner_names() -> list[str]:
    return sorted(PLANNERS)


class _Counters:
    def __init__(self) -> None:
        self.states = 0
        self.invalid_states = 0
        self.motions = 0
        self.invalid_motions = 0


def _build_space(components: Sequence[Component], weights: Sequence[float] | None) -> ob.StateSpace:
    spaces = []
    for component in components:
        if isinstance(component, RealInterval):
            space = ob.RealVectorStateSpace(component.size)
            bounds = ob.RealVectorBounds(component.size)
            for i, (low, high) in enumerate(zip(component.low, component.high, strict=True)):
                bounds.setLow(i, float(low))
                bounds.setHigh(i, float(high))
            space.setBounds(bounds)
        elif isinstance(component, Angle):
            space = ob.SO2StateSpace()
        else:
            space = ob.SO3StateSpace()
        spaces.append(space)
    compound = ob.CompoundStateSpace()
    for index, space in enumerate(spaces):
        compound.addSubspace(space, 1.0 if weights is None else float(weights[index]))
    return compound


class _Codec:
    """Flat numpy vector ↔ OMPL compound state."""

    def __init__(self, components: Sequence[Component]) -> None:
        self.components = tuple(components)
        self.size = sum(c.size for c in self.components)

    def read(self, state: ob.State) -> np.ndarray:
        out = np.empty(self.size)
        offset = 0
        for index, component in enumerate(self.components):
            sub = state[index]
            if isinstance(component, RealInterval):
                for i in range(component.size):
                    out[offset + i] = sub[i]
            elif isinstance(component, Angle):
                out[offset] = sub.value
            else:
                out[offset : offset + 4] = (sub.x, sub.y, sub.z, sub.w)
            offset += component.size
        return out

    def write(self, vector: np.ndarray, state: ob.State) -> None:
        offset = 0
        for index, component in enumerate(self.components):
            sub = state[index]
            if isinstance(component, RealInterval):
                for i in range(component.size):
                    sub[i] = float(vector[offset + i])
            elif isinstance(component, Angle):
                sub.value = float(vector[offset])
            else:
                x, y, z, w = (float(v) for v in vector[offset : offset + 4])
                norm = (x * x + y * y + z * z + w * w) ** 0.5
                sub.x, sub.y, sub.z, sub.w = x / norm, y / norm, z / norm, w / norm
            offset += component.size


class _Run:
    """One planning run's OMPL objects, kept alive together until the run ends: the
    space, the setup with the problem's checks installed (counted), the start and goals."""

    def __init__(self, problem: SamplingProblem, seed: int) -> None:
        self.problem = problem
        self.counters = _Counters()
        self.codec = _Codec(problem.components)
        ou.RNG.setSeed(int(seed) % (2**31 - 1) + 1)
        self.space = _build_space(problem.components, problem.weights)
        self.setup = og.SimpleSetup(self.space)
        self.information = self.setup.getSpaceInformation()
        self._install_checks()

    def _install_checks(self) -> None:
        """The problem's state check, and its motion check if it has one, as OMPL's."""
        problem, counters, codec = self.problem, self.counters, self.codec

        def state_valid(state: ob.State) -> bool:
            counters.states += 1
            ok = bool(problem.is_valid(codec.read(state)))
            if not ok:
                counters.invalid_states += 1
            return ok

        class _Motion(ob.MotionValidator):
            def checkMotion(self, s1: ob.State, s2: ob.State, *rest: object) -> bool:
                counters.motions += 1
                check = problem.motion_is_valid
                assert check is not None  # installed only when the problem has its check
                ok = bool(check(codec.read(s1), codec.read(s2)))
                if not ok:
                    counters.invalid_motions += 1
                return ok

        self._state_valid = state_valid
        self.setup.setStateValidityChecker(state_valid)
        if problem.motion_is_valid is not None:
            self._motion = _Motion(self.information)
            self.information.setMotionValidator(self._motion)

    def set_ends(self, goals: list[np.ndarray]) -> None:
        """The problem's start, and `goals` as one goal of several states."""
        self._start_state = self.space.allocState()
        self.codec.write(np.asarray(self.problem.start, dtype=float), self._start_state)
        self.setup.setStartState(self._start_state)
        goal_states = ob.GoalStates(self.information)
        self._goal_buffers = []
        for goal in goals:
            buffer = self.space.allocState()
            self.codec.write(goal, buffer)
            goal_states.addState(buffer)
            self._goal_buffers.append(buffer)
        self.setup.setGoal(goal_states)

    def set_planner(self, planner: str) -> None:
        """The named planner (with the problem's range, if it takes one), set up."""
        self._planner = PLANNERS[planner](self.information)
        if self.problem.planner_range is not None and hasattr(self._planner, "setRange"):
            self._planner.setRange(float(self.problem.planner_range))
        self.setup.setPlanner(self._planner)
        self.setup.setup()

    def states(self, path: og.PathGeometric) -> list[np.ndarray]:
        """A path's states as flat vectors."""
        return [self.codec.read(path.getState(i)) for i in range(path.getStateCount())]

    def simplify(self, result: SamplingResult, deadline: float) -> None:
        """The found path simplified by rounds of OMPL's simplifier (`simplified`, none
        begun past `deadline`, perf_counter); with `before_simplifying`, the search's path
        simplified a second time with the stricter checks (`result.path`), the first
        simplification kept as `result.tight_path`."""
        setup = self.setup
        started = time.perf_counter()
        strict = self.problem.before_simplifying
        solution = setup.getSolutionPath()
        found = og.PathGeometric(solution) if strict is not None else None
        simplified(setup.getPathSimplifier(), solution, deadline)
        if strict is not None and found is not None:
            result.tight_path = self.states(solution)
            strict()
            simplified(setup.getPathSimplifier(), found, deadline)
            result.path = self.states(found)
        else:
            result.path = self.states(solution)
        result.simplification_time = time.perf_counter() - started

    def count(self, result: SamplingResult) -> None:
        """The checks' counters into `result`."""
        counters = self.counters
        result.states_checked = counters.states
        result.invalid_states = counters.invalid_states
        result.motions_checked = counters.motions
        result.invalid_motions = counters.invalid_motions


SIMPLIFY_ROUNDS = 3
"""The most rounds of OMPL's simplifier a found path gets (`simplified`). (Measured on the
Panda's push_box/paper_task, whose meshes make each check dear: the first round shortens a
path by 30-67 %, the second by 3-26 %, the third by 1-12 %, later ones by under 3 %, at
0.06-0.36 s a round.)"""
ROUND_GAIN = 0.05
"""A round that shortens the path by less than this share of its length is the last."""


def simplified(simplifier: og.PathSimplifier, path: og.PathGeometric, deadline: float) -> None:
    """`path` simplified in place by rounds of OMPL's simplifier (shortcuts, B-spline
    smoothing, vertex reduction and collapse), each round whole, until one shortens it by
    less than `ROUND_GAIN` or `SIMPLIFY_ROUNDS` have run; none is begun past `deadline`
    (perf_counter: the plan's budget). A round is the unit of work, not a time allowance: a
    time-limited simplification ends at another point on a busier machine, and the path,
    the segment after it and the plan with it differ from run to run (only a budget spent
    before the rounds are done ends them early). The goal is not re-sampled
    (`findBetterGoal` runs only while the termination condition is false): the goal
    configuration is the solver's choice."""
    ended = ob.PlannerTerminationCondition(_ended)
    for _ in range(SIMPLIFY_ROUNDS):
        if time.perf_counter() > deadline:
            break
        before = path.length()
        simplifier.simplify(path, ended, True)
        if path.length() > (1.0 - ROUND_GAIN) * before:
            break


def _ended() -> bool:
    """A termination condition that holds from the start (`simplified`)."""
    return True


def plan(
    problem: SamplingProblem,
    *,
    planner: str = "rrtconnect",
    seed: int = 0,
    time_budget: float = 5.0,
    simplify: bool = True,
) -> SamplingResult:
    """Plan from `problem.start` to any of `problem.goals` within `time_budget` seconds.

    Reproducible for a given seed (OMPL's global RNG is seeded before each run).
    Asymptotically optimal planners use the whole budget to improve the path.
    """
    if planner not in PLANNERS:
        raise UnknownNameError("sampling planner", planner, planner_names())
    run = _Run(problem, seed)
    result = SamplingResult(status="not_found", planner=planner)
    if not problem.is_valid(np.asarray(problem.start, dtype=float)):
        result.status = "invalid_start"
        return result
    goals = [np.asarray(g, dtype=float) for g in problem.goals if problem.is_valid(np.asarray(g))]
    if not goals:
        result.status = "invalid_goal"
        return result
    run.set_ends(goals)
    run.set_planner(planner)
    setup = run.setup
    started = time.perf_counter()
    # the budget covers search and simplification: search first, simplify by whole rounds
    # begun while some is left
    status = setup.solve(float(time_budget) * (0.8 if simplify else 1.0))
    result.planning_time = time.perf_counter() - started
    status_text = str(status)
    if setup.haveExactSolutionPath() and status_text == "Exact solution":
        if simplify:
            run.simplify(result, started + float(time_budget))
        if not result.path:
            result.path = run.states(setup.getSolutionPath())
        result.status = "exact"
    elif status_text == "Approximate solution":
        result.status = "approximate"
    run.count(result)
    return result
