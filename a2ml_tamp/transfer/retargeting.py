"""Retargeting (sec. 6.4 and 7): a described motion replayed on another arm.

A²ML describes a motion by the arm's state variables, not its joints, so the same text can
be executed by any anthropomorphic arm. Lengths differ between arms: every position is
scaled about the shoulder centre by k = (l_u + l_f)_target / (l_u + l_f)_source — P_w goals
and the S of linear wrist paths (P_w is already relative to the shoulder centre); the
directions d, orientations (O_s, O_w and their rotation axes, in the base frame: every
shipped arm's base frame has x forward, y left, z up), angles (θ_sw, θ_e) and the durations
T are kept. r and l of a rotation path are, by default (axes "arm"), those of the target
arm's own state at the segment's start — the A²ML meaning, so the upper arm turns about its
own axis; as the arms' proportions differ, their r for one wrist position differ, and a
hand turned about r ends in another orientation. With axes "base" they are the source's r
and l as base-frame vectors, and the recorded orientations are kept exactly.

The target starts at the recording's first state, scaled: IK of the CPSA state (P_w·k,
O_w, θ_sw) nearest the target's home, or of the HAT state (O_s, θ_e, O_w) when that fails.
Each action is then planned as explicit segments by `plan_action` (the QP of eq. 7 for every
segment: goal-directed primitives follow their shortest path; "auto" when the QP cannot),
with the target arm's limits and the scene. An action that cannot be reproduced is reported
with why (its cause: a limit, a collision, unreachable) and skipped: the next one starts
where the last reproduced one ended. Everything returned as reproduced is validated.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from scipy.spatial.distance import directed_hausdorff

from a2ml_tamp.arm import Arm, CpsaState, HatState
from a2ml_tamp.errors import A2mlError, InputError, Location, UnknownNameError
from a2ml_tamp.execution import ActionResult
from a2ml_tamp.facade import plan_action
from a2ml_tamp.language import (
    Action,
    Axis,
    BasicPrimitive,
    Kind,
    Linear,
    Position,
    Primitive,
    Rotation,
    Segment,
    StateVariable,
    Task,
    to_text,
)
from a2ml_tamp.pddl import GroundAction
from a2ml_tamp.scene import CollisionWorld, Pose, Scene, validate_trajectory
from a2ml_tamp.status import TaskStatus
from a2ml_tamp.tamp import StepRecord, TaskResult
from a2ml_tamp.trajectory import JointTrajectory
from a2ml_tamp.transfer.description import Description

ACTION_BUDGET = 30.0  # [s] planning time per action


def length_ratio(source: Arm, target: Arm) -> float:
    """k = (l_u + l_f) of the target over that of the source."""
    return (target.l_u + target.l_f) / (source.l_u + source.l_f)


AXES = ("arm", "base")
"""How r and l of rotation paths transfer: "arm" — the target's own (the A²ML meaning: the
upper arm's axis, the arm plane's normal); "base" — the source's r and l at the segment's
start, as base-frame vectors (the orientations then follow the recorded ones exactly)."""


def _scaled_basic(basic: BasicPrimitive, k: float, shoulder: np.ndarray | None) -> BasicPrimitive:
    if shoulder is not None and isinstance(basic.feature, Rotation):
        axis = basic.feature.axis
        if axis is Axis.R or axis is Axis.L:
            x, y, z = (float(v) for v in axis.vector(shoulder))
            return replace(basic, feature=Rotation((x, y, z)))
    if basic.variable is not StateVariable.P_W:
        return basic
    if basic.kind is Kind.GOAL and isinstance(basic.goal, Position):
        x, y, z = (float(v) * k for v in basic.goal.array)
        return replace(basic, goal=Position((x, y, z)))
    if isinstance(basic.feature, Linear) and isinstance(basic.size, float):
        return replace(basic, size=basic.size * k)
    return basic


def _scaled_primitive(
    primitive: Primitive | None, k: float, shoulder: np.ndarray | None
) -> Primitive | None:
    if primitive is None:
        return None
    return Primitive(tuple(_scaled_basic(b, k, shoulder) for b in primitive.basics))


def scaled_task(
    task: Task, k: float, shoulders: Sequence[Sequence[np.ndarray]] | None = None
) -> Task:
    """The task with its positions scaled by k about the shoulder (module docstring). With
    `shoulders` (the source's O_s at the start of each segment, per action), rotations
    about r and l become rotations about those base-frame vectors (axes "base")."""
    actions = []
    for a, action in enumerate(task.actions):
        segments = []
        for i, s in enumerate(action.segments):
            shoulder = shoulders[a][i] if shoulders is not None else None
            primitive = _scaled_primitive(s.primitive, k, shoulder)
            assert primitive is not None
            segments.append(Segment(primitive, _scaled_primitive(s.complement, k, shoulder)))
        actions.append(Action(tuple(segments), action.overlaps))
    return Task(tuple(actions))


@dataclass(frozen=True, eq=False)
class ActionReplay:
    """One action replayed: its text on the target, the planner's result, the backends
    tried, and why it could not be reproduced (None when it was)."""

    index: int
    text: str
    result: ActionResult
    backends: str
    problem: str | None


@dataclass(frozen=True, eq=False)
class Transfer:
    """A description replayed on `target`: the scaled task, the start configuration and how
    it was found, each action's replay, and the joined, validated trajectory of the
    reproduced actions (`task_result`: the same as a plan result for `result_to_json`)."""

    description: Description
    target: Arm
    ratio: float
    task: Task
    q_start: np.ndarray
    start_from: str
    replays: tuple[ActionReplay, ...]
    task_result: TaskResult
    problems: tuple[str, ...] = field(default=())

    @property
    def ok(self) -> bool:
        return self.task_result.status is TaskStatus.SOLVED

    def wrist_errors(self) -> dict[str, float]:
        """How far the replay is from the recording, its positions scaled by k:
        `hausdorff` [m] (symmetric Hausdorff distance of the two wrist-centre paths as point
        sets), `end` [m] (of the last wrist positions), `goal_max` [m] (the largest distance
        between a segment's recorded end wrist position, scaled, and the replayed
        segment's end), `orientation_max` [rad] (the same for O_w: the largest angle of
        R_replayed R_recordedᵀ at segment ends). Segments of actions not reproduced are
        left out of the last two."""
        recorded = self.description.series.P_w * self.ratio
        replayed = _wrist_path(self.target, self.task_result.trajectory)
        hausdorff = max(
            directed_hausdorff(recorded, replayed)[0], directed_hausdorff(replayed, recorded)[0]
        )
        ends, turns = [], []
        fits = self.description.actions
        for replay in self.replays:
            if replay.problem is not None:
                continue
            for fit, record in zip(fits[replay.index], replay.result.segments, strict=False):
                end = self.target.cpsa(record.result.q_final)
                index = fit.window.stop
                ends.append(float(np.linalg.norm(end.P_w - recorded[index])))
                turn = end.O_w @ self.description.series.O_w[index].T
                turns.append(float(np.arccos(np.clip((np.trace(turn) - 1.0) / 2.0, -1.0, 1.0))))
        return {
            "hausdorff": float(hausdorff),
            "end": float(np.linalg.norm(replayed[-1] - recorded[-1])),
            "goal_max": max(ends) if ends else float("nan"),
            "orientation_max": max(turns) if turns else float("nan"),
        }


def _wrist_path(arm: Arm, trajectory: JointTrajectory) -> np.ndarray:
    return np.array([arm.cpsa(q).P_w for q in trajectory.q])


def start_configuration(
    description: Description, target: Arm, ratio: float, world: CollisionWorld
) -> tuple[np.ndarray, str]:
    """The target's start: the recording's first state scaled, by CPSA IK or else HAT IK
    (module docstring); raises InputError when neither gives a free configuration."""
    cpsa, hat = description.start_states
    tried = []
    for name, solve in (
        (
            "CPSA",
            lambda: target.ik_cpsa(
                CpsaState.trusted(cpsa.P_w * ratio, cpsa.O_w, cpsa.theta_sw), target.home
            ),
        ),
        (
            "HAT",
            lambda: target.ik_hat(
                HatState.trusted_frames(hat.O_s, hat.theta_e, hat.O_w), target.home
            ),
        ),
    ):
        try:
            q = np.asarray(solve(), dtype=float)
        except A2mlError as exc:
            tried.append(f"{name}: {exc}")
            continue
        if world.in_collision(q):
            tried.append(f"{name}: the start configuration collides")
            continue
        return q, name
    raise InputError(
        f"{target.name} cannot take the recording's start state ({'; '.join(tried)})",
        Location(description.recording.source),
    )


def _problem(result: ActionResult) -> str:
    """Why an action was not reproduced, in a few words, then the planner's message."""
    cause = result.cause or result.status
    if result.blocking or cause == "collision":
        what = f"a collision (with {', '.join(result.blocking) or 'the arm itself'})"
    elif cause == "limits" or "limit" in result.message:
        what = "a joint limit"
    else:
        what = {"unsafe": "a limit or a collision on the way", "unreachable": "out of reach"}.get(
            cause, cause
        )
    return f"{what}: {result.message}"


def _replay_action(
    target: Arm, world: CollisionWorld, q: np.ndarray, action: Action, seed: int
) -> tuple[ActionResult, str]:
    qp_only = ["qp"] * len(action.segments)
    result = plan_action(
        target, world, q, action, backend=qp_only, timeout_s=ACTION_BUDGET, seed=seed
    )
    if result.ok:
        return result, "qp"
    retry = plan_action(
        target, world, q, action, backend="auto", timeout_s=ACTION_BUDGET, seed=seed
    )
    return (retry, "qp, then auto") if retry.ok else (result, "qp; auto failed too")


def replay(
    description: Description,
    target: Arm,
    scene: Scene | None = None,
    *,
    axes: str = "arm",
    seed: int = 0,
) -> Transfer:
    """Replay `description` on `target` in `scene` (base frame of the target; default none),
    r and l of rotations taken as `axes` says (`AXES`). Returns a Transfer; actions that
    cannot be reproduced are reported in it."""
    if axes not in AXES:
        raise UnknownNameError("axes", axes, AXES)
    based = scene if scene is not None else Scene()
    world = CollisionWorld(target, based)
    ratio = length_ratio(description.arm, target)
    shoulders = _recorded_shoulders(description) if axes == "base" else None
    task = scaled_task(description.task, ratio, shoulders)
    q_start, start_from = start_configuration(description, target, ratio, world)
    objects = {body.name: body.pose for body in based.objects}
    replayed = _replay_actions(task, target, world, q_start, seed, objects)
    task_result = _transfer_result(description, target, based, world, q_start, replayed)
    return Transfer(
        description=description,
        target=target,
        ratio=ratio,
        task=task,
        q_start=q_start,
        start_from=start_from,
        replays=tuple(replayed.replays),
        task_result=task_result,
        problems=tuple(replayed.problems),
    )


def _recorded_shoulders(description: Description) -> list[list[np.ndarray]]:
    """O_s at each fitted segment's start, per action (axes "base": the source's r, l)."""
    series = description.series
    return [[series.O_s[fit.window.start] for fit in action] for action in description.actions]


@dataclass
class _Replayed:
    """The actions replayed so far: each one's replay, the step records and time-shifted
    trajectories of the reproduced ones, and the problems of the others."""

    replays: list[ActionReplay] = field(default_factory=list)
    steps: list[StepRecord] = field(default_factory=list)
    pieces: list[JointTrajectory] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)


