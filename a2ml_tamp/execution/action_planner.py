"""One action, end to end: GC(A), PC(A) → segments → a solver per segment → +Tr blending →
one validated joint trajectory (sec. 5.2–5.3, App. A).

Solver per segment ("auto"): the QP (eq. 7) for a segment with a path-constrained
primitive — a held ('void') variable counts — and the RRT for an all-goal segment, as
sec. 5.3 suggests; when the first choice does not reach the segment's end (the QP stalls
against an obstacle, the RRT finds no path), the other is tried with the time left (sec.
6.2: each has its strength). "qp" or "rrt" forces one, for the whole action or per segment
(a sequence of names).

Each segment starts where the previous one ended, at rest; consecutive segments are then
joined by eq. A.1 over their overlap (`Action.overlap`), and the blended trajectory is
validated; if a blend would break a limit or collide, that transition falls back to the
sequential join. Nothing is called solved unless the whole trajectory passes the validator.
"""

from __future__ import annotations

import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.registry import automatic_order, get_solver
from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, renamed_timeout
from a2ml_tamp.decompose.decomposition import Decomposition, decompose
from a2ml_tamp.errors import A2mlError, InputError, Location
from a2ml_tamp.language import (
    Action,
    GoalConstraint,
    PathConstraint,
    Primitive,
    Segment,
    blend,
    parse,
    to_text,
)
from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.motion.solver_names import AUTO, BACKENDS
from a2ml_tamp.motion.timing import initial_state, segment_duration
from a2ml_tamp.motion.values import goal_domain_faults
from a2ml_tamp.scene import CollisionWorld, ValidationReport, validate_trajectory
from a2ml_tamp.scene.validate import stretched_for_limits
from a2ml_tamp.trajectory import JointTrajectory

BLOCKING_DISTANCE = 0.02  # [m] scene bodies this close to a stalled arm count as blocking it
SOFT_HOLD_WEIGHT = 0.05  # QP weight of a soft hold: below a goal's weight even at its dip
SLOWED_PEAK = 0.95  # a trajectory slowed down for its velocity limits peaks at this fraction
RESEED = 7919  # seed step between the decompositions of one action
MIN_RETRY_TIME = 1.0  # [s] left in the budget for another decomposition to be tried
OPTIMISED_TYPES = frozenset(
    {ActionType.III, ActionType.IV, ActionType.V, ActionType.VI, ActionType.VII}
)  # the types whose goal values the seeded optimisers compute


@dataclass(frozen=True, eq=False)
class SegmentRecord:
    """How one segment was solved: the segment with its T, its notation, the solver that
    produced the trajectory, every attempt (solver, status, its reason in full), and its times
    in the action."""

    index: int
    segment: Segment
    text: str
    backend: str
    result: SegmentResult
    attempts: tuple[tuple[str, str, str], ...]
    t_start: float
    t_end: float


@dataclass(frozen=True, eq=False)
class ActionResult:
    """The outcome of one action. `status`: "solved", "geometric_failure" or "timeout";
    `cause` (failures): "unreachable", "limits", "collision", "blocked", "not_found",
    "stalled", "unsafe" or "timeout"; `blocking`: scene bodies that stopped the motion."""

    status: str
    decomposition: Decomposition
    segments: tuple[SegmentRecord, ...]
    trajectory: JointTrajectory
    validation: ValidationReport | None
    message: str = ""
    cause: str | None = None
    blocking: tuple[str, ...] = ()
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "solved"

    @property
    def q_final(self) -> np.ndarray:
        return self.trajectory.q[-1]

    @property
    def a2ml(self) -> str:
        """The executed action in A²ML notation (segments with every parameter)."""
        if not self.segments:
            return ""
        overlaps = [
            max(0.0, self.segments[i].t_end - self.segments[i + 1].t_start)
            for i in range(len(self.segments) - 1)
        ]
        return to_text(Action(tuple(r.segment for r in self.segments), tuple(overlaps)))


_CONSTRAINTS = re.compile(
    r"^\s*GC(?:\(A\))?\s*[:=]\s*(?P<gc>.*?)\s*(?:[;\n]\s*PC(?:\(A\))?\s*[:=]\s*(?P<pc>.*?))?\s*$",
    re.DOTALL,
)


