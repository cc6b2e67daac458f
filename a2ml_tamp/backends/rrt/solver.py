"""The RRT backend: the global solver of movement segments (sec. 5.3.2, fig. 7 b).

It samples in joint space for an all-goal segment and in the segment's constrained CPSA or
HAT space otherwise (`a2ml_tamp.backends.rrt.space`), through the one OMPL adapter
(RRTConnect by default; RRT, RRT*, informed RRT* and PRM selectable; seeded; within a time
budget). Every state is checked for the joint limits and collisions; every motion is
checked at the validator's resolution — no point of the arm moves more than `resolution`
(5 mm) between two checked configurations — because OMPL's own discrete check steps a
fraction of the space's extent and misses thin bars. In the constrained space a motion is
subdivided through the IK until consecutive configurations are that close; an IK branch
jump shows up as a step that never gets small, and makes the motion invalid.

A joint-space path is simplified by OMPL's own PathSimplifier (with the same motion check),
then made a smooth cubic spline whose every piece passes the state check at the validator's
resolution and timed with eq. 9's bell along it at the shortest duration within
`velocity_fraction` of the joint velocity and acceleration limits (`path_timing`). A
constrained-space path is shortcut and its corners rounded (`path_smoothing`: each new
motion through the same motion check, so both keep the path constraint), made dense, and
timed with the bell on the spline through its configurations; should that spline fail the
validator, or no spline through a joint-space path pass the state check, the dense path is
time-parameterised with eq. 9's cosine profile along its length, slowed until every joint
stays within `velocity_fraction` of its velocity limit (the executor then stretches it for
the acceleration limits). The trajectory passes the validator before it is returned as
reached.

Where the spline's bell is not one per goal variable, the A²ML path through the found
corridor is tried (`corridor_path`); where no try over the whole corridor passes, the
corridor is split at via states into movements rest to rest (`via_path`), each part's A²ML
path timed by its own bell.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.rrt import ompl_adapter
from a2ml_tamp.backends.rrt.corridor_path import (
    CORRIDOR_POINTS,
    Corridor,
    CorridorPath,
    acting_options,
    bell_goal_peaks,
    corridor_path,
)
from a2ml_tamp.backends.rrt.path_smoothing import linear, round_corners, shortcut
from a2ml_tamp.backends.rrt.space import ConstrainedSpace, segment_is_all_goal
from a2ml_tamp.backends.rrt.via_path import (
    AT_CROSSINGS,
    ViaPath,
    timed_peaks,
    via_path,
    via_trajectory,
)
from a2ml_tamp.errors import A2mlError, UnreachableError
from a2ml_tamp.language import Kind, Segment, Space, StateVariable, progress
from a2ml_tamp.motion.path_timing import (
    BellTiming,
    BoundedCheck,
    bell_timed,
    progress_timed,
    smooth_path,
    time_optimal_duration,
)
from a2ml_tamp.motion.state_values import goal_value, residuals, state_of, state_values
from a2ml_tamp.motion.thrashing import (
    joint_path,
    joint_travel,
    joint_travel_bound,
    straight_distance,
)
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.scene.validate import ValidationReport, stretched_for_limits
from a2ml_tamp.trajectory import JointTrajectory

_MAX_DEPTH = 24
_MIN_STEP = 1e-4  # smallest fraction of a motion one tracking step may cover
_MAX_JOINT_STEP = 0.1  # [rad] largest joint change between two tracked configurations
_MAX_STEPS = 2000  # configurations one motion may take; more means the map x → q jumps
_CLOCK_EVERY = 16  # tracking steps between two looks at the clock


@dataclass(frozen=True)
class _DensePath:
    q: list[np.ndarray]
    x: list[np.ndarray] | None  # the constrained coordinates of each q, if any


def _room_first(arm: Arm, goals: list[np.ndarray], start: np.ndarray) -> list[np.ndarray]:
    """The goal configurations (nearest the start first) with those that keep GOAL_ROOM
    from every joint limit before the others, each group in its order: the next action
    starts where this one ends, and a goal at a limit leaves it no room (Centauro's second
    reach of shelf_pick_place/swap ended with j_arm2_1 0.14 rad from its limit, and lifting
    the cup 8 cm from there needed more; the other branch, 0.55 rad clear, lifts it). A
    joint the start already holds within GOAL_ROOM of a limit has room at the goal if it
    stays as far from it as at the start, within `ROOM_SLACK`: the action did not bring it
    there, and the far branch costs a wrist turn (the Panda's raise-hand from push_box's
    drop starts with panda_joint7 0.084 rad from its limit; the goal 0.083 rad from it keeps
    the wrist, the roomy one turns panda_joint5 and panda_joint7 by π each)."""
    start_room = np.minimum(start - arm.lower, arm.upper - start)
    needed = np.minimum(GOAL_ROOM, start_room - ROOM_SLACK)
    roomy = [bool(np.all(np.minimum(q - arm.lower, arm.upper - q) >= needed)) for q in goals]
    return [q for q, r in zip(goals, roomy, strict=True) if r] + [
        q for q, r in zip(goals, roomy, strict=True) if not r
    ]


def _joint_length(path: list[np.ndarray]) -> float:
    """[rad] the length of a joint-space polyline."""
    return float(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(path)))


def _polyline(path: list[np.ndarray], count: int) -> np.ndarray:
    """`count` configurations evenly spaced in joint arc length along a polyline."""
    points = np.asarray(path, dtype=float)
    length = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    at = np.linspace(0.0, float(length[-1]), count)
    return np.column_stack([np.interp(at, length, points[:, k]) for k in range(points.shape[1])])


def _max_rates(trajectory: JointTrajectory) -> np.ndarray:
    """The largest |dq/dt| [rad/s] of each joint over the whole trajectory, as the validator
    measures it: the cubic Hermite curve through the samples (at the samples and at the
    vertex of each interval's quadratic derivative) and the finite differences |Δq|/Δt.

    On an interval of length h with end values q0, q1 and slopes v0, v1, the rate at
    s ∈ [0, 1] is A s² + B s + C with A = 6 (q0 − q1)/h + 3 v0 + 3 v1,
    B = −6 (q0 − q1)/h − 4 v0 − 2 v1, C = v0."""
    t, q, qd = trajectory.t, trajectory.q, trajectory.qd
    rates = np.max(np.abs(qd), axis=0)
    if t.shape[0] < 2:
        return rates
    h = np.diff(t)[:, None]
    chord = (q[1:] - q[:-1]) / h
    v0, v1 = qd[:-1], qd[1:]
    a = -6.0 * chord + 3.0 * v0 + 3.0 * v1
    b = 6.0 * chord - 4.0 * v0 - 2.0 * v1
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(a != 0.0, -b / (2.0 * a), -1.0)
    inside = (vertex > 0.0) & (vertex < 1.0)
    peak = np.where(inside, v0 + vertex * (b + a * vertex), 0.0)
    return np.maximum(
        rates, np.maximum(np.max(np.abs(peak), axis=0), np.max(np.abs(chord), axis=0))
    )


def _thrashing_unlike(trajectory: JointTrajectory, smoothed: JointTrajectory | None) -> str | None:
    """Why a via path is refused where its joints travel past the thrashing bound
    (`motion.thrashing`) and the smoothed found path's do not (that one is then kept, and
    other searches tried: a via path at the bound failed COMAN's retreat from the low shelf
    of shelf_pick_place/swap, 7.92 rad for a straight 1.27); else None."""
    bound, travel = joint_travel_bound(straight_distance(trajectory)), joint_path(trajectory)
    if travel <= bound or (smoothed is not None and joint_path(smoothed) > bound):
        return None
    return f"the joints travel {travel:.2f} rad, past the thrashing bound {bound:.2f}"


def _contact(world: CollisionWorld, q: np.ndarray) -> str:
    """The closest pair at q and its distance [mm] (negative: penetration)."""
    distance, index = world.closest_pair(q)
    return f"pair {'–'.join(world.pairs[index].names)}, {1e3 * distance:.1f} mm"


SAFETY_DISTANCE = 0.01
"""[m] the clearance a joint-space path keeps by default (the decomposition's safety distance)."""
GOAL_ROOM = 0.25
"""[rad] from every joint limit: a goal configuration the next action can leave."""
ROOM_SLACK = 0.01
"""[rad] how much closer to a limit than the start a goal joint may be and still count as
having the start's room (`_room_first`)."""
OTHER_SEARCHES = 2
"""Searches with the next seeds, within the segment's budget, where the found path's bell
has more than one peak in a goal variable and no A²ML path through it passes
(`_searched_trajectory`): the first whose A²ML path passes is taken, else the first found.
(Measured on the motion benchmark: Centauro's raise-hand of push_box/boxes_swapped and its
reaches of the can and the cup in shelf_pick_place/swap turn where no split into via
states gives one bell per movement; the second or third search's corridor did.)"""
MARGIN_COST = 1.05
"""The path that keeps the clearance margin is taken when at most this factor longer (in
joint space) than the one simplified to collision-free only."""
MARGIN_SHARE = 0.9
"""The share of the start's or goal's own clearance a path keeps where that is below the
safety distance."""
CORRIDOR_TRIES = ((0.0, False, False), (0.0, False, True))
"""(blend, wrist_joints, own_rate) of the A²ML paths tried in turn (`corridor_path`):
straight first (O_w by slerp), then the corridor's own orientation path at a constant rate.
(O_w straight in the wrist joints, and the orientation's own path with half the corridor's
deviation of the other variables, were tried third and fourth until the via states came:
over 12 shipped (problem, robot) pairs they failed 31 times of 31 where the first two had,
each walk ~25 ms, and the via states then passed: dropped, the smoothing 0.3–0.5 s less.)"""
CORRIDOR_SLOWDOWN = 2.0
"""The A²ML path is taken when its bell is at most this factor slower than the spline's."""
VIA_DETOUR = 1.4
"""A via path is taken when its joints travel at most this factor farther than along the
smoothed found path: its parts follow the found corridor's own configurations, which the
smoothing has shortened (Centauro's reach of the can on shelf_pick_place/swap: 12.1 rad by
via states, 7.8 rad along the smoothed path, for a straight 1.9 rad)."""
TRACKED_TRIES = ((0.0, False, False),)
"""The options of the A²ML paths tracked by differential IK (`corridor_path(tracked=True)`),
tried in turn after `CORRIDOR_TRIES` when one of them had no IK within the limits, jumped
between IK branches or ended in another one: the goal variables straight where the limits
let them (a second try with the orientations on the corridor's own path at a constant rate
made none more of the shipped push-box and cup-to-shelf problems' 44 RRT segments one bell
each, and cost half as much smoothing time again)."""
PART_TRIES = "straight; then tracked by differential IK if its walk failed, else own-rate"
"""The A²ML paths tried on each part of a via path (`_part_path`), two at most: on the
shipped problems every part that passes any of `CORRIDOR_TRIES` and `TRACKED_TRIES` passes
one of these, at under half their cost."""
_NO_WALK = ("no IK within the limits", "the IK branch jumps", "rad from the corridor's end")


def _uneven_found_path(stats: dict[str, Any]) -> dict[str, int] | None:
    """The goal peaks of a joint-space spline's bell kept as it was, several in a goal
    variable because no A²ML path through it passed; else None."""
    smoothing = stats.get("smoothing") or {}
    peaks = smoothing.get("spline_goal_peaks")
    kept = str(smoothing.get("corridor", "")).startswith("the found path")
    if kept and peaks and any(p > 1 for p in peaks.values()):
        return dict(peaks)
    return None


def _no_walk(reason: str) -> bool:
    """Whether a try's reason is the analytic IK walk's: no IK, a branch jump, another end."""
    return any(text in reason for text in _NO_WALK)


def _longer_than(trajectory: JointTrajectory, reference: JointTrajectory) -> str | None:
    """Why `trajectory` may not replace another solver's `reference`: more than
    `CORRIDOR_SLOWDOWN` times as long, or its joints travel more than `VIA_DETOUR` times as
    far; or None."""
    if trajectory.duration > CORRIDOR_SLOWDOWN * max(reference.duration, 1e-9):
        return f"{trajectory.duration:.2f} s against the other solver's {reference.duration:.2f} s"
    travel, theirs = joint_travel(trajectory), joint_travel(reference)
    if travel > VIA_DETOUR * theirs:
        return f"the joints travel {travel:.2f} rad, {theirs:.2f} by the other solver"
    return None


def _tracked_too_many_peaks(reason: str) -> bool:
    """Whether a try tracked by differential IK (past the walk's failure) failed by peaks."""
    return reason.startswith("peaks ")


def _split_reason(tried: list[str], at_turn: bool) -> str:
    """The whole-corridor tries' reason a via path is split by (`via_path`): where the IK
    walk failed, unless `at_turn` and a try tracked past it by differential IK failed by
    peaks only (the corridor's turn is then where to split), else the first try's."""
    tracked = [r for r in tried if "tracked by differential IK" in r]
    if at_turn and any(_tracked_too_many_peaks(r.split(": ", 1)[-1]) for r in tracked):
        return tracked[-1].split(": ", 1)[-1]
    named = [r for r in tried if _no_walk(r) and "s = " in r]  # where the walk failed
    return (named or tried)[0]


def _split_reasons(tried: list[str]) -> list[tuple[bool, str]]:
    """The (at_turn, reason) of `_via_trajectory`'s split tries in turn: `_split_reason` at
    the turn and where the walk failed, then `AT_CROSSINGS` (where the wrist crosses the
    singularity, in every part, else at the turn), whatever s the walk named."""
    return [
        (True, _split_reason(tried, True)),
        (False, _split_reason(tried, False)),
        (True, AT_CROSSINGS),
    ]


class _CorridorBells:
    """eq. 9's bell on an A²ML path's spline (`progress_timed`, ending at the found path's
    own `ends`), and the duration test `corridor_path` runs before its state check: the
    bell timed there is kept for the try that passes (matched by the spline's identity)."""

    def __init__(
        self,
        arm: Arm,
        nominal: float,
        dt: float,
        velocity_fraction: float,
        ends: tuple[np.ndarray, np.ndarray],
        spline_timing: BellTiming | None,
    ) -> None:
        self.arm, self.nominal, self.dt, self.velocity_fraction = (
            arm,
            nominal,
            dt,
            velocity_fraction,
        )
        self.ends, self.spline_timing = ends, spline_timing
        self._last: tuple[CubicSpline, BellTiming] | None = None  # the last test's spline, bell

    def bell(self, spline: CubicSpline) -> BellTiming:
        return progress_timed(
            self.arm, spline, self.nominal, self.dt, self.velocity_fraction, self.ends
        )

    def too_slow(self, spline: CubicSpline) -> str | None:
        """Why the bell on `spline` is more than `CORRIDOR_SLOWDOWN` slower than the
        spline's (`spline_timing`), or None."""
        timing = self.bell(spline)
        self._last = (spline, timing)
        spline_timing = self.spline_timing
        if spline_timing is None or (timing.duration <= CORRIDOR_SLOWDOWN * spline_timing.duration):
            return None
        return f"{timing.duration:.2f} s against the spline's {spline_timing.duration:.2f} s"

    def of(self, spline: CubicSpline) -> BellTiming:
        """The bell on `spline`: the duration test's if it tested this very spline."""
        last = self._last
        return last[1] if last is not None and last[0] is spline else self.bell(spline)


@dataclass(frozen=True)
class _CorridorChoice:
    """An A²ML path's validated trajectory, what bounds its duration, its goal peaks."""

    trajectory: JointTrajectory
    bound: str
    peaks: dict[str, int]


def _chosen(
    smoothing: dict[str, Any], name: str, chosen: _CorridorChoice, tried: list[str]
) -> JointTrajectory:
    """The chosen A²ML path's trajectory, described in `smoothing` (with the tries before)."""
    smoothing.update(
        corridor=f"A²ML path, {name}",
        duration=chosen.trajectory.duration,
        duration_bound=chosen.bound,
        goal_peaks=chosen.peaks,
    )
    if tried:
        smoothing["corridor_tried"] = tried
    return chosen.trajectory


def _via_chosen(
    smoothing: dict[str, Any],
    found: Corridor,
    path: ViaPath,
    trajectory: JointTrajectory,
    times: list[float],
    tried: list[str],
) -> None:
    """The via path's description in `smoothing`: its movements, the via states' times
    [s] and progress s along the found corridor, the most peaks of each goal variable in
    one movement, and the whole-corridor tries that failed."""
    count = path.movements
    peaks: dict[str, int] = {}
    for _, _, part in path.parts:
        for symbol, n in part.peaks.items():
            peaks[symbol] = max(peaks.get(symbol, 0), n)
    smoothing.update(
        corridor=f"A²ML path in {count} movements through {count - 1} via states",
        duration=trajectory.duration,
        goal_peaks=peaks,
        via={
            "movements": count,
            "times": times,
            "s": [float(found.s[first]) for first, _, _ in path.parts[1:]],
        },
        corridor_tried=list(tried),
    )


def _try_name(blend: float, wrist_joints: bool, own_rate: bool) -> str:
    """How a try of `CORRIDOR_TRIES` is named in the stats."""
    return (
        f"blend {blend:g}"
        + (", O_w in the wrist joints" if wrist_joints else "")
        + (", orientations at their own rate" if own_rate else "")
    )


def _onto_constraint(
    space: ConstrainedSpace, xs: list[np.ndarray], knots: np.ndarray, timing: BellTiming
) -> np.ndarray:
    """The bell-timed spline's positions with each inner sample back onto the constraint:
    its x between the tracked states (at its spline parameter between their knots), the IK
    solution nearest the spline's configuration (as `RrtSolver._sample` does), where that
    is within 0.05 rad of it."""
    positions = np.array(timing.trajectory.q)
    index = np.clip(np.searchsorted(knots, timing.parameter, side="right") - 1, 0, len(xs) - 2)
    for j in range(1, len(positions) - 1):
        k = int(index[j])
        fraction = (timing.parameter[j] - knots[k]) / (knots[k + 1] - knots[k])
        x = space.interpolate(xs[k], xs[k + 1], float(min(max(fraction, 0.0), 1.0)))
        q = space.configuration(x, positions[j])
        if q is not None and float(np.max(np.abs(q - positions[j]))) < 0.05:
            positions[j] = q
    return positions


class RrtSolver:
    """Sampling-based segment solver (see the module docstring)."""

    name = "rrt"

    def __init__(
        self,
        planner: str = "rrtconnect",
        resolution: float = 0.005,
        dt: float = 0.01,
        velocity_fraction: float = 0.9,
        simplify: bool = True,
        report_time_optimal: bool = False,
        safety_distance: float = SAFETY_DISTANCE,
    ) -> None:
        if planner not in ompl_adapter.PLANNERS:
            from a2ml_tamp.errors import UnknownNameError

            raise UnknownNameError("sampling planner", planner, ompl_adapter.planner_names())
        if not (resolution > 0 and dt > 0 and 0 < velocity_fraction <= 1):
            raise A2mlError("resolution and dt must be positive, velocity_fraction in (0, 1]")
        self.planner = planner
        self.resolution = resolution
        self.dt = dt
        self.velocity_fraction = velocity_fraction
        self.simplify = simplify
        self.report_time_optimal = report_time_optimal
        if not safety_distance >= 0.0:
            raise A2mlError(f"safety_distance must be at least 0 m, got {safety_distance!r}")
        self.safety_distance = safety_distance

    def supports(self, segment: Segment) -> bool:
        """Any segment: a free motion in joint space, a constrained one in its space."""
        return True

    def prefers(self, segment: Segment) -> bool:
        """A free motion to a goal (sec. 5.3's pattern 2): around obstacles a search does
        better than tracking a reference."""
        return segment.all_goal

    # ---------------------------------------------------------------------------------
    def solve(
        self,
        arm: Arm,
        world: CollisionWorld,
        segment: Segment,
        q_start: np.ndarray,
        *,
        time_budget: float,
        seed: int = 0,
    ) -> SegmentResult:
        """One complete segment from `q_start` within `time_budget` [s] (the module
        docstring): its problem in joint or constrained space, the search, the trajectory
        made of the path found, validated; a failure is a result with its reason."""
        if not segment.is_complete():
            raise A2mlError("the RRT solves complete segments: fill every parameter first")
        q_start = np.asarray(q_start, dtype=float)
        started = time.perf_counter()
        self._begin(world, segment, started + time_budget)
        radii = world.motion_radii()
        space, problem, goal_info = self._problem(arm, world, segment, q_start, radii)
        mode = "joint space" if space is None else f"constrained {segment.space.name} space"
        stats: dict[str, Any] = {"mode": mode, "planner": self.planner, **goal_info}
        if problem is None:
            return SegmentResult(
                SegmentStatus.NO_VALID_GOAL,
                self.name,
                JointTrajectory.stationary(q_start),
                message=f"no valid goal configuration ({goal_info.get('reason', '')})",
                stats=stats,
            )
        budget = max(0.05, time_budget - (time.perf_counter() - started))
        nominal = float(segment.duration)  # type: ignore[arg-type]
        searched = self._searched_trajectory(
            arm, world, problem, space, radii, q_start, nominal, seed, stats
        )
        if isinstance(searched, ompl_adapter.SamplingResult):
            return self._not_found(searched, q_start, budget, time_budget, started, stats)
        trajectory, report, checked, stats = searched
        stats["validation"] = report.to_data()
        stats["solve_time"] = time.perf_counter() - started
        return self._outcome(arm, segment, space, trajectory, report, mode, checked, stats)

    def _begin(self, world: CollisionWorld, segment: Segment, deadline: float) -> None:
        """The state one solve keeps: its deadline [perf_counter], world, segment's space
        and goal variables, no validated trajectory yet, no clearance margin yet."""
        self._deadline = deadline
        self._world = world
        self._space: Space = segment.space
        self._goal_variables: list[StateVariable] = [
            b.variable for b in segment.basics if b.kind is Kind.GOAL
        ]
        self._path_margin = 0.0  # [m] the path's clearance margin (the problem sets it)
        self._new_search()

    def _new_search(self) -> None:
        """The state one search and its smoothing keep: no validated trajectory yet, the
        checks' margin not yet the path's (the search is collision-free only)."""
        self._validated: tuple[JointTrajectory, ValidationReport] | None = None
        self._margin = 0.0  # [m] the checks' margin
        self._split_at_turn = True  # a via part tracked past its walk's failure: at the turn

    def _searched_trajectory(
        self,
        arm: Arm,
        world: CollisionWorld,
        problem: ompl_adapter.SamplingProblem,
        space: ConstrainedSpace | None,
        radii: np.ndarray,
        q_start: np.ndarray,
        nominal: float,
        seed: int,
        stats: dict[str, Any],
    ) -> (
        tuple[JointTrajectory, ValidationReport, int, dict[str, Any]] | ompl_adapter.SamplingResult
    ):
        """The trajectory of the path found (`_search`, `_path_trajectory`), its report,
        its configurations' count and its stats; or the first search's result where it
        found none. Where the found path's bell has several peaks in a goal variable and no
        A²ML path through it passed, up to `OTHER_SEARCHES` more searches (seeds `seed` + 1,
        …) within the deadline: the first whose A²ML path passes, else the first found that
        validates, else the first found."""
        first: tuple[JointTrajectory, ValidationReport, int, dict[str, Any]] | None = None
        uneven: list[str] = []
        for extra in range(1 + OTHER_SEARCHES):
            if extra and time.perf_counter() > self._deadline:
                break
            self._new_search()
            tried = dict(stats)
            budget = max(0.05, self._deadline - time.perf_counter())
            result = self._search(problem, space, seed + extra, budget, self._deadline, tried)
            if not result.found:
                if first is None:
                    stats.update(tried)
                    return result
                continue
            trajectory, report, checked = self._path_trajectory(
                arm, world, result, problem, space, radii, q_start, nominal, tried
            )
            peaks = _uneven_found_path(tried)
            if report.ok and peaks is None:
                if uneven:
                    tried["smoothing"]["other_searches"] = uneven
                return trajectory, report, checked, tried
            if first is None or (report.ok and not first[1].ok):  # a validated one first
                first = (trajectory, report, checked, tried)
            uneven.append(f"seed {seed + extra}: the found path's bell has peaks {peaks}")
        assert first is not None
        first[3].setdefault("smoothing", {})["other_searches"] = uneven
        return first

    def _problem(
        self,
        arm: Arm,
        world: CollisionWorld,
        segment: Segment,
        q_start: np.ndarray,
        radii: np.ndarray,
    ) -> tuple[ConstrainedSpace | None, ompl_adapter.SamplingProblem | None, dict[str, Any]]:
        """The segment's sampling problem — in joint space for an all-goal segment, else in
        its constrained space (returned too, None for joint space) — or None, and what is
        known of its goal configurations."""
        if segment_is_all_goal(segment):
            problem, goal_info = self._joint_problem(arm, world, segment, q_start, radii)
            return None, problem, goal_info
        space = ConstrainedSpace(arm, segment, q_start)
        problem, goal_info = self._constrained_problem(arm, world, space, radii)
        return space, problem, goal_info

    def _search(
        self,
        problem: ompl_adapter.SamplingProblem,
        space: ConstrainedSpace | None,
        seed: int,
        budget: float,
        deadline: float,
        stats: dict[str, Any],
    ) -> ompl_adapter.SamplingResult:
        """The search within `budget` [s] (`_plan_nearest_goal_first`), its path with the
        clearance margin unless that is longer (`_keep_margin_unless_longer`), a
        constrained path shortcut and its corners rounded by `deadline`; its counters in
        `stats`."""
        result = self._plan_nearest_goal_first(problem, seed, budget, space is None, stats)
        if result.found and result.tight_path is not None:
            self._keep_margin_unless_longer(result, stats)
        check = problem.motion_is_valid  # a constrained space's problem always has it
        if result.found and self.simplify and space is not None and check is not None:
            shortcut_started = time.perf_counter()
            result.path = round_corners(
                shortcut(result.path, check, deadline),
                check,
                linear if space is None else space.interpolate,
                deadline,
            )
            result.simplification_time = time.perf_counter() - shortcut_started
        stats.update(
            planning_time=result.planning_time,
            simplification_time=result.simplification_time,
            states_checked=result.states_checked,
            invalid_states=result.invalid_states,
            motions_checked=result.motions_checked,
            invalid_motions=result.invalid_motions,
            waypoints=len(result.path),
            path_length=_joint_length(result.path),
        )
        return result

    def _not_found(
        self,
        result: ompl_adapter.SamplingResult,
        q_start: np.ndarray,
        budget: float,
        time_budget: float,
        started: float,
        stats: dict[str, Any],
    ) -> SegmentResult:
        """The result of a search that found no path: an invalid start, an exhausted
        search, or a timeout once the segment's `time_budget` [s] since `started` is spent."""
        status = SegmentStatus.NOT_FOUND
        if result.status == "invalid_start":
            message = "the start configuration is invalid (in collision or off the constraint)"
        else:
            message = (
                f"search exhausted: no path within {budget:.2f} s "
                f"({result.states_checked} states checked, {result.invalid_states} invalid)"
            )
            if time.perf_counter() - started >= time_budget:
                status = SegmentStatus.TIMEOUT
        return SegmentResult(
            status, self.name, JointTrajectory.stationary(q_start), message=message, stats=stats
        )

    def _path_trajectory(
        self,
        arm: Arm,
        world: CollisionWorld,
        result: ompl_adapter.SamplingResult,
        problem: ompl_adapter.SamplingProblem,
        space: ConstrainedSpace | None,
        radii: np.ndarray,
        q_start: np.ndarray,
        nominal: float,
        stats: dict[str, Any],
    ) -> tuple[JointTrajectory, ValidationReport, int]:
        """The found path's trajectory (`_timed_path`), its validator's report (stretched
        for the limits if need be: `_checked`) and how many configurations it was made of;
        a joint-space trajectory that fails, made again from the path simplified to
        collision-free only (`tight_path`)."""
        trajectory, checked = self._timed_path(
            arm, world, result.path, problem, space, radii, q_start, nominal, stats
        )
        trajectory, report = self._checked(arm, world, trajectory, stats)
        tight_path = result.tight_path
        if not report.ok and space is None and tight_path and tight_path is not result.path:
            # the margin's path bends hard around a body (its spline's accelerations peak
            # between the grid's points): the path simplified to collision-free only, again
            self._margin = 0.0
            stats["clearance_margin_dropped"] = (
                f"the path that keeps it fails validation: {report.first_violation}"
            )
            tight = self._smooth_trajectory(arm, tight_path, problem, radii, nominal, stats)
            if tight is not None:
                trajectory, report = self._checked(arm, world, tight, stats)
                checked = len(trajectory)
        return trajectory, report, checked

    def _timed_path(
        self,
        arm: Arm,
        world: CollisionWorld,
        path: list[np.ndarray],
        problem: ompl_adapter.SamplingProblem,
        space: ConstrainedSpace | None,
        radii: np.ndarray,
        q_start: np.ndarray,
        nominal: float,
        stats: dict[str, Any],
    ) -> tuple[JointTrajectory, int]:
        """The path as a trajectory, and how many configurations it was made of: a joint
        path's smooth spline (`_smooth_trajectory`), a constrained path's bell on its
        dense configurations (`_bell_on_dense`), else the dense path timed with eq. 9's
        profile along its length (`_time_parameterise`)."""
        trajectory = None
        if space is None:
            trajectory = self._smooth_trajectory(arm, path, problem, radii, nominal, stats)
        if trajectory is not None:
            return trajectory, len(trajectory)
        dense = self._dense(path, space, radii, q_start)
        if space is not None:
            trajectory = self._bell_on_dense(arm, world, dense, space, nominal, stats)
        if trajectory is None:
            trajectory = self._time_parameterise(arm, dense, space, nominal)
        return trajectory, len(dense.q)

    def _checked(
        self, arm: Arm, world: CollisionWorld, trajectory: JointTrajectory, stats: dict[str, Any]
    ) -> tuple[JointTrajectory, ValidationReport]:
        """The trajectory and its validator's report (`_report`), stretched in time if
        it fails on a timing limit only (the same path, slower; the stretch in `stats`)."""
        report = self._report(arm, world, trajectory)
        stretch = stretched_for_limits(arm, world, trajectory, report)
        if stretch is not None:  # a timing fault only: the same path, slower
            trajectory, report = stretch.trajectory, stretch.after
            stats["stretched_by"] = stretch.factor
            stats["stretch"] = stretch.describe()
        return trajectory, report

    def _outcome(
        self,
        arm: Arm,
        segment: Segment,
        space: ConstrainedSpace | None,
        trajectory: JointTrajectory,
        report: ValidationReport,
        mode: str,
        checked: int,
        stats: dict[str, Any],
    ) -> SegmentResult:
        """The segment's result for a validated trajectory: reached if it passed, unsafe
        with the first violation if not; the goal residuals at its end either way."""
        residuals = self._residuals(arm, segment, space, trajectory.q[-1])
        if not report.ok:
            return SegmentResult(
                SegmentStatus.UNSAFE,
                self.name,
                trajectory,
                message=f"the time-parameterised path fails validation: {report.first_violation}",
                residuals=residuals,
                stats=stats,
            )
        return SegmentResult(
            SegmentStatus.REACHED,
            self.name,
            trajectory,
            message=f"path found in {mode} ({checked} configurations)"
            + (f"; {stats['stretch']}" if "stretch" in stats else "")
            + (
                f"; {smoothing['corridor']}"
                if "via" in (smoothing := stats.get("smoothing", {}))
                else ""
            ),
            residuals=residuals,
            stats=stats,
        )

    def _plan_nearest_goal_first(
        self,
        problem: ompl_adapter.SamplingProblem,
        seed: int,
        budget: float,
        joint_space: bool,
        stats: dict[str, Any],
    ) -> ompl_adapter.SamplingResult:
        """Plan to the valid goal configuration nearest the start (the IK branch the arm is
        on: the shortest joint motion) with half the budget; only if that fails, to any of
        them. A tree grown towards every IK branch at once reaches whichever it meets
        first — on Centauro's shelf transfer a branch 4.7 rad away instead of 1.05 rad."""
        simplify = self.simplify and joint_space  # OMPL's PathSimplifier (joint space)
        goals = list(problem.goals)
        if len(goals) > 1:
            began = time.perf_counter()
            nearest = dataclasses.replace(problem, goals=goals[:1])
            first = ompl_adapter.plan(
                nearest,
                planner=self.planner,
                seed=seed,
                time_budget=0.5 * budget,
                simplify=simplify,
            )
            if first.found:
                stats["goal_choice"] = "nearest"
                return first
            stats["goal_choice"] = "any (the nearest was not reached in half the budget)"
            budget = max(0.05, budget - (time.perf_counter() - began))
            self._margin = 0.0  # the search again: collision-free only
        return ompl_adapter.plan(
            problem, planner=self.planner, seed=seed, time_budget=budget, simplify=simplify
        )

    # -- problems --------------------------------------------------------------------
    def _joint_problem(
        self,
        arm: Arm,
        world: CollisionWorld,
        segment: Segment,
        q_start: np.ndarray,
        radii: np.ndarray,
    ) -> tuple[ompl_adapter.SamplingProblem | None, dict[str, Any]]:
        values = {b.variable: goal_value(b.goal) for b in segment.basics}
        try:
            candidates = arm.ik_branches(state_of(segment.space, values, trusted=False), q_start)
        except UnreachableError as exc:
            return None, {"goal_configurations": 0, "reason": str(exc)}
        if not candidates:
            return None, {
                "goal_configurations": 0,
                "reason": "the goal is reachable only outside the joint limits",
            }
        goals = _room_first(arm, [c.q for c in candidates if not world.in_collision(c.q)], q_start)
        info: dict[str, Any] = {
            "goal_configurations": len(goals),
            "goal_branches": len(candidates),
            "goal_q": [g.tolist() for g in goals] or [candidates[0].q.tolist()],
        }
        if not goals:
            info["reason"] = (
                f"all {len(candidates)} goal configurations collide; the first: "
                f"{_contact(world, candidates[0].q)}"
            )
            return None, info
        resolution = self.resolution
        info["clearance_margin"] = self._path_margin = self._clearance_margin(
            world, q_start, goals[0]
        )

        def valid(q: np.ndarray) -> bool:
            return self._clear(world, q)

        def motion(q1: np.ndarray, q2: np.ndarray) -> bool:
            if time.perf_counter() > self._deadline:
                return False
            return world.free_motion(q1, q2, resolution, self._margin)

        problem = ompl_adapter.SamplingProblem(
            components=[ompl_adapter.RealInterval(arm.lower.tolist(), arm.upper.tolist())],
            start=q_start,
            goals=goals,
            is_valid=valid,
            motion_is_valid=motion,
            before_simplifying=self._keep_margin,
        )
        return problem, info

    def _keep_margin_unless_longer(
        self, result: ompl_adapter.SamplingResult, stats: dict[str, Any]
    ) -> None:
        """Of the two simplifications of the search's path (OMPL's simplifier with the
        clearance margin, and with collision-free only), the one that keeps the margin
        unless it is longer than `MARGIN_COST` times the other: a detour the search took
        close to a body (a table under a narrow reach) is not lengthened for clearance."""
        tight = result.tight_path or result.path
        lengths = {"margin": _joint_length(result.path), "tight": _joint_length(tight)}
        stats["simplified_lengths"] = lengths
        if lengths["margin"] > MARGIN_COST * lengths["tight"]:
            result.path = tight
            self._margin = 0.0
            stats["clearance_margin_dropped"] = "the path that keeps it is longer"

    def _keep_margin(self) -> None:
        """From now on (the simplification and the spline) states and motions keep the
        path's clearance margin; the search itself needs only to be collision-free."""
        self._margin = self._path_margin

    def _clearance_margin(
        self, world: CollisionWorld, q_start: np.ndarray, q_goal: np.ndarray
    ) -> float:
        """[m] the clearance every state and motion that OMPL's simplifier and the spline
        accept must keep in joint space — they pull a path tight against the bodies the
        search went around (a constrained space's shortcuts keep the search's checks): the
        `safety_distance`, or less where the start or the nearest goal
        configuration is itself closer to a body (`MARGIN_SHARE` of theirs). The search
        itself is held to collision-free only (a passage may be narrower), and where its
        path comes closer the spline falls back to collision-free too."""
        if self.safety_distance <= 0.0 or not world.pairs:
            return 0.0
        ends = min(world.clearance(q_start), world.clearance(q_goal))
        return max(0.0, min(self.safety_distance, MARGIN_SHARE * ends))

    def _clear(self, world: CollisionWorld, q: np.ndarray) -> bool:
        """Whether q keeps the constrained search's clearance margin (no contact at 0)."""
        if self._margin > 0.0:
            return world.clearance(q) > self._margin
        return not world.in_collision(q)

    def _constrained_problem(
        self, arm: Arm, world: CollisionWorld, space: ConstrainedSpace, radii: np.ndarray
    ) -> tuple[ompl_adapter.SamplingProblem | None, dict[str, Any]]:
        goal = space.goal()  # the IK solution nearest the start
        info: dict[str, Any] = {"goal_configurations": 0}
        if goal is None:
            info["reason"] = "the goal state has no IK solution within the joint limits"
            return None, info
        goal_x, goal_q = goal
        if world.in_collision(goal_q):
            info["reason"] = f"the goal configuration collides: {_contact(world, goal_q)}"
            info["goal_q"] = [goal_q.tolist()]
            return None, info
        info["goal_configurations"] = 1
        info["goal_q"] = [goal_q.tolist()]
        # the configuration each search state was reached with (continuity, see rrt_space)
        reached: dict[bytes, np.ndarray] = {
            space.start.tobytes(): space.q_start,
            goal_x.tobytes(): goal_q,
        }

        def valid(x: np.ndarray) -> bool:
            q = reached.get(x.tobytes())
            if q is None:
                q = space.configuration(x)
            return q is not None and self._clear(world, q)

        def motion(x1: np.ndarray, x2: np.ndarray) -> bool:
            if time.perf_counter() > self._deadline:
                return False  # the budget is spent: let the search end
            points = self._track(space, world, radii, x1, x2, reached)
            return points is not None

        problem = ompl_adapter.SamplingProblem(
            components=space.components,
            start=space.start,
            goals=[goal_x],
            is_valid=valid,
            motion_is_valid=motion,
        )
        self._reached = reached
        return problem, info

    def _track(
        self,
        space: ConstrainedSpace,
        world: CollisionWorld | None,
        radii: np.ndarray,
        x1: np.ndarray,
        x2: np.ndarray,
        reached: dict[bytes, np.ndarray],
    ) -> list[tuple[np.ndarray, np.ndarray]] | None:
        """Configurations from x1 to x2, each the IK solution nearest the previous one and no
        more than `resolution` from it (point motion), or None if IK is lost, a step never
        gets that small (a jump: the map x → q is discontinuous there), the motion collides,
        or it arrives at x2 in another configuration than x2 was reached with before."""
        key1, key2 = x1.tobytes(), x2.tobytes()
        q1 = reached.get(key1)
        first_seen = q1 is None
        if q1 is None:
            # a new state (OMPL's goal tree checks motions from the new state to its node)
            q1 = space.configuration(x1)
            if q1 is None:
                return None
        walked = self._walk(space, world, x1, x2, q1)
        if walked is None:
            return None
        points, qa = walked
        known = reached.get(key2)
        if known is not None and float(np.max(np.abs(known - qa))) > 1e-6:
            return None  # x2 was reached in another configuration (another IK branch)
        if world is not None:  # record the configurations this motion gives its states
            if known is None:
                reached[key2] = qa
            if first_seen:
                reached[key1] = q1
        return points

    def _walk(
        self,
        space: ConstrainedSpace,
        world: CollisionWorld | None,
        x1: np.ndarray,
        x2: np.ndarray,
        q1: np.ndarray,
    ) -> tuple[list[tuple[np.ndarray, np.ndarray]], np.ndarray] | None:
        """The steps of `_track` from (x1, q1) to x2 — each halves until the point motion is
        within the resolution, then grows again — and the configuration it arrives in;
        None near a singularity, at a jump between IK branches, on a collision (with a
        `world`) or once the segment's time budget is spent."""
        points: list[tuple[np.ndarray, np.ndarray]] = []
        qa = q1
        keys_a = space.key_points(qa)
        fraction, step = 0.0, 1.0
        depth = 0
        while fraction < 1.0:
            if len(points) > _MAX_STEPS or step < _MIN_STEP:
                return None  # near a singularity, or a jump between IK branches
            if (
                world is not None
                and len(points) % _CLOCK_EVERY == 0
                and time.perf_counter() > self._deadline
            ):
                return None  # the budget is spent: the search reports failure in time
            target = min(1.0, fraction + step)
            xb = x2 if target >= 1.0 else space.interpolate(x1, x2, target)
            qb = space.configuration(xb, qa)
            keys_b = self._step_keys(space, qa, keys_a, qb)
            if keys_b is not None and qb is not None:  # keys only for a configuration
                if world is not None and not self._clear(world, qb):
                    return None
                points.append((xb, qb))
                # the next step: as long as this one would have moved the arm 90 % of the
                # resolution (the motion is locally smooth), at most twice this one
                moved = float(np.max(np.abs(keys_b - keys_a)))
                step *= min(2.0, 0.9 * self.resolution / moved) if moved > 0.0 else 2.0
                qa, keys_a, fraction = qb, keys_b, target
                depth = 0
                continue
            step *= 0.5
            depth += 1
            if depth >= _MAX_DEPTH:
                return None
        return points, qa

    def _step_keys(
        self,
        space: ConstrainedSpace,
        qa: np.ndarray,
        keys_a: np.ndarray,
        qb: np.ndarray | None,
    ) -> np.ndarray | None:
        """The key points of qb if qa → qb is one step (see `_close`), else None."""
        if qb is None or float(np.max(np.abs(qb - qa))) > _MAX_JOINT_STEP:
            return None
        keys_b = space.key_points(qb)
        if float(np.max(np.abs(keys_b - keys_a))) > self.resolution:
            return None
        return keys_b

    def _close(self, space: ConstrainedSpace, qa: np.ndarray, qb: np.ndarray) -> bool:
        """Whether two tracked configurations are one step apart: no joint moves more than
        _MAX_JOINT_STEP and no key point of the arm (elbow, wrist, hand, hand's end) more
        than `resolution`. (The executed trajectory is validated at the end with the
        validator's own, joint-space bound.)"""
        return self._step_keys(space, qa, space.key_points(qa), qb) is not None

    def _report(
        self, arm: Arm, world: CollisionWorld, trajectory: JointTrajectory
    ) -> ValidationReport:
        """The validator's report on `trajectory`: the one smoothing made already if it is
        that very trajectory (the A²ML path's, the constrained spline's), else a new one."""
        known = self._validated
        if known is not None and known[0] is trajectory:
            return known[1]
        return validate_trajectory(arm, world, trajectory)

    # -- post-processing ---------------------------------------------------------------
    def _bell_on_dense(
        self,
        arm: Arm,
        world: CollisionWorld,
        dense: _DensePath,
        space: ConstrainedSpace,
        nominal: float,
        stats: dict[str, Any],
    ) -> JointTrajectory | None:
        """A constrained path (its tracked configurations, no point more than `resolution`
        apart, each on the constraint) as the A²ML path through it if one passes
        (`_corridor_trajectory`), else timed with one bell within the velocity and
        acceleration limits on the cubic spline through them (`_constrained_spline`);
        None unless the result passes the validator (the caller then times the
        configurations as before)."""
        began = time.perf_counter()
        points = np.array(dense.q)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(points, axis=0), axis=1) > 1e-9])
        points = points[keep]
        if len(points) < 3 or dense.x is None:
            return None
        corridor = self._corridor_trajectory(
            arm,
            world,
            points[np.unique(np.linspace(0, len(points) - 1, CORRIDOR_POINTS).astype(int))],
            BoundedCheck(
                arm.lower,
                arm.upper,
                lambda q: self._clear(world, q),
                lambda states, stop: world.clear_along(states, self._margin, stop),
            ),
            world.motion_radii(),
            nominal,
            None,
            stats,
        )
        if corridor is not None:
            stats["smoothing"]["seconds"] = time.perf_counter() - began
            return corridor
        xs = [x for x, k in zip(dense.x, keep, strict=True) if k]
        return self._constrained_spline(arm, world, points, xs, space, nominal, stats, began)

    def _constrained_spline(
        self,
        arm: Arm,
        world: CollisionWorld,
        points: np.ndarray,
        xs: list[np.ndarray],
        space: ConstrainedSpace,
        nominal: float,
        stats: dict[str, Any],
        began: float,
    ) -> JointTrajectory | None:
        """The tracked configurations `points` (at the constrained coordinates `xs`) timed
        with one bell on the cubic spline through them (`path_timing.bell_timed`, knots at
        the square roots of the joint steps), each inner sample put back onto the
        constraint (`_onto_constraint`); None unless it passes the validator (stretched
        for the limits if need be)."""
        steps = np.sqrt(np.linalg.norm(np.diff(points, axis=0), axis=1))
        knots = np.concatenate([[0.0], np.cumsum(steps)])
        knots /= knots[-1]
        spline = CubicSpline(knots, points, axis=0)
        timing = bell_timed(arm, spline, nominal, self.dt, self.velocity_fraction)
        positions = _onto_constraint(space, xs, knots, timing)
        trajectory = JointTrajectory(timing.trajectory.t, positions, timing.trajectory.qd)
        report = validate_trajectory(arm, world, trajectory)
        stretch = stretched_for_limits(arm, world, trajectory, report)
        if stretch is not None:  # the spline's bell a little beyond a limit somewhere
            trajectory, report = stretch.trajectory, stretch.after
        ok = report.ok
        if ok:
            self._validated = (trajectory, report)
        stats["smoothing"] = {
            **stats.get("smoothing", {}),
            "spline": ok,
            "through": "the tracked configurations of the constrained path",
            "duration": trajectory.duration,
            "duration_bound": timing.bound if stretch is None else "stretched",
            "wrist_share": timing.wrist_share,
            "seconds": time.perf_counter() - began,
        }
        return trajectory if ok else None

    def _smooth_trajectory(
        self,
        arm: Arm,
        path: list[np.ndarray],
        problem: ompl_adapter.SamplingProblem,
        radii: np.ndarray,
        nominal: float,
        stats: dict[str, Any],
    ) -> JointTrajectory | None:
        """A joint-space path (OMPL-simplified) as a smooth spline timed with one bell within
        the velocity and acceleration limits (`path_timing`), or the A²ML path through it
        where that bell is not one per goal variable and an A²ML path passes; None when no
        spline through the path passes the state check and no A²ML path through the
        polyline does (the polyline is then timed as before)."""
        began = time.perf_counter()

        world = self._world
        # the joint limits tested for many states at once, then the search's own check
        # (the joint problem's is `_clear`: its margin, by conservative advancement along
        # a spline's states)
        valid = BoundedCheck(
            arm.lower,
            arm.upper,
            lambda q: bool(problem.is_valid(q)),
            lambda states, stop: world.clear_along(states, self._margin, stop),
        )
        spline = self._joint_spline(path, valid, radii, stats)
        if spline is None:
            stats["smoothing"] = {"spline": False}
            corridor = self._corridor_trajectory(
                arm, world, _polyline(path, CORRIDOR_POINTS), valid, radii, nominal, None, stats
            )
            stats["smoothing"]["seconds"] = time.perf_counter() - began
            return corridor
        timing = self._spline_bell(arm, spline, nominal, stats)
        peaks = bell_goal_peaks(arm, timing.trajectory, self._goal_variables)
        if all(p <= 1 for p in peaks.values()):  # human-like already: nothing to mend
            stats["smoothing"]["corridor"] = (
                "not needed: the spline's bell is one per goal variable"
            )
            stats["smoothing"]["goal_peaks"] = peaks
            stats["smoothing"]["seconds"] = time.perf_counter() - began
            return timing.trajectory
        stats["smoothing"]["spline_goal_peaks"] = peaks
        corridor = self._corridor_within_margin_or_not(
            arm,
            world,
            spline(np.linspace(0.0, 1.0, CORRIDOR_POINTS)),
            valid,
            radii,
            nominal,
            timing,
            stats,
        )
        stats["smoothing"]["seconds"] = time.perf_counter() - began
        return timing.trajectory if corridor is None else corridor

    def _corridor_within_margin_or_not(
        self,
        arm: Arm,
        world: CollisionWorld,
        corridor: np.ndarray,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        nominal: float,
        timing: BellTiming,
        stats: dict[str, Any],
    ) -> JointTrajectory | None:
        """The A²ML path through the corridor (`_corridor_trajectory`) with the clearance
        margin; where none passes, collision-free only (as `_joint_spline` does for the
        spline): a retreat starts against the board it leaves, and a straight variable
        comes closer than the margin there (Centauro's retreat from the high shelf of
        shelf_pick_place/swap, 'it fails the state check near s = 0.016'); or None."""
        chosen = self._corridor_trajectory(
            arm, world, corridor, valid, radii, nominal, timing, stats
        )
        margin = self._margin
        if chosen is not None or margin <= 0.0 or time.perf_counter() > self._deadline:
            return chosen
        with_margin = stats["smoothing"].get("corridor")
        self._margin = 0.0
        chosen = self._corridor_trajectory(
            arm, world, corridor, valid, radii, nominal, timing, stats
        )
        if chosen is None:
            self._margin = margin
            stats["smoothing"]["corridor"] = (
                f"{with_margin}; collision-free only: {stats['smoothing'].get('corridor')}"
            )
            return None
        stats["smoothing"]["corridor_margin_dropped"] = with_margin
        stats["clearance_margin_kept"] = False
        return chosen

    def _joint_spline(
        self,
        path: list[np.ndarray],
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        stats: dict[str, Any],
    ) -> CubicSpline | None:
        """The smooth spline through a joint-space path whose every piece passes `valid`
        (`path_timing.smooth_path`), with the clearance margin if one does, else
        collision-free only; None if none does."""
        spline = smooth_path(path, valid, radii, self.resolution)
        if spline is None and self._margin > 0.0:
            # the search's own path comes closer than the margin somewhere (a narrow
            # passage): a spline through it is held to collision-free only
            self._margin = 0.0
            spline = smooth_path(path, valid, radii, self.resolution)
        stats["clearance_margin_kept"] = self._margin > 0.0
        return spline

    def _spline_bell(
        self, arm: Arm, spline: CubicSpline, nominal: float, stats: dict[str, Any]
    ) -> BellTiming:
        """eq. 9's bell on a joint-space spline at the shortest duration within the limits
        (`path_timing.bell_timed`), described in `stats["smoothing"]`."""
        timing = bell_timed(arm, spline, nominal, self.dt, self.velocity_fraction)
        optimal = time_optimal_duration(arm, spline) if self.report_time_optimal else None
        stats["smoothing"] = {
            "spline": True,
            "duration": timing.duration,
            "duration_bound": timing.bound,
            "wrist_share": timing.wrist_share,
            "time_optimal_duration": optimal,
        }
        return timing

    def _corridor_trajectory(
        self,
        arm: Arm,
        world: CollisionWorld,
        corridor: np.ndarray,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        nominal: float,
        spline_timing: BellTiming | None,
        stats: dict[str, Any],
    ) -> JointTrajectory | None:
        """The A²ML path through the found corridor (`corridor_path`: the wrist follows it,
        the other goal variables move straight in step with it) timed with eq. 9's bell at
        the shortest duration within the limits, for the first of `CORRIDOR_TRIES` (then
        `TRACKED_TRIES`, if a try's IK walk failed) whose path passes the state check, gives
        every goal variable one bell, is at most `CORRIDOR_SLOWDOWN` slower than the
        spline's bell (`spline_timing`) and passes the validator (stretched for the limits
        if need be); None, with the reason in
        `stats["smoothing"]["corridor"]`, when no blend does or the segment's time budget
        runs out first (the spline's result is then kept: it is ready)."""
        smoothing = stats.setdefault("smoothing", {})
        tried: list[str] = []
        if time.perf_counter() > self._deadline:
            smoothing["corridor"] = "the found path (the segment's time budget is spent)"
            return None
        found = Corridor(arm, corridor)
        ends = (found.q[0], found.q[-1])  # the found path's: the next segment starts there
        bells = _CorridorBells(arm, nominal, self.dt, self.velocity_fraction, ends, spline_timing)
        built: dict[tuple[float, bool, bool], str] = {}  # acting options → first try's name
        for options in CORRIDOR_TRIES:
            if time.perf_counter() > self._deadline:
                tried.append("the segment's time budget is spent")
                break
            name = _try_name(*options)
            acting = acting_options(self._space, self._goal_variables, *options)
            if acting in built:  # e.g. no goal orientation: the same path as a try before
                tried.append(f"{name}: the same path as {built[acting]}")
                continue
            built[acting] = name
            chosen = self._corridor_try(arm, world, found, valid, radii, options, bells)
            if not isinstance(chosen, str):
                return _chosen(smoothing, name, chosen, tried)
            tried.append(f"{name}: {chosen}")
        walks_failed = any(_no_walk(reason) for reason in tried)
        for options in TRACKED_TRIES if walks_failed else ():
            if time.perf_counter() > self._deadline:
                break
            name = _try_name(*options) + ", tracked by differential IK"
            chosen = self._corridor_try(arm, world, found, valid, radii, options, bells, True)
            if not isinstance(chosen, str):
                return _chosen(smoothing, name, chosen, tried)
            tried.append(f"{name}: {chosen}")
        via = self._via_trajectory(arm, world, found, valid, radii, bells, tried, smoothing)
        if via is not None:
            return via
        smoothing["corridor"] = "the found path (" + "; ".join(tried) + ")"
        return None

    def through_path(
        self,
        arm: Arm,
        world: CollisionWorld,
        segment: Segment,
        reference: JointTrajectory,
        time_budget: float,
    ) -> tuple[JointTrajectory | None, dict[str, Any]]:
        """The segment's A²ML path through another solver's collision-free motion
        `reference` — a QP's whose goal variables progress unevenly — made as this solver
        makes one through its own found path (`_corridor_trajectory`: the wrist follows the
        path, the other goal variables move straight in step with it, via states where one
        movement does not pass; a wrist the segment holds is checked for one bell too, and
        if no path passes so, not), from the same start to the same end, validated, at most
        `CORRIDOR_SLOWDOWN` times as long as `reference` and its joints travelling at most
        `VIA_DETOUR` times as far, within `time_budget` [s]; or None. And its description
        (`stats["smoothing"]`: how it was built, or why none passed: "refused")."""
        started = time.perf_counter()
        self._begin(world, segment, started + time_budget)
        goals = self._goal_variables
        radii = world.motion_radii()

        def valid(q: np.ndarray) -> bool:
            return arm.within_limits(q) and not world.in_collision(q)

        corridor = _polyline(list(np.asarray(reference.q, dtype=float)), CORRIDOR_POINTS)
        nominal = float(segment.duration)  # type: ignore[arg-type]  # complete: a number
        checks = [[*goals, StateVariable.P_W], goals] if StateVariable.P_W not in goals else [goals]
        refused: list[str] = []
        for checked in checks:  # a held wrist's one bell checked too, then not
            self._goal_variables = checked
            stats: dict[str, Any] = {"smoothing": {"spline": False}}
            trajectory = self._corridor_trajectory(
                arm, world, corridor, valid, radii, nominal, None, stats
            )
            smoothing: dict[str, Any] = stats["smoothing"]
            if trajectory is not None or time.perf_counter() > self._deadline:
                break
            refused.append(str(smoothing.get("corridor")))
        smoothing["seconds"] = time.perf_counter() - started
        if trajectory is None:
            smoothing["refused"] = "; ".join(refused)
            return None, smoothing
        if refused:
            smoothing["refused_with_the_wrist_checked"] = refused[0]
        why = _longer_than(trajectory, reference)
        if why is not None:
            smoothing["refused"] = why
            return None, smoothing
        return trajectory, smoothing

    def _via_trajectory(
        self,
        arm: Arm,
        world: CollisionWorld,
        found: Corridor,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        bells: _CorridorBells,
        tried: list[str],
        smoothing: dict[str, Any],
    ) -> JointTrajectory | None:
        """The A²ML path through `found` in movements rest to rest through via states of
        the corridor (`via_path`), where every whole-corridor try failed (`tried`, the
        reasons; the corridor is split first at its turn where a try tracked past the IK
        walk's failure failed by peaks only, and if that via path is refused, at the first
        walk failure's s; else `via_path` splits at the corridor's turn; where those are
        refused, once more by `via_path.AT_CROSSINGS`, whatever s the walk named): validated
        (stretched for the limits if need be), at most `CORRIDOR_SLOWDOWN` slower in all than
        the spline's bell (`bells.spline_timing`), and described in `smoothing` (its "via":
        the via states' times and s, the number of movements); None, the reason appended to
        `tried`, when no split passes or the time budget is spent."""
        if not tried or time.perf_counter() > self._deadline:
            return None
        refused: list[str] = []
        reasons: list[str] = []
        for at_turn, reason in _split_reasons(tried):
            if reason in reasons:
                continue  # the same splits as a try before
            reasons.append(reason)
            self._split_at_turn = at_turn
            chosen = self._via_checked(arm, world, found, valid, radii, bells, reason)
            if isinstance(chosen, str):
                refused.append(chosen)
                if time.perf_counter() > self._deadline:
                    break
                continue
            trajectory, path, times, stretched = chosen
            _via_chosen(smoothing, found, path, trajectory, times, tried + refused)
            smoothing["duration_bound"] = "stretched" if stretched else "each movement's"
            return trajectory
        tried.extend(f"via states: {r}" for r in dict.fromkeys(refused))
        return None

    def _via_checked(
        self,
        arm: Arm,
        world: CollisionWorld,
        found: Corridor,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        bells: _CorridorBells,
        reason: str,
    ) -> tuple[JointTrajectory, ViaPath, list[float], bool] | str:
        """`_via_trajectory`'s via path split first by `reason`, its trajectory, the via
        states' times and whether it was stretched, validated and kept as validated; or
        why it is refused."""
        path = via_path(arm, found, lambda part: self._part_path(arm, part, valid, radii), reason)
        if isinstance(path, str):
            return path
        trajectory, times = via_trajectory(arm, found, path, self.dt, self.velocity_fraction)
        slow = bells.spline_timing
        if slow is not None and trajectory.duration > CORRIDOR_SLOWDOWN * slow.duration:
            return f"{trajectory.duration:.2f} s against the spline's {slow.duration:.2f} s"
        travel = joint_travel(trajectory)
        smooth = None if slow is None else joint_travel(slow.trajectory)
        if smooth is not None and travel > VIA_DETOUR * smooth:
            return f"the joints travel {travel:.2f} rad, {smooth:.2f} smoothed"
        thrashing = _thrashing_unlike(trajectory, None if slow is None else slow.trajectory)
        if thrashing is not None:
            return thrashing
        report = validate_trajectory(arm, world, trajectory)
        stretch = stretched_for_limits(arm, world, trajectory, report)
        if stretch is not None:
            trajectory, report = stretch.trajectory, stretch.after
            times = [stretch.factor * t for t in times]  # the movements start at t = 0
        if not report.ok:
            return str(report.first_violation)
        self._validated = (trajectory, report)
        return trajectory, path, times, stretch is not None

    def _part_path(
        self,
        arm: Arm,
        part: Corridor,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
    ) -> CorridorPath | str:
        """One part's A²ML path for `_via_trajectory` (no duration test: a part is timed
        alone): the first of `_part_tries` whose goal variables and wrist also have one
        peak each when the part is timed as its movement (`via_path.timed_peaks`); or the
        reason of the last refused."""
        built = self._part_tries(arm, part, valid, radii)
        if isinstance(built, str):
            return built
        symbols = [v.symbol for v in dict.fromkeys([*self._goal_variables, StateVariable.P_W])]
        timed = timed_peaks(arm, part, built, symbols, self.dt, self.velocity_fraction)
        if any(p > 1 for p in timed.values()):
            return f"peaks when timed {timed}"
        return built

    def _part_tries(
        self,
        arm: Arm,
        part: Corridor,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
    ) -> CorridorPath | str:
        """The straight A²ML path of a part, then, as `PART_TRIES` says, tracked by
        differential IK where the IK walk failed, else the orientations at their own rate;
        or the straight one's reason."""
        first = self._part_try(arm, part, valid, radii, (0.0, False, False), False)
        if not isinstance(first, str):
            return first
        walk_failed = _no_walk(first)
        options = (0.0, False, not walk_failed)
        if not walk_failed and acting_options(
            self._space, self._goal_variables, *options
        ) == acting_options(self._space, self._goal_variables, 0.0, False, False):
            return first  # no goal orientation: the same path as the straight one
        second = self._part_try(arm, part, valid, radii, options, walk_failed)
        if isinstance(second, str):  # split where the walk failed, or where tracking passed it
            at_turn = self._split_at_turn and walk_failed and _tracked_too_many_peaks(second)
            return second if at_turn else first
        return second

    def _part_try(
        self,
        arm: Arm,
        part: Corridor,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        options: tuple[float, bool, bool],
        tracked: bool,
    ) -> CorridorPath | str:
        return corridor_path(
            arm,
            self._space,
            self._goal_variables,
            part,
            valid,
            radii,
            self.resolution,
            *options,
            deadline=self._deadline,
            tracked=tracked,
        )

    def _corridor_try(
        self,
        arm: Arm,
        world: CollisionWorld,
        found: Corridor,
        valid: Callable[[np.ndarray], bool],
        radii: np.ndarray,
        options: tuple[float, bool, bool],
        bells: _CorridorBells,
        tracked: bool = False,
    ) -> _CorridorChoice | str:
        """One try of `_corridor_trajectory`: the A²ML path with the (blend, wrist_joints,
        own_rate) `options` (by differential IK if `tracked`), its bell, validated
        (stretched for the limits if need be) and kept as validated; or why it is refused."""
        blend, wrist_joints, own_rate = options
        path = corridor_path(
            arm,
            self._space,
            self._goal_variables,
            found,
            valid,
            radii,
            self.resolution,
            blend,
            wrist_joints,
            own_rate,
            bells.too_slow,
            self._deadline,
            tracked=tracked,
        )
        if isinstance(path, str):
            return path
        timing = bells.of(path.spline)
        trajectory = timing.trajectory
        report = validate_trajectory(arm, world, trajectory)
        stretch = stretched_for_limits(arm, world, trajectory, report)
        if stretch is not None:
            trajectory, report = stretch.trajectory, stretch.after
        if not report.ok:
            return str(report.first_violation)
        self._validated = (trajectory, report)
        bound = timing.bound if stretch is None else "stretched"
        return _CorridorChoice(trajectory, bound, path.peaks)

    def joint_path_trajectory(
        self, arm: Arm, world: CollisionWorld, waypoints: list[np.ndarray], duration: float = 0.0
    ) -> JointTrajectory:
        """A joint-space waypoint path as this solver turns its own into a trajectory:
        straight joint motions made dense at `resolution`, time-parameterised (eq. 9's
        profile, at least `duration` [s], velocity limits respected). For validating
        other planners' paths the same way (benchmarks/rrt_segment.py)."""
        path = [np.asarray(w, dtype=float) for w in waypoints]
        dense = self._dense(path, None, world.motion_radii(), path[0])
        return self._time_parameterise(arm, dense, None, duration)

    def _dense(
        self,
        path: list[np.ndarray],
        space: ConstrainedSpace | None,
        radii: np.ndarray,
        q_start: np.ndarray,
    ) -> _DensePath:
        if space is None:
            qs = [np.asarray(path[0])]
            for a, b in itertools.pairwise(path):
                steps = max(1, math.ceil(float(radii @ np.abs(b - a)) / self.resolution))
                qs.extend(a + (k / steps) * (b - a) for k in range(1, steps + 1))
            return _DensePath(qs, None)
        # follow each waypoint-to-waypoint motion as it was validated: from the configuration
        # the search reached its first waypoint with (the goal tree validated its motions
        # backwards, so try that direction too)
        reached = self._reached
        xs = [np.asarray(path[0])]
        qs = [q_start]
        for a, b in itertools.pairwise(path):
            anchors = {a.tobytes(): qs[-1]}
            if b.tobytes() in reached:
                anchors[b.tobytes()] = reached[b.tobytes()]
            points = self._track(space, None, radii, a, b, anchors)
            if points is None and b.tobytes() in reached:
                backwards = self._track(
                    space,
                    None,
                    radii,
                    b,
                    a,
                    {b.tobytes(): reached[b.tobytes()], a.tobytes(): qs[-1]},
                )
                if backwards is not None:
                    points = [(x, q) for x, q in reversed(backwards[:-1])] + [
                        (b, reached[b.tobytes()])
                    ]
            if points is None:
                raise A2mlError("internal error: a validated motion failed to densify")
            for x, q in points:
                xs.append(x)
                qs.append(q)
        return _DensePath(qs, xs)

    def _time_parameterise(
        self, arm: Arm, dense: _DensePath, space: ConstrainedSpace | None, nominal: float
    ) -> JointTrajectory:
        qs = np.array(dense.q)
        steps = np.diff(qs, axis=0)
        lengths = np.linalg.norm(steps, axis=1)
        keep = np.concatenate([[True], lengths > 1e-12])
        qs, xs = (
            qs[keep],
            ([x for x, k in zip(dense.x, keep, strict=True) if k] if dense.x else None),
        )
        steps = np.diff(qs, axis=0)
        lengths = np.linalg.norm(steps, axis=1)
        total = float(np.sum(lengths))
        if total <= 1e-12:
            return JointTrajectory.stationary(qs[0])
        cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        ratios = np.max(np.abs(steps) / lengths[:, None], axis=0)  # max |dq_i/ds|
        limit = arm.velocity_limit * self.velocity_fraction
        duration = max(nominal, 2.0 * total * float(np.max(ratios / limit)), 4 * self.dt)
        for _ in range(8):
            trajectory = self._sample(qs, xs, cumulative, total, duration, space)
            worst = float(np.max(_max_rates(trajectory) / arm.velocity_limit))
            if worst <= self.velocity_fraction + 1e-9:
                return trajectory
            duration *= worst / self.velocity_fraction * 1.02
        return trajectory

    def _sample(
        self,
        qs: np.ndarray,
        xs: list[np.ndarray] | None,
        cumulative: np.ndarray,
        total: float,
        duration: float,
        space: ConstrainedSpace | None,
    ) -> JointTrajectory:
        count = max(2, math.ceil(duration / self.dt) + 1)
        times = np.linspace(0.0, duration, count)
        sigma, _ = progress(times, duration)
        arc = sigma * total
        index = np.clip(np.searchsorted(cumulative, arc, side="right") - 1, 0, len(qs) - 2)
        fraction = (arc - cumulative[index]) / (cumulative[index + 1] - cumulative[index])
        positions = qs[index] + fraction[:, None] * (qs[index + 1] - qs[index])
        if space is not None and xs is not None:
            for j in range(1, count - 1):
                k = int(index[j])
                x = space.interpolate(xs[k], xs[k + 1], float(fraction[j]))
                q = space.configuration(x, qs[k])
                if q is not None and float(np.max(np.abs(q - positions[j]))) < 0.05:
                    positions[j] = q  # exactly on the constraint
        positions[0], positions[-1] = qs[0], qs[-1]
        # monotone cubic slopes (PCHIP): between two samples the Hermite curve stays between
        # their values, so no joint overshoots a limit that the samples respect
        velocities = PchipInterpolator(times, positions, axis=0).derivative()(times)
        velocities[0] = velocities[-1] = 0.0
        return JointTrajectory(times, positions, velocities)

    def _residuals(
        self, arm: Arm, segment: Segment, space: ConstrainedSpace | None, q_final: np.ndarray
    ) -> dict[str, float]:
        target = {b.variable: goal_value(b.goal) for b in segment.basics if b.goal is not None}
        return residuals(target, state_values(arm, q_final))