def _replay_actions(
    task: Task,
    target: Arm,
    world: CollisionWorld,
    q_start: np.ndarray,
    seed: int,
    objects: dict[str, Pose],
) -> _Replayed:
    """Each action planned from where the last reproduced one ended; one that cannot be
    reproduced is reported and skipped. `objects`: the scene's poses (nothing is moved)."""
    replayed = _Replayed()
    q = q_start
    clock = 0.0
    for index, action in enumerate(task.actions):
        result, backends = _replay_action(target, world, q, action, seed + index)
        problem = None if result.ok else _problem(result)
        replayed.replays.append(
            ActionReplay(
                index=index,
                text=to_text(action),
                result=result,
                backends=backends,
                problem=problem,
            )
        )
        if problem is not None:
            replayed.problems.append(f"action {index + 1}: {problem}")
            continue
        trajectory = result.trajectory.shifted(clock - result.trajectory.t_start)
        replayed.pieces.append(trajectory)
        replayed.steps.append(
            StepRecord(
                index=len(replayed.steps),
                action=GroundAction(f"transferred-action-{index + 1}"),
                annotation=None,
                result=result,
                t_start=clock,
                t_end=clock + trajectory.duration,
                carried={},
                objects_after=objects,
                held_after=(),
            )
        )
        clock += trajectory.duration
        q = result.q_final
    return replayed