def parse_constraints(text: str, source: str = "<action>") -> tuple[GoalConstraint, PathConstraint]:
    """`GC(A) = {…}; PC(A) = {…}` (either label may be `GC:`/`PC:`; PC may be left out)."""
    match = _CONSTRAINTS.match(text)
    if match is None:
        raise InputError("an action is written 'GC(A) = {…}; PC(A) = {…}'", Location(source, 1, 1))
    gc_text = match.group("gc")
    pc_text = match.group("pc")
    goal = (
        parse(gc_text, source=source, start="goal_constraint")
        if gc_text.strip() != "void"
        else GoalConstraint()
    )
    path = PathConstraint()
    if pc_text is not None and pc_text.strip() != "void":
        path = parse(pc_text, source=source, start="path_constraint")
    return goal, path


def _on_target(result: SegmentResult, segment: Segment, soft: frozenset[Any]) -> bool:
    """Whether the segment's goals and user paths (all but its soft holds) end within the
    solver's tolerances."""
    tolerances = result.stats.get("tolerances", {"position": 1e-3, "angle": 1e-2})
    for basic in segment.basics:
        if basic.variable in soft:
            continue
        limit = tolerances["position"] if basic.variable.symbol == "Pw" else tolerances["angle"]
        if result.residuals.get(basic.variable.symbol, 0.0) > limit:
            return False
    return True


def _accept_soft_holds(
    result: SegmentResult, segment: Segment, soft: frozenset[Any]
) -> SegmentResult:
    """A stalled QP segment whose goals and user paths are all met is accomplished: only
    its soft holds (the decomposition's "keep the rest") gave way (see Decomposition)."""
    if result.status is not SegmentStatus.STALLED or not soft or result.backend != "qp":
        return result
    if not _on_target(result, segment, soft):
        return result
    drift = ", ".join(
        f"{v.symbol} {result.residuals.get(v.symbol, 0.0):.3g}"
        for v in sorted(soft, key=lambda v: v.symbol)
    )
    return replace(
        result,
        status=SegmentStatus.REACHED,
        message=f"reached; the soft holds gave way ({drift})",
    )


def _slowed_down(
    arm: Arm,
    world: CollisionWorld,
    result: SegmentResult,
    segment: Segment,
    soft: frozenset[Any],
) -> SegmentResult:
    """An unsafe segment result whose only faults are joint velocity, acceleration (or jerk)
    excesses — timing faults, not geometric ones — stretched in time
    (`stretched_for_limits`: the same path, every ratio brought to SLOWED_PEAK of its
    limit), validated again and reported (message and `stats["stretched_by"]`). Any other
    fault, or an end off the segment's target, leaves the result as it was."""
    trajectory = result.trajectory
    if result.status is not SegmentStatus.UNSAFE or len(trajectory) < 2:
        return result
    if not _on_target(result, segment, soft):
        return result
    report = validate_trajectory(arm, world, trajectory)
    stretch = stretched_for_limits(arm, world, trajectory, report, SLOWED_PEAK)
    if stretch is None:
        return result
    return replace(
        result,
        status=SegmentStatus.REACHED,
        trajectory=stretch.trajectory,
        message=f"{result.message}; {stretch.describe()}",
        stats={**result.stats, "stretched_by": stretch.factor},
    )


THRASHING_FACTOR = 5.0
"""A segment whose joint path ∫|q̇|dt is longer than THRASHING_FACTOR × its straight joint
distance |q_end − q_start| + THRASHING_SLACK is thrashing: not reached, whatever its end."""
THRASHING_SLACK = 1.0  # [rad]
WRIST_DETOUR_FACTOR = 4.0
"""… and so is one whose wrist travels more than WRIST_DETOUR_FACTOR × its displacement +
WRIST_DETOUR_SLACK (the room an obstacle detour may take)."""
WRIST_DETOUR_SLACK = 0.3  # [m]
THRASHING_RESEARCHES = 2
"""Further searches (other seeds) a sampling backend gets after a thrashing path."""


