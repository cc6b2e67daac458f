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

The jobs are modules of this package: `reading` (the action as given, decomposed),
`solver_choice` (the solvers per segment), `segment` (one segment refined), `acceptance`
and `soft_holds` (judging a solver's answer), `joining` (eq. A.1), `blocking` (what stopped
a failed motion) and `results`; this module runs them for one action.
"""

from __future__ import annotations

import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, renamed_timeout
from a2ml_tamp.decompose.decomposition import Decomposition
from a2ml_tamp.execution.blocking import CAUSES, failure_blocking
from a2ml_tamp.execution.joining import blend_all, join
from a2ml_tamp.execution.reading import decomposition_of
from a2ml_tamp.execution.results import ActionResult, SegmentRecord
from a2ml_tamp.execution.segment import RESEED, SegmentOutcome, SegmentTask, solve_segment
from a2ml_tamp.execution.solver_choice import SolverCache, backend_names
from a2ml_tamp.language import Action, GoalConstraint, PathConstraint, Primitive, Segment, to_text
from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.motion.state_values import goal_domain_faults
from a2ml_tamp.motion.timing import initial_state, segment_duration
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.status import ActionStatus, FailureCause
from a2ml_tamp.trajectory import JointTrajectory

MIN_RETRY_TIME = 1.0  # [s] left in the budget for another decomposition to be tried
FOUND_BUT_REJECTED = frozenset({SegmentStatus.THRASHING, SegmentStatus.UNSAFE})
SAME_DIGITS = 3  # decimals to which two decompositions' values are the same (mm, mrad)
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e-?\d+)?")


def _rounded(match: re.Match[str]) -> str:
    value = round(float(match.group()), SAME_DIGITS)
    return f"{value + 0.0:.{SAME_DIGITS}f}"  # + 0.0: no "-0.000"


OPTIMISED_TYPES = frozenset(
    {ActionType.III, ActionType.IV, ActionType.V, ActionType.VI, ActionType.VII}
)  # the types whose goal values the seeded optimisers compute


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
    request = _Request(
        arm=arm,
        world=world,
        q_start=np.asarray(q_start, dtype=float),
        action=action,
        goal=goal,
        path=path,
        backend=backend,
        started=started,
        deadline=started + timeout_s,
        safety_distance=safety_distance,
        options=solver_options or {},
        segment_budget=segment_budget,
    )
    if decomposition is not None:
        return _plan_decomposition(request, decomposition, seed)
    return _plan_with_retries(request, seed, max(1, int(decomposition_attempts)))


@dataclass(frozen=True)
class _Request:
    """What every decomposition attempt of one `plan_action` call shares: the arm, the
    world, the start, the action as given, the solvers and their budget."""

    arm: Arm
    world: CollisionWorld
    q_start: np.ndarray
    action: str | Action | Segment | None
    goal: GoalConstraint | str | None
    path: PathConstraint | str | None
    backend: str | Sequence[str]
    started: float
    deadline: float
    safety_distance: float
    options: dict[str, dict[str, Any]]
    segment_budget: float


def _plan_decomposition(request: _Request, decomposition: Decomposition, seed: int) -> ActionResult:
    """An explicit decomposition, taken as given: one attempt."""
    begun = time.perf_counter()
    refused, _ = _out_of_domain(request.arm, decomposition)
    timings = {"decomposition_s": time.perf_counter() - begun, "decompositions": 1.0}
    if refused is not None:
        return replace(refused, timings=timings)
    return _refine(request, decomposition, seed=seed, timings=timings)


def _plan_with_retries(request: _Request, seed: int, attempts: int) -> ActionResult:
    """Decompose and refine; an optimised type (III–VII) that fails is decomposed again
    with another seed while attempts and the time budget last (see `plan_action`)."""
    decomposing = 0.0
    result: ActionResult | None = None
    failures: list[str] = []
    failed: dict[tuple[int, str], int] = {}  # (index, rounded text) of a failed segment
    for attempt in range(attempts):
        attempt_seed = seed + attempt * RESEED
        begun = time.perf_counter()
        decomposition = decomposition_of(
            request.arm,
            request.world,
            request.q_start,
            request.action,
            request.goal,
            request.path,
            attempt_seed,
            request.safety_distance,
        )
        refused, computed = _out_of_domain(request.arm, decomposition)
        decomposing += time.perf_counter() - begun
        timings = {"decomposition_s": decomposing, "decompositions": float(attempt + 1)}
        note = f"decomposition {attempt + 1} (seed {attempt_seed}): "
        if refused is not None:
            result = replace(refused, timings=timings)
            if not computed:
                return result  # GC(A) itself asks for it: no decomposition can help
            failures.append(note + refused.message)
            continue  # a computed goal value out of its domain: decompose again
        repeated = _repeated(decomposition, failed)
        if repeated is not None and result is not None:
            failures.append(note + repeated)  # the same segments fail the same way: stop
            result = replace(result, timings={**result.timings, **timings})
            break
        result = _refine(request, decomposition, seed=attempt_seed, timings=timings)
        stopped = _failed_segment(result)
        if stopped is not None:
            failed[stopped] = attempt
        if not result.ok:
            failures.append(note + result.message)
        if (
            result.ok
            or decomposition.type not in OPTIMISED_TYPES
            or request.deadline - time.perf_counter() < MIN_RETRY_TIME
        ):
            break
    assert result is not None
    if result.ok or attempts == 1 or result.timings.get("decompositions", 1.0) == 1.0:
        return result
    count = int(result.timings["decompositions"])
    return replace(result, message=f"after {count} decompositions: " + " | ".join(failures))


def _repeated(decomposition: Decomposition, failed: dict[tuple[int, str], int]) -> str | None:
    """Why a decomposition is not refined: its segment at the index where an earlier one
    failed is that segment again, every goal value the same to SAME_DIGITS decimals (the
    seeded searches found the same optimum): the solvers would meet the same joint limits
    and stalls there and spend their budget again. None when it is new."""
    if decomposition.action is None:
        return None
    for index, segment in enumerate(decomposition.action.segments):
        earlier = failed.get((index, _NUMBER.sub(_rounded, to_text(segment))))
        if earlier is not None:
            return (
                f"segment {index + 1} as in decomposition {earlier + 1}, where it failed: "
                "not refined again"
            )
    return None


def _failed_segment(result: ActionResult) -> tuple[int, str] | None:
    """The index and the rounded text of the segment a failed refinement stopped at, unless
    its last answer was a path found but rejected (`FOUND_BUT_REJECTED`): another seed's
    search may find a good one (COMAN's retreat of shelf_pick_place/swap, thrashing on the
    first decomposition's seeds, is solved on the second's)."""
    if result.ok or not result.segments:
        return None
    record = result.segments[-1]
    if record.result.status in FOUND_BUT_REJECTED:
        return None
    return record.index, _NUMBER.sub(_rounded, to_text(record.segment.with_duration(None)))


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
        status=ActionStatus.GEOMETRIC_FAILURE,
        decomposition=decomposition,
        segments=(),
        trajectory=JointTrajectory.stationary(np.zeros(7)),
        validation=None,
        message=f"refused: {'; '.join(faults)}",
        cause=FailureCause.UNREACHABLE,
    )
    return refused, computed


def _refine(
    request: _Request,
    decomposition: Decomposition,
    *,
    seed: int,
    timings: dict[str, float],
) -> ActionResult:
    """One decomposition's segments solved in turn, each from where the previous one ended,
    joined and validated (see `plan_action`); the first segment left unfinished ends it."""
    arm, world, started = request.arm, request.world, request.started
    if not decomposition.feasible or decomposition.action is None:
        timings["total_s"] = time.perf_counter() - started
        return ActionResult(
            status=ActionStatus.GEOMETRIC_FAILURE,
            decomposition=decomposition,
            segments=(),
            trajectory=JointTrajectory.stationary(request.q_start),
            validation=None,
            message=decomposition.reasons.get("cause", "the action cannot be decomposed"),
            cause=FailureCause(decomposition.reasons.get("kind", "unreachable")),
            timings=timings,
        )
    segments = decomposition.action.segments
    backends = backend_names(request.backend, len(segments))
    solvers = SolverCache(request.options)
    records: list[SegmentRecord] = []
    pieces: list[JointTrajectory] = []
    q = request.q_start
    for index, (segment, choice) in enumerate(zip(segments, backends, strict=True)):
        task = _segment_task(request, decomposition, segment, index, q, seed)
        outcome = solve_segment(task, solvers.order(choice, task.segment, task.soft), solvers)
        result = outcome.result
        if result is None:
            return _timeout(decomposition, records, pieces, request.q_start, timings, started)
        t_start = records[-1].t_end if records else 0.0
        records.append(
            SegmentRecord(
                index=index,
                segment=task.segment,
                text=to_text(task.segment),
                backend=outcome.backend,
                result=result,
                attempts=outcome.attempts,
                t_start=t_start,
                t_end=t_start + result.trajectory.duration,
            )
        )
        pieces.append(result.trajectory)
        if not result.done:
            timings["total_s"] = time.perf_counter() - started
            return _segment_failed(world, decomposition, records, pieces, task, outcome, timings)
        q = result.q_final
    return _joined(arm, world, decomposition, pieces, records, started, timings)


def _segment_task(
    request: _Request,
    decomposition: Decomposition,
    segment: Segment,
    index: int,
    q: np.ndarray,
    seed: int,
) -> SegmentTask:
    """Segment `index` to be solved from `q`, its T set from its distance D at the start
    (eq. 9) unless the user wrote it; its soft holds and soft path from the decomposition."""
    arm = request.arm
    timed = segment.with_duration(segment_duration(segment, initial_state(arm, q)))
    return SegmentTask(
        arm=arm,
        world=request.world,
        segment=timed,
        q_start=q,
        index=index,
        soft=decomposition.soft_hold(index),
        soft_path=decomposition.soft_path and index == 0,
        seed=seed,
        safety_distance=request.safety_distance,
        deadline=request.deadline,
        segment_budget=request.segment_budget,
        predicted=decomposition.predicted_q,
    )


def _segment_failed(
    world: CollisionWorld,
    decomposition: Decomposition,
    records: list[SegmentRecord],
    pieces: list[JointTrajectory],
    task: SegmentTask,
    outcome: SegmentOutcome,
    timings: dict[str, float],
) -> ActionResult:
    """The action's result when segment `task.index` was left unfinished: the motion so far,
    the cause its last answer stands for and the bodies that blocked it."""
    result = outcome.result
    assert result is not None
    cause = CAUSES[result.status]
    timeout = cause == FailureCause.TIMEOUT
    return ActionResult(
        status=ActionStatus.TIMEOUT if timeout else ActionStatus.GEOMETRIC_FAILURE,
        decomposition=decomposition,
        segments=tuple(records),
        trajectory=join(pieces),
        validation=None,
        message=f"segment {task.index + 1}: "
        + "; then ".join(
            f"{name}: {status} ({reason})" for name, status, reason in outcome.attempts
        ),
        cause=cause,
        blocking=failure_blocking(world, task.q_start, result),
        timings=timings,
    )


def _joined(
    arm: Arm,
    world: CollisionWorld,
    decomposition: Decomposition,
    pieces: list[JointTrajectory],
    records: list[SegmentRecord],
    started: float,
    timings: dict[str, float],
) -> ActionResult:
    """Every segment finished: their trajectories blended (eq. A.1) and the whole validated."""
    assert decomposition.action is not None
    trajectory, records = blend_all(arm, world, decomposition.action, pieces, records)
    report = validate_trajectory(arm, world, trajectory)
    timings["total_s"] = time.perf_counter() - started
    if not report.ok:
        return ActionResult(
            status=ActionStatus.GEOMETRIC_FAILURE,
            decomposition=decomposition,
            segments=tuple(records),
            trajectory=trajectory,
            validation=report,
            message=f"the joined trajectory fails validation: {report.first_violation}",
            cause=FailureCause.UNSAFE,
            timings=timings,
        )
    return ActionResult(
        status=ActionStatus.SOLVED,
        decomposition=decomposition,
        segments=tuple(records),
        trajectory=trajectory,
        validation=report,
        message="; ".join(decomposition.notes),
        timings=timings,
    )


def _timeout(
    decomposition: Decomposition,
    records: list[SegmentRecord],
    pieces: list[JointTrajectory],
    q_start: np.ndarray,
    timings: dict[str, float],
    started: float,
) -> ActionResult:
    """The budget ran out before a segment's solver could start: the motion so far."""
    timings["total_s"] = time.perf_counter() - started
    trajectory = join(pieces) if pieces else JointTrajectory.stationary(q_start)
    return ActionResult(
        status=ActionStatus.TIMEOUT,
        decomposition=decomposition,
        segments=tuple(records),
        trajectory=trajectory,
        validation=None,
        message="the time budget ran out",
        cause=FailureCause.TIMEOUT,
        timings=timings,
    )