def _transfer_result(
    description: Description,
    target: Arm,
    based: Scene,
    world: CollisionWorld,
    q_start: np.ndarray,
    replayed: _Replayed,
) -> TaskResult:
    """The reproduced actions joined and validated, as a plan result (`result_to_json`)."""
    pieces = replayed.pieces
    joined = pieces[0] if pieces else JointTrajectory.stationary(q_start)
    for piece in pieces[1:]:
        joined = joined.then(piece)
    report = validate_trajectory(target, world, joined)
    problems = replayed.problems
    solved = not problems and report.ok
    message = "; ".join(problems) if problems else ""
    if not report.ok:
        message = f"{message}; the joined trajectory fails validation: {report.first_violation}"
    verification: dict[str, Any] = {
        "ok": report.ok,
        "max_limit_violation": report.max_limit_violation,
        "max_velocity_ratio": report.max_velocity_ratio,
        "min_clearance": report.min_clearance if np.isfinite(report.min_clearance) else None,
        "checks": report.checks,
    }
    return TaskResult(
        status=TaskStatus.SOLVED if solved else TaskStatus.GEOMETRIC_FAILURE,
        arm=target,
        scene=based,
        q_start=q_start,
        steps=tuple(replayed.steps),
        trajectory=joined,
        replans=(),
        verification=verification,
        timings={"total_s": sum(r.result.timings.get("total_s", 0.0) for r in replayed.replays)},
        message=message,
        planner="none",  # no symbolic planning: the actions are the description's
        backend="qp",
        domain="transfer",
        problem=description.recording.source,
    )