def path_lengths(arm: Arm, trajectory: JointTrajectory) -> dict[str, float]:
    """The joint path ∫|q̇|dt [rad] (the trapezoid rule on the samples' velocities), the
    straight joint distance [rad], the wrist's path and displacement [m] (FK at the samples)."""
    t, q, qd = trajectory.t, trajectory.q, trajectory.qd
    joint = float(np.trapezoid(np.linalg.norm(qd, axis=1), t)) if len(t) > 1 else 0.0
    wrist = np.array([arm.pose(qi).P_w for qi in q])
    return {
        "joint_path": joint,
        "joint_straight": float(np.linalg.norm(q[-1] - q[0])),
        "wrist_path": float(np.sum(np.linalg.norm(np.diff(wrist, axis=0), axis=1))),
        "wrist_displacement": float(np.linalg.norm(wrist[-1] - wrist[0])),
    }


def _not_thrashing(arm: Arm, world: CollisionWorld, result: SegmentResult) -> SegmentResult:
    """A reached segment whose joints or wrist travel absurdly far for where it goes
    (THRASHING_FACTOR, WRIST_DETOUR_FACTOR) is not reached: THRASHING, with the lengths."""
    if not result.done or len(result.trajectory) < 2:
        return result
    lengths = path_lengths(arm, result.trajectory)
    joint_bound = THRASHING_FACTOR * lengths["joint_straight"] + THRASHING_SLACK
    wrist_bound = WRIST_DETOUR_FACTOR * lengths["wrist_displacement"] + WRIST_DETOUR_SLACK
    faults = []
    if lengths["joint_path"] > joint_bound:
        faults.append(
            f"the joints travel {lengths['joint_path']:.2f} rad for a straight joint distance "
            f"of {lengths['joint_straight']:.2f} rad (more than {THRASHING_FACTOR:g} × it + "
            f"{THRASHING_SLACK:g} rad)"
        )
    if lengths["wrist_path"] > wrist_bound:
        faults.append(
            f"the wrist travels {lengths['wrist_path']:.2f} m for a displacement of "
            f"{lengths['wrist_displacement']:.3f} m (more than {WRIST_DETOUR_FACTOR:g} × it + "
            f"{WRIST_DETOUR_SLACK:g} m)"
        )
    if not faults:
        return result
    return replace(
        result,
        status=SegmentStatus.THRASHING,
        message=f"thrashing: {'; '.join(faults)} ({result.message})",
        stats={**result.stats, "path_lengths": lengths},
    )


def _on_target_or_stalled(
    result: SegmentResult, segment: Segment, soft: frozenset[Any]
) -> SegmentResult:
    """A REACHED result whose goals or user paths end above the solver's tolerances is not
    reached (whatever the solver said): STALLED, with the residuals."""
    if not result.reached or _on_target(result, segment, soft):
        return result
    text = ", ".join(f"{name} {value:.3g}" for name, value in sorted(result.residuals.items()))
    return replace(
        result,
        status=SegmentStatus.STALLED,
        message=f"residuals above tolerance ({text}): not reached ({result.message})",
    )


def _relax_soft_holds(
    arm: Arm,
    world: CollisionWorld,
    segment: Segment,
    soft: frozenset[Any],
    q: np.ndarray,
    safety_distance: float,
) -> Segment | None:
    """The segment for a sampling planner with its soft holds given way: they become goals
    at the completion of the segment's goals nearest (in joint space) the start — what the
    QP's low weights do. None when there is no such completion (or nothing to relax)."""
    from a2ml_tamp.decompose.decomposition import _goal_primitive
    from a2ml_tamp.decompose.optimizers import ConfigurationSearch, nearest_completion
    from a2ml_tamp.language import Kind, Primitive
    from a2ml_tamp.motion.values import goal_values

    goals = [b for b in segment.basics if b.kind is Kind.GOAL]
    held = [b for b in segment.basics if b.variable in soft]
    others = [b for b in segment.basics if b not in goals and b not in held]
    if not goals or not held or others:
        return None
    search = ConfigurationSearch(arm, world.clearance, safety_distance, q)
    completion = nearest_completion(
        arm, goal_values(Primitive(tuple(goals))), segment.space, q, search
    )
    if not completion.feasible:
        return None
    rest = _goal_primitive(dict(completion.values)).with_duration(segment.duration)
    return Segment(Primitive(tuple(goals)), rest)


