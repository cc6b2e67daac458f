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
from a2ml_tamp.tamp.step_grounding import ground_constraints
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
    loop = _TaskLoop(
        arm=arm,
        domain=domain,
        problem=problem,
        scene=scene,
        q_start=np.asarray(q_start, dtype=float),
        planner=planner,
        backend=backend,
        seed=seed,
        max_replans=max_replans,
        progress=progress,
        started=started,
        deadline=started + timeout_s,
    )
    return loop.run()


@dataclass(frozen=True)
class _Refinement:
    """One annotated step grounded and refined: its constraints, what the hand carries
    (placements relative to the hand) and the refinement's result."""

    goal: object
    path: object
    carried: Mapping[str, Pose]
    result: ActionResult


@dataclass(frozen=True)
class _Failure:
    """The step that could not be refined: its action, annotation and result."""

    action: GroundAction
    annotation: ActionAnnotation
    result: ActionResult


@dataclass
class _Attempt:
    """The execution of one symbolic plan: the steps so far (the kept prefix first), the
    objects they moved, the actions applied, and the failure that stopped it (None: none)."""

    steps: list[StepRecord]
    moved: set[str]
    executed: list[GroundAction] = field(default_factory=list)
    failure: _Failure | None = None


@dataclass
class _TaskLoop:
    """The state of one solve_task call (module docstring, steps 1-5): the problem with the
    facts learnt so far, the executed prefix kept across a failure-state replan, the world
    and trajectory it ends in, the refinements solved so far and the iterations reported."""

    arm: Arm
    domain: AnnotatedDomain
    problem: SymbolicProblem
    scene: Scene
    q_start: np.ndarray
    planner: str
    backend: str
    seed: int
    max_replans: int
    progress: object | None
    started: float
    deadline: float
    timings: dict[str, float] = field(
        default_factory=lambda: {"symbolic_s": 0.0, "geometric_s": 0.0}
    )
    learned: list[Atom] = field(default_factory=list)
    replans: list[Replan] = field(default_factory=list)
    plans: list[tuple[str, ...]] = field(default_factory=list)
    failed_in: dict[tuple[str, tuple[object, ...]], int] = field(default_factory=dict)
    """(action, world) → the iteration it failed in."""
    refined: dict[tuple[object, ...], ActionResult] = field(default_factory=dict)
    """Step refinements that succeeded, reused by a replan that meets the step again."""
    kept: list[StepRecord] = field(default_factory=list)
    refuting: bool = False
    """Whether a refutation learnt at a failure state is in force (the problem starts there)."""
    iteration: int = 0

    def __post_init__(self) -> None:
        self.initial_world = WorldState.initial(self.arm, self.scene, self.q_start)
        self.current = self.problem
        self._restart_world()

    def _restart_world(self) -> None:
        """Back to the initial state: nothing executed, the arm at q_start, the clock at 0."""
        self.kept = []
        self.refuting = False
        self.world = self.initial_world
        self.trajectory = JointTrajectory.stationary(self.q_start)
        self.clock = 0.0

    def _remaining(self) -> float:
        return self.deadline - time.perf_counter()

    def run(self) -> TaskResult:
        """Plan, execute and feed the failure back until solved or stopped."""
        while True:
            actions = self._plan_symbolically()
            if isinstance(actions, TaskResult):
                return actions
            attempt = self._execute(actions)
            if isinstance(attempt, TaskResult):
                return attempt
            if attempt.failure is None:
                return self._finish(TaskStatus.SOLVED, attempt.steps, "")
            stop = self._feed_back(attempt.failure, attempt)
            if stop is not None:
                return stop

    def _finish(self, status: TaskStatus, steps: list[StepRecord], message: str) -> TaskResult:
        """The task's result as the loop stands, with the total time."""
        self.timings["total_s"] = time.perf_counter() - self.started
        return TaskResult(
            status=status,
            arm=self.arm,
            scene=self.scene,
            q_start=self.q_start,
            steps=tuple(steps),
            trajectory=self.trajectory,
            replans=tuple(self.replans),
            verification=_verification(steps),
            timings=dict(self.timings),
            message=message,
            planner=self.planner,
            backend=self.backend,
            domain=self.domain.name,
            problem=self.problem.name,
            symbolic_only=self.domain.is_symbolic,
            plans=tuple(self.plans),
        )

    def _plan_symbolically(self) -> tuple[GroundAction, ...] | TaskResult:
        """Step 1: a plan of the current problem, or the result when there is none."""
        remaining = self._remaining()
        if remaining <= 0.1:
            message = "the time budget ran out before a plan was found"
            return self._finish(TaskStatus.TIMEOUT, self.kept, message)
        symbolic = plan(self.current, planner=self.planner, timeout_s=remaining)
        self.timings["symbolic_s"] += symbolic.planning_time_s + symbolic.startup_time_s
        if not symbolic.solved:
            if symbolic.status is PlanStatus.TIMEOUT:
                status = TaskStatus.TIMEOUT
            elif self.replans:  # no plan left once the failures were fed back
                status = TaskStatus.GEOMETRIC_FAILURE
            else:
                status = TaskStatus.UNSOLVABLE
            message = f"{self.planner}: {symbolic.message or symbolic.status.value}"
            return self._finish(status, self.kept, message)
        self.plans.append(tuple(str(a) for a in symbolic.plan))
        return tuple(symbolic.plan)

    def _execute(self, actions: tuple[GroundAction, ...]) -> _Attempt | TaskResult:
        """Step 2: refine the plan's steps after the kept prefix, until one fails."""
        attempt = _Attempt(
            steps=list(self.kept), moved={name for step in self.kept for name in step.carried}
        )
        for action in actions:
            annotation = self.domain.annotation(action.name)
            if annotation is None:  # purely symbolic
                attempt.steps.append(self._symbolic_step(len(attempt.steps), action))
                attempt.executed.append(action)
                continue
            refinement = self._refine(action, annotation, attempt.steps)
            if isinstance(refinement, TaskResult):
                return refinement
            if not refinement.result.ok:
                attempt.failure = _Failure(
                    action=action, annotation=annotation, result=refinement.result
                )
                return attempt
            self._apply(action, annotation, refinement, attempt)
        return attempt

    def _symbolic_step(self, index: int, action: GroundAction) -> StepRecord:
        """A step without annotations: no motion, the world unchanged."""
        return StepRecord(
            index=index,
            action=action,
            annotation=None,
            result=None,
            t_start=self.clock,
            t_end=self.clock,
            carried={},
            objects_after=self.world.object_poses(),
            held_after=tuple(self.world.held),
        )

    def _refine(
        self, action: GroundAction, annotation: ActionAnnotation, steps: list[StepRecord]
    ) -> _Refinement | TaskResult:
        """Ground the step's GC/PC in the current world and refine it (a refinement solved
        before at the same index, world and configuration is reused: step 4)."""
        geometric_started = time.perf_counter()
        remaining = self._remaining()
        if remaining <= 0.1:
            self.timings["geometric_s"] += time.perf_counter() - geometric_started
            message = f"the time budget ran out before {action}"
            return self._finish(TaskStatus.TIMEOUT, steps, message)
        world = self.world
        goal, path = ground_constraints(
            annotation.gc,
            annotation.pc,
            self.arm,
            world.scene,
            annotation.bind(action.args),
            world.q,
        )
        carrying = annotation.objects("carries", action.args)
        carried = world.carried_placements(self.arm, carrying)
        key = (len(steps), str(action), _world_key(world), world.q.round(12).tobytes())
        result = self.refined.get(key)
        if result is None:
            result = plan_action(
                self.arm,
                world.collision_world(self.arm, carrying),
                world.q,
                goal=goal,
                path=path,
                backend=annotation.backend or self.backend,
                timeout_s=remaining,
                seed=self.seed + len(steps),
                safety_distance=SAFETY_DISTANCE,
            )
            if result.ok:
                self.refined[key] = result
        self.timings["geometric_s"] += time.perf_counter() - geometric_started
        if self.progress is not None:
            self.progress(action, result)  # type: ignore[operator]
        return _Refinement(goal=goal, path=path, carried=carried, result=result)

    def _apply(
        self,
        action: GroundAction,
        annotation: ActionAnnotation,
        refinement: _Refinement,
        attempt: _Attempt,
    ) -> None:
        """The world follows a refined step (objects carried, grasped, released, removed);
        its trajectory joins the task's and its record is appended."""
        result = refinement.result
        self.world = self.world.after(
            self.arm,
            result.q_final,
            carried=refinement.carried,
            grasps=annotation.objects("grasps", action.args),
            releases=annotation.objects("releases", action.args),
            removes=annotation.objects("removes", action.args),
        )
        attempt.moved.update(refinement.carried)
        attempt.moved.update(annotation.objects("removes", action.args))
        self.trajectory = self.trajectory.then(result.trajectory)
        duration = result.trajectory.duration
        attempt.steps.append(
            StepRecord(
                index=len(attempt.steps),
                action=action,
                annotation=annotation,
                result=result,
                t_start=self.clock,
                t_end=self.clock + duration,
                carried=refinement.carried,
                objects_after=self.world.object_poses(),
                held_after=tuple(self.world.held),
                gc_text=_text(refinement.goal),
                pc_text=_text(refinement.path),
            )
        )
        self.clock += duration
        attempt.executed.append(action)

    def _feed_back(self, failure: _Failure, attempt: _Attempt) -> TaskResult | None:
        """Steps 3 and 5: turn the failure into facts and set up the next plan, or stop (the
        result) when the budget, the replan limit or a repeated failure says so."""
        action, result, steps = failure.action, failure.result, attempt.steps
        if result.status == ActionStatus.TIMEOUT and self._remaining() <= 0.1:
            # the task's budget ran out inside the refinement: nothing geometric was learnt
            message = f"the time budget ran out while refining {action}"
            return self._finish(TaskStatus.TIMEOUT, steps, message)
        self.iteration += 1
        seen = (str(action), _world_key(self.world))
        if seen in self.failed_in:
            return self._failed_again(action, result, steps, self.failed_in[seen])
        self.failed_in[seen] = self.iteration
        facts, reason = self._failure_facts(failure)
        if self.iteration > self.max_replans:
            self._report(action, reason, (), "none: replan limit reached")
            message = f"{action} failed and the replan limit ({self.max_replans}) is reached"
            return self._finish(TaskStatus.GEOMETRIC_FAILURE, steps, message)
        fact_objects = {arg for fact in facts for arg in fact.args}
        if facts and not (fact_objects & attempt.moved) and not self.refuting:
            self._replan_from_initial_state(action, reason, facts)
        else:
            self._replan_from_failure_state(action, reason, facts, attempt)
        return None

    def _report(
        self, action: GroundAction, reason: str, facts: tuple[str, ...], replanned_from: str
    ) -> None:
        self.replans.append(
            Replan(
                iteration=self.iteration,
                failed_action=str(action),
                reason=reason,
                facts_added=facts,
                replanned_from=replanned_from,
            )
        )

    def _failed_again(
        self, action: GroundAction, result: ActionResult, steps: list[StepRecord], earlier: int
    ) -> TaskResult:
        """Step 5: the action failed before with every object where it is now."""
        reason = f"{result.cause}: {result.message}"
        self._report(action, reason, (), "none: it failed before in the same world")
        return self._finish(
            TaskStatus.GEOMETRIC_FAILURE,
            steps,
            f"{action} failed again with every object where it was at its earlier failure "
            f"(iteration {earlier}): the detours the planner found do not change "
            "the geometry",
        )

    def _failure_facts(self, failure: _Failure) -> tuple[list[Atom], str]:
        """The facts the domain's @on-failure rule declares for the failure's cause, that
        the problem accepts, and the reason reported."""
        action, result = failure.action, failure.result
        blocker = next((b for b in result.blocking if b in self.current.objects), None)
        reason = f"{result.cause}: {result.message}"
        try:
            learnt = failure.annotation.failure_facts(_cause_key(result), action.args, blocker)
        except A2mlError as error:  # e.g. a collision rule naming ?other, but the body hit
            # is no object of the problem (the table): the rule teaches nothing, and the
            # action is refuted where it failed, as any failure no rule explains
            blocked_by = ", ".join(result.blocking) or "no named body"
            learnt = ()
            reason = (
                f"{reason}; blocked by {blocked_by}, which no failure rule of the domain can "
                f"name ({error})"
            )
        return [f for f in learnt if self.current.accepts(f)], reason

    def _replan_from_initial_state(
        self, action: GroundAction, reason: str, facts: list[Atom]
    ) -> None:
        """The facts held from the start: add them to the problem and start over."""
        self.learned.extend(f for f in facts if f not in self.learned)
        self.current = self.problem.with_facts(self.learned)
        self._restart_world()
        self._report(action, reason, tuple(str(f) for f in facts), "initial state")

    def _replan_from_failure_state(
        self, action: GroundAction, reason: str, facts: list[Atom], attempt: _Attempt
    ) -> None:
        """Keep the executed prefix; forbid the action from the state it failed in."""
        state = self.current.state_after(attempt.executed)
        motionless = [a for a in self.domain.action_names if self.domain.annotation(a) is None]
        refuted = self.current.forbid(action.name, action.args, state, motionless)
        forbid_fact = refuted.modifications[-1].facts[0]
        self.current = refuted.with_facts(facts) if facts else refuted
        added = (*(str(f) for f in facts), str(forbid_fact))
        self._report(action, reason, added, "failure state")
        self.kept = attempt.steps
        self.refuting = True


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
