"""Task-and-motion planning with geometric feedback (sec. 5.1; Cambon et al. 2009).

1. The symbolic planner plans the PDDL problem (unified-planning; `a2ml_tamp.pddl`).
2. Each plan step with GC/PC annotations is grounded in the current world state and refined
   into a validated joint trajectory (`a2ml_tamp.execution.plan_action`); the world state
   follows (objects carried, grasped, released, removed). A step without annotations is
   symbolic only.
3. When a step cannot be refined, the failure becomes symbolic: the facts the domain
   declares for its cause (`@on-failure`, e.g. the object that blocked the motion), and —
   when no declared fact explains it — a fact that forbids that grounded action from that
   state. The planner is called again:
   - from the initial state, when every learned fact is about objects the executed prefix
     did not move (the fact held from the start; the planner can plan around it);
   - else from the failure state, keeping the executed prefix.
   Bounded by `max_replans` and the time budget; every iteration is reported.
4. A plan from the initial state often begins like the one before it (drop, retract, ...):
   a step met again at the same index, in the same world and configuration, has the same
   refinement (plan_action is deterministic for its seed, seed + index), so the solved
   refinements are kept and reused instead of computed again.
5. A refutation holds until any other action is applied, so the planner may answer it with
   a detour that moves no object (withdraw the hand, come back) and try the same action
   again. When a grounded action fails again with every object where it was at its earlier
   failure, the detour has not changed the geometry that made it fail: the loop stops there
   (geometric failure) instead of spending the remaining replans on more detours.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, renamed_timeout
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.execution import ActionResult, plan_action
from a2ml_tamp.language import to_text
from a2ml_tamp.pddl import (
    ActionAnnotation,
    AnnotatedDomain,
    Atom,
    GroundAction,
    PlanStatus,
    SymbolicProblem,
    plan,
)
from a2ml_tamp.scene import Pose, Scene
from a2ml_tamp.status import ActionStatus, FailureCause, FeedbackCause, TaskStatus
from a2ml_tamp.tamp.grounding import ground_constraints
from a2ml_tamp.tamp.world import WorldState
from a2ml_tamp.trajectory import JointTrajectory

SAFETY_DISTANCE = 0.005  # [m] clearance the optimisers keep (hands approach boxes to 1 cm)


@dataclass(frozen=True, eq=False)
class StepRecord:
    """One executed plan step: its action, how it was refined (None: symbolic only), its
    time span in the task, what moved with the hand, and where the objects ended."""

    index: int
    action: GroundAction
    annotation: ActionAnnotation | None
    result: ActionResult | None
    t_start: float
    t_end: float
    carried: Mapping[str, Pose]
    objects_after: Mapping[str, Pose]
    held_after: tuple[str, ...]
    gc_text: str = "void"
    pc_text: str = "void"


@dataclass(frozen=True)
class Replan:
    """One iteration of the feedback loop."""

    iteration: int
    failed_action: str
    reason: str
    facts_added: tuple[str, ...]
    replanned_from: str  # "initial state" | "failure state"


@dataclass(frozen=True, eq=False)
class TaskResult:
    """The outcome of a task. `status` may be given as its word ("timeout"); it is a
    TaskStatus once built (an unknown word is a ValueError)."""

    status: TaskStatus | str
    arm: Arm
    scene: Scene
    q_start: np.ndarray
    steps: tuple[StepRecord, ...]
    trajectory: JointTrajectory
    replans: tuple[Replan, ...]
    verification: dict[str, object]
    timings: dict[str, float]
    message: str = ""
    planner: str = "pyperplan"
    backend: str = "auto"
    domain: str = ""
    problem: str = ""
    symbolic_only: bool = False
    plans: tuple[tuple[str, ...], ...] = field(default=())

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", TaskStatus(self.status))

    @property
    def solved(self) -> bool:
        return self.status is TaskStatus.SOLVED


def _cause_key(result: ActionResult) -> FeedbackCause:
    """The @on-failure cause a geometric failure stands for: `collision` when scene bodies
    blocked the motion, `limits` when only the joint limits stood in the way, else
    `unreachable` (no IK, search exhausted, stalled without a blocker)."""
    if result.blocking or result.cause == FailureCause.COLLISION:
        return FeedbackCause.COLLISION
    if result.cause == FailureCause.LIMITS:
        return FeedbackCause.LIMITS
    return FeedbackCause.UNREACHABLE


def no_motion_verification() -> dict[str, object]:
    """The verification of a result without motion: nothing to check, nothing violated."""
    return {"max_limit_violation": 0.0, "min_clearance": None, "ok": True}


def _verification(steps: list[StepRecord]) -> dict[str, object]:
    reports = [s.result.validation for s in steps if s.result is not None and s.result.validation]
    if not reports:
        return no_motion_verification()
    clearances = [r.min_clearance for r in reports if np.isfinite(r.min_clearance)]
    return {
        "max_limit_violation": max(r.max_limit_violation for r in reports),
        "max_velocity_ratio": max(r.max_velocity_ratio for r in reports),
        "max_acceleration_ratio": max(r.max_acceleration_ratio for r in reports),
        "min_clearance": min(clearances) if clearances else None,
        "ok": all(r.ok for r in reports),
        "checks": sum(r.checks for r in reports),
    }


def solve_task(
    arm: Arm,
    domain: AnnotatedDomain,
    problem: SymbolicProblem,
    scene: Scene,
    q_start: np.ndarray,
    *,
    planner: str = "pyperplan",
    backend: str = "auto",
    timeout_s: float = DEFAULT_TIMEOUT_S,
    seed: int = 0,
    max_replans: int = 5,
    progress: object | None = None,
    time_budget: float | None = None,
) -> TaskResult:
    """Plan the task within `timeout_s` seconds; see the module docstring. `scene` is in the
    arm's base frame. `time_budget` is the former name of `timeout_s` (deprecated)."""
    timeout_s = renamed_timeout(timeout_s, time_budget, "time_budget", "solve_task")
    started = time.perf_counter()
    deadline = started + timeout_s
    timings = {"symbolic_s": 0.0, "geometric_s": 0.0}
    q_start = np.asarray(q_start, dtype=float)
    initial_world = WorldState.initial(arm, scene, q_start)
    symbolic_only = domain.is_symbolic
    base_problem = problem
    current = problem
    learned: list[Atom] = []
    replans: list[Replan] = []
    plans: list[tuple[str, ...]] = []
    failed_in: dict[tuple[str, tuple[object, ...]], int] = {}  # (action, world) → iteration
    refined: dict[tuple[object, ...], ActionResult] = {}  # step refinements, for replans
    kept: list[StepRecord] = []  # the executed prefix kept across a failure-state replan
    world = initial_world
    trajectory = JointTrajectory.stationary(q_start)
    clock = 0.0

    def finish(status: TaskStatus, steps: list[StepRecord], message: str) -> TaskResult:
        timings["total_s"] = time.perf_counter() - started
        return TaskResult(
            status,
            arm,
            scene,
            q_start,
            tuple(steps),
            trajectory,
            tuple(replans),
            _verification(steps),
            dict(timings),
            message,
            planner,
            backend,
            domain.name,
            problem.name,
            symbolic_only,
            tuple(plans),
        )

    iteration = 0
    while True:
        remaining = deadline - time.perf_counter()
        if remaining <= 0.1:
            return finish(
                TaskStatus.TIMEOUT, kept, "the time budget ran out before a plan was found"
            )
        symbolic = plan(current, planner=planner, timeout_s=remaining)
        timings["symbolic_s"] += symbolic.planning_time_s + symbolic.startup_time_s
        if not symbolic.solved:
            if symbolic.status is PlanStatus.TIMEOUT:
                status = TaskStatus.TIMEOUT
            elif replans:  # no plan left once the failures were fed back
                status = TaskStatus.GEOMETRIC_FAILURE
            else:
                status = TaskStatus.UNSOLVABLE
            return finish(status, kept, f"{planner}: {symbolic.message or symbolic.status.value}")
        plans.append(tuple(str(a) for a in symbolic.plan))
        steps = list(kept)
        moved: set[str] = set()
        for step in kept:
            moved.update(step.carried)
        executed: list[GroundAction] = []
        failure: tuple[GroundAction, ActionAnnotation, ActionResult] | None = None
        for action in symbolic.plan:
            annotation = domain.annotation(action.name)
            if annotation is None:  # purely symbolic
                steps.append(
                    StepRecord(
                        len(steps),
                        action,
                        None,
                        None,
                        clock,
                        clock,
                        {},
                        world.object_poses(),
                        tuple(world.held),
                    )
                )
                executed.append(action)
                continue
            geometric_started = time.perf_counter()
            remaining = deadline - time.perf_counter()
            if remaining <= 0.1:
                timings["geometric_s"] += time.perf_counter() - geometric_started
                return finish(TaskStatus.TIMEOUT, steps, f"the time budget ran out before {action}")
            goal, path = ground_constraints(
                annotation.gc,
                annotation.pc,
                arm,
                world.scene,
                annotation.bind(action.args),
                world.q,
            )
            carrying = annotation.objects("carries", action.args)
            carried = world.carried_placements(arm, carrying)
            key = (len(steps), str(action), _world_key(world), world.q.round(12).tobytes())
            result = refined.get(key)
            if result is None:
                result = plan_action(
                    arm,
                    world.collision_world(arm, carrying),
                    world.q,
                    goal=goal,
                    path=path,
                    backend=annotation.backend or backend,
                    timeout_s=remaining,
                    seed=seed + len(steps),
                    safety_distance=SAFETY_DISTANCE,
                )
                if result.ok:
                    refined[key] = result
            timings["geometric_s"] += time.perf_counter() - geometric_started
            if progress is not None:
                progress(action, result)  # type: ignore[operator]
            if not result.ok:
                failure = (action, annotation, result)
                break
            world = world.after(
                arm,
                result.q_final,
                carried=carried,
                grasps=annotation.objects("grasps", action.args),
                releases=annotation.objects("releases", action.args),
                removes=annotation.objects("removes", action.args),
            )
            moved.update(carried)
            moved.update(annotation.objects("removes", action.args))
            trajectory = trajectory.then(result.trajectory)
            steps.append(
                StepRecord(
                    len(steps),
                    action,
                    annotation,
                    result,
                    clock,
                    clock + result.trajectory.duration,
                    carried,
                    world.object_poses(),
                    tuple(world.held),
                    _text(goal),
                    _text(path),
                )
            )
            clock += result.trajectory.duration
            executed.append(action)
        if failure is None:
            return finish(TaskStatus.SOLVED, steps, "")
        action, annotation, result = failure
        if result.status == ActionStatus.TIMEOUT and deadline - time.perf_counter() <= 0.1:
            # the task's budget ran out inside the refinement: nothing geometric was learnt
            message = f"the time budget ran out while refining {action}"
            return finish(TaskStatus.TIMEOUT, steps, message)
        iteration += 1
        cause = _cause_key(result)
        seen = (str(action), _world_key(world))
        if seen in failed_in:
            replans.append(
                Replan(
                    iteration,
                    str(action),
                    f"{result.cause}: {result.message}",
                    (),
                    "none: it failed before in the same world",
                )
            )
            return finish(
                TaskStatus.GEOMETRIC_FAILURE,
                steps,
                f"{action} failed again with every object where it was at its earlier failure "
                f"(iteration {failed_in[seen]}): the detours the planner found do not change "
                "the geometry",
            )
        failed_in[seen] = iteration
        blocker = next((b for b in result.blocking if b in current.objects), None)
        reason = f"{result.cause}: {result.message}"
        try:
            learnt = annotation.failure_facts(cause, action.args, blocker)
        except A2mlError as error:  # e.g. a collision rule naming ?other, but the body hit
            # is no object of the problem (the table): the rule teaches nothing, and the
            # action is refuted where it failed, as any failure no rule explains
            blocked_by = ", ".join(result.blocking) or "no named body"
            learnt = ()
            reason = (
                f"{reason}; blocked by {blocked_by}, which no failure rule of the domain can "
                f"name ({error})"
            )
        facts = [f for f in learnt if current.accepts(f)]
        if iteration > max_replans:
            replans.append(Replan(iteration, str(action), reason, (), "none: replan limit reached"))
            return finish(
                TaskStatus.GEOMETRIC_FAILURE,
                steps,
                f"{action} failed and the replan limit ({max_replans}) is reached",
            )
        fact_objects = {arg for fact in facts for arg in fact.args}
        if facts and not (fact_objects & moved):
            learned.extend(f for f in facts if f not in learned)
            current = base_problem.with_facts(learned)
            kept = []
            world = initial_world
            trajectory = JointTrajectory.stationary(q_start)
            clock = 0.0
            replans.append(
                Replan(
                    iteration, str(action), reason, tuple(str(f) for f in facts), "initial state"
                )
            )
            continue
        state = current.state_after(executed)
        refuted = current.forbid(action.name, action.args, state)
        forbid_fact = refuted.modifications[-1].facts[0]
        current = refuted.with_facts(facts) if facts else refuted
        added = (*(str(f) for f in facts), str(forbid_fact))
        replans.append(Replan(iteration, str(action), reason, added, "failure state"))
        kept = steps


def _world_key(world: WorldState) -> tuple[object, ...]:
    """What a failure's geometry depends on besides the arm: every object's pose (to 1 mm,
    1e-3 of a quaternion) and what the hand holds."""
    poses = tuple(
        (o.name, tuple(np.round(o.pose.position, 3)), tuple(np.round(o.pose.quat_xyzw, 3)))
        for o in world.scene.objects
    )
    return poses, tuple(sorted(world.held))


def _text(constraint: object) -> str:
    try:
        return to_text(constraint)  # type: ignore[arg-type]
    except A2mlError:
        return str(constraint)