def _blocking(world: CollisionWorld, q: np.ndarray) -> tuple[str, ...]:
    """Scene bodies (obstacles, objects) closer than BLOCKING_DISTANCE to the arm or to what
    it holds, nearest first."""
    distances = world.distances(q)
    scene_names = {body.name for body in world.scene.bodies}
    near = sorted(
        (float(d), pair.other_body)
        for d, pair in zip(distances.distance, distances.pairs, strict=True)
        if pair.kind in ("obstacle", "object", "held") and d < BLOCKING_DISTANCE
    )
    names: list[str] = []
    for _, name in near:
        if name not in names and name in scene_names:
            names.append(name)
    return tuple(names)


def plan_action(
    arm: Arm,
    world: CollisionWorld,
    q_start: np.ndarray,
    action: str | Action | Segment | None = None,
    *,
    goal: GoalConstraint | str | None = None,
    path: PathConstraint | str | None = None,
    backend: str | Sequence[str] = "auto",
    timeout_s: float = DEFAULT_TIMEOUT_S,
    seed: int = 0,
    safety_distance: float = 0.01,
    solver_options: dict[str, dict[str, Any]] | None = None,
    decomposition: Decomposition | None = None,
    segment_budget: float = 8.0,
    decomposition_attempts: int = 3,
    time_budget: float | None = None,
) -> ActionResult:
    """Plan one action from `q_start` in `world`.

    Give the action as `goal`/`path` constraints (objects or A²ML text), as one text
    `"GC(A) = {…}; PC(A) = {…}"`, or as explicit segments (an Action or Segment, or their
    text, every parameter known but T). Returns an ActionResult; planning failures are
    results, bad input raises InputError / LanguageRuleError. Each solver attempt on a
    segment gets at most `segment_budget` seconds of the overall `timeout_s` (`time_budget`:
    its former name, deprecated).

    The goal values of types III–VII come from the seeded searches of Opt1, Opt2 and G4
    (`a2ml_tamp.decompose`): one seed's values can be a poor choice (a completion against
    a joint limit, a configuration the next segment cannot leave) where another's are
    not. When such an action cannot be refined (a solver's search budget spent counts),
    it is decomposed again with another seed, up to `decomposition_attempts`
    decompositions in all, while the overall time budget lasts (`timings["decompositions"]`
    counts them). Types I and II compute nothing and an explicit `decomposition` is taken
    as given: they get one attempt.
    """
    timeout_s = renamed_timeout(timeout_s, time_budget, "time_budget", "plan_action")
    started = time.perf_counter()
    deadline = started + timeout_s
    q_start = np.asarray(q_start, dtype=float)
    given = decomposition is not None
    attempts = 1 if given else max(1, int(decomposition_attempts))
    decomposing = 0.0
    result: ActionResult | None = None
    failures: list[str] = []
    for attempt in range(attempts):
        attempt_seed = seed + attempt * RESEED
        begun = time.perf_counter()
        if not given:
            decomposition = _decomposition(
                arm, world, q_start, action, goal, path, attempt_seed, safety_distance
            )
        assert decomposition is not None
        refused, computed = _out_of_domain(arm, decomposition)
        if refused is not None:
            decomposing += time.perf_counter() - begun
            result = replace(
                refused,
                timings={"decomposition_s": decomposing, "decompositions": float(attempt + 1)},
            )
            if not computed or given:
                return result  # GC(A) itself asks for it: no decomposition can help
            failures.append(f"decomposition {attempt + 1} (seed {attempt_seed}): {refused.message}")
            continue  # a computed goal value out of its domain: decompose again
        decomposing += time.perf_counter() - begun
        timings = {"decomposition_s": decomposing, "decompositions": float(attempt + 1)}
        result = _refine(
            arm,
            world,
            q_start,
            decomposition,
            backend,
            deadline,
            attempt_seed,
            safety_distance,
            solver_options or {},
            segment_budget,
            started,
            timings,
        )
        if not result.ok:
            failures.append(f"decomposition {attempt + 1} (seed {attempt_seed}): {result.message}")
        if (
            result.ok
            or decomposition.type not in OPTIMISED_TYPES
            or deadline - time.perf_counter() < MIN_RETRY_TIME
        ):
            break
    assert result is not None
    if result.ok or attempts == 1 or result.timings.get("decompositions", 1.0) == 1.0:
        return result
    count = int(result.timings["decompositions"])
    return replace(result, message=f"after {count} decompositions: " + " | ".join(failures))


def _out_of_domain(arm: Arm, decomposition: Decomposition) -> tuple[ActionResult | None, bool]:
    """The action refused before any motion when a goal value lies outside its variable's
    domain (`goal_domain_faults`), and whether the value was computed by the decomposition
    for its segments (True: another decomposition may do better) rather than given in GC(A)
    or in explicit segments (False). (None, False) when every goal value is in its domain."""
    faults = goal_domain_faults(arm, (decomposition.goal.primary, decomposition.goal.secondary))
    computed = False
    if not faults and decomposition.action is not None:
        primitives: list[Primitive | None] = []
        for segment in decomposition.action.segments:
            primitives += [segment.primitive, segment.complement]
        faults = goal_domain_faults(arm, tuple(primitives))
        computed = decomposition.type is not ActionType.I
    if not faults:
        return None, False
    refused = ActionResult(
        "geometric_failure",
        decomposition,
        (),
        JointTrajectory.stationary(np.zeros(7)),
        None,
        message=f"refused: {'; '.join(faults)}",
        cause="unreachable",
    )
    return refused, computed


def _refine(
    arm: Arm,
    world: CollisionWorld,
    q_start: np.ndarray,
    decomposition: Decomposition,
    backend: str | Sequence[str],
    deadline: float,
    seed: int,
    safety_distance: float,
    options: dict[str, dict[str, Any]],
    segment_budget: float,
    started: float,
    timings: dict[str, float],
) -> ActionResult:
    """One decomposition's segments solved, joined and validated (see `plan_action`)."""
    if not decomposition.feasible or decomposition.action is None:
        timings["total_s"] = time.perf_counter() - started
        return ActionResult(
            "geometric_failure",
            decomposition,
            (),
            JointTrajectory.stationary(q_start),
            None,
            message=decomposition.reasons.get("cause", "the action cannot be decomposed"),
            cause=decomposition.reasons.get("kind", "unreachable"),
            timings=timings,
        )
    segments = decomposition.action.segments
    backends = _backends(backend, len(segments))
    solvers: dict[str, Any] = {}

    def solver(name: str, soft: frozenset[Any]) -> Any:
        key = (name, soft)
        if key not in solvers:
            settings = dict(options.get(name, {}))
            if name == "qp" and soft:
                weights = dict(settings.get("weights", {}))
                variables = dict(weights.get("variables", {}))
                variables.update({v.symbol: SOFT_HOLD_WEIGHT for v in soft})
                weights["variables"] = variables
                settings["weights"] = weights
            solvers[key] = get_solver(name, **settings)
        return solvers[key]

    records: list[SegmentRecord] = []
    pieces: list[JointTrajectory] = []
    q = q_start
    clock = 0.0
    for index, (segment, choice) in enumerate(zip(segments, backends, strict=True)):
        timed = segment.with_duration(segment_duration(segment, initial_state(arm, q)))
        soft = decomposition.soft_hold(index)
        order = [choice]
        if choice == AUTO:
            order = automatic_order(timed, lambda name, soft=soft: solver(name, soft))
        attempts: list[tuple[str, str, str]] = []
        result: SegmentResult | None = None
        used = order[0]
        soft_path = decomposition.soft_path and index == 0
        tries = [(name, 0) for name in order]
        while tries:
            name, reseed = tries.pop(0)
            remaining = min(deadline - time.perf_counter(), segment_budget)
            if remaining <= 0.05:
                break
            target = timed
            if name == "rrt" and soft:
                target = _relax_soft_holds(arm, world, timed, soft, q, safety_distance) or timed
            result = solver(name, soft).solve(
                arm, world, target, q, time_budget=remaining, seed=seed + index + reseed * RESEED
            )
            used = name
            result = _slowed_down(arm, world, result, target, soft)
            result = _accept_soft_holds(result, timed, soft)
            if soft_path and name == "qp" and result.status is SegmentStatus.STALLED:
                # a soft path (types V, VII) is followed as far as it goes (sec. 5.2); the
                # next segment takes the arm to G1 from where it stopped
                result = replace(
                    result,
                    status=SegmentStatus.FOLLOWED,
                    message=f"soft path followed as far as it goes ({result.message})",
                )
            result = _on_target_or_stalled(result, timed, soft)
            result = _not_thrashing(arm, world, result)
            attempts.append((name, result.status.value, result.message))
            if result.done:
                break
            thrashing = result.status is SegmentStatus.THRASHING and name == "rrt"
            if thrashing and reseed < THRASHING_RESEARCHES:  # another search may do better
                tries.insert(0, (name, reseed + 1))
        if result is None:
            return _timeout(decomposition, records, pieces, q_start, timings, started)
        duration = result.trajectory.duration
        records.append(
            SegmentRecord(
                index, timed, to_text(timed), used, result, tuple(attempts), clock, clock + duration
            )
        )
        pieces.append(result.trajectory)
        clock += duration
        if not result.done:
            trajectory = _join(pieces)
            cause = {
                SegmentStatus.STALLED: "blocked",
                SegmentStatus.NO_VALID_GOAL: "unreachable",
                SegmentStatus.NOT_FOUND: "not_found",
                SegmentStatus.TIMEOUT: "timeout",
                SegmentStatus.UNSAFE: "unsafe",
                SegmentStatus.THRASHING: "thrashing",
            }[result.status]
            blocking = _blocking(world, result.q_final) if cause in ("blocked", "not_found") else ()
            if cause in ("not_found", "unreachable") and not blocking:
                blocking = _blocking_along(world, q, result)
            timings["total_s"] = time.perf_counter() - started
            status = "timeout" if cause == "timeout" else "geometric_failure"
            return ActionResult(
                status,
                decomposition,
                tuple(records),
                trajectory,
                None,
                message=f"segment {index + 1}: "
                + "; then ".join(
                    f"{name}: {status} ({reason})" for name, status, reason in attempts
                ),
                cause=cause,
                blocking=blocking,
                timings=timings,
            )
        q = result.q_final
    trajectory, records = _blend_all(arm, world, decomposition.action, pieces, records)
    report = validate_trajectory(arm, world, trajectory)
    timings["total_s"] = time.perf_counter() - started
    if not report.ok:
        return ActionResult(
            "geometric_failure",
            decomposition,
            tuple(records),
            trajectory,
            report,
            message=f"the joined trajectory fails validation: {report.first_violation}",
            cause="unsafe",
            timings=timings,
        )
    return ActionResult(
        "solved",
        decomposition,
        tuple(records),
        trajectory,
        report,
        message="; ".join(decomposition.notes),
        timings=timings,
    )


def _decomposition(
    arm: Arm,
    world: CollisionWorld,
    q_start: np.ndarray,
    action: str | Action | Segment | None,
    goal: GoalConstraint | str | None,
    path: PathConstraint | str | None,
    seed: int,
    safety_distance: float,
) -> Decomposition:
    if action is not None and (goal is not None or path is not None):
        raise A2mlError("give either an action (text or segments) or goal/path constraints")
    if isinstance(action, str):
        stripped = action.lstrip()
        if stripped.startswith(("GC", "PC")):
            goal, path = parse_constraints(action)
            action = None
        else:
            action = parse(action, source="<action>")
    if isinstance(action, Segment):
        action = Action((action,))
    if isinstance(action, Action):
        return Decomposition(
            ActionType.I, GoalConstraint(), PathConstraint(), action, notes=("explicit segments",)
        )
    if action is not None:
        raise A2mlError(f"an action is a text, an Action or a Segment, got {type(action).__name__}")
    goal = (
        parse(goal, start="goal_constraint")
        if isinstance(goal, str)
        else (goal or GoalConstraint())
    )
    path = (
        parse(path, start="path_constraint")
        if isinstance(path, str)
        else (path or PathConstraint())
    )

    def clearance(q: np.ndarray) -> float:
        return world.clearance(q)

    return decompose(
        arm, goal, path, q_start, clearance=clearance, safety_distance=safety_distance, seed=seed
    )


def _backends(backend: str | Sequence[str], count: int) -> list[str]:
    names = [backend] * count if isinstance(backend, str) else list(backend)
    if len(names) != count:
        raise A2mlError(f"{count} segments need {count} backends, got {len(names)}")
    for name in names:
        if name not in BACKENDS:
            from a2ml_tamp.errors import UnknownNameError

            raise UnknownNameError("backend", name, BACKENDS)
    return names


def _join(pieces: list[JointTrajectory]) -> JointTrajectory:
    trajectory = pieces[0]
    for piece in pieces[1:]:
        trajectory = trajectory.then(piece)
    return trajectory


def _blend_all(
    arm: Arm,
    world: CollisionWorld,
    action: Action,
    pieces: list[JointTrajectory],
    records: list[SegmentRecord],
) -> tuple[JointTrajectory, list[SegmentRecord]]:
    """Eq. A.1 between consecutive segments, each transition validated (else sequential)."""
    trajectory = pieces[0]
    out = [records[0]]
    for i in range(1, len(pieces)):
        end = trajectory.t_end
        requested = action.overlaps[i - 1]
        overlap = (
            requested
            if requested is not None
            else 0.2 * min(pieces[i - 1].duration, pieces[i].duration)
        )
        overlap = min(overlap, pieces[i - 1].duration, pieces[i].duration)
        joined = None
        if overlap > 1e-6:
            shifted = pieces[i].shifted(end - overlap - pieces[i].t_start)
            candidate = _distinct_times(blend(trajectory, shifted, end - overlap, end))
            window = candidate.window(
                max(0.0, end - overlap - 0.05), min(candidate.t_end, end + 0.05)
            )
            if validate_trajectory(arm, world, window).ok:
                joined, start = candidate, end - overlap
        if joined is None:
            joined, start = trajectory.then(pieces[i]), end
        trajectory = joined
        record = records[i]
        out.append(
            SegmentRecord(
                record.index,
                record.segment,
                record.text,
                record.backend,
                record.result,
                record.attempts,
                start,
                start + pieces[i].duration,
            )
        )
    return trajectory, out


def _distinct_times(trajectory: JointTrajectory, tolerance: float = 1e-9) -> JointTrajectory:
    """`trajectory` without the samples closer than `tolerance` [s] to the one before: eq.
    A.1's blend keeps the second trajectory's samples after t_e¹, and a sample the shift
    put a rounding error (≈ 4e-16 s) after t_e¹ would be a duplicate of it — one that a
    later shift of the whole trajectory (by a few seconds) rounds onto the same time."""
    t = trajectory.t
    if len(t) < 2:
        return trajectory
    keep = np.ones(len(t), dtype=bool)
    last = t[0]
    for i in range(1, len(t)):
        if t[i] - last <= tolerance:
            keep[i] = False
        else:
            last = t[i]
    if keep.all():
        return trajectory
    return JointTrajectory(t[keep], trajectory.q[keep], trajectory.qd[keep])


def _blocking_along(world: CollisionWorld, q: np.ndarray, result: SegmentResult) -> tuple[str, ...]:
    """Scene bodies in the way of a failed search: those colliding along the straight joint
    motion to the goal configuration the RRT aimed for (if it had one)."""
    goals = result.stats.get("goal_q")
    if not goals:
        return ()
    names: list[str] = []
    target = np.asarray(goals[0])
    for fraction in np.linspace(0.0, 1.0, 41):
        for name in _blocking(world, q + fraction * (target - q)):
            if name not in names:
                names.append(name)
    return tuple(names)


def _timeout(
    decomposition: Decomposition,
    records: list[SegmentRecord],
    pieces: list[JointTrajectory],
    q_start: np.ndarray,
    timings: dict[str, float],
    started: float,
) -> ActionResult:
    timings["total_s"] = time.perf_counter() - started
    trajectory = _join(pieces) if pieces else JointTrajectory.stationary(q_start)
    return ActionResult(
        "timeout",
        decomposition,
        tuple(records),
        trajectory,
        None,
        message="the time budget ran out",
        cause="timeout",
        timings=timings,
    )
