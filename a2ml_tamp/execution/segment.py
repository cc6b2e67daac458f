"""One segment refined: its solvers tried in turn within the time left, each answer judged
(stretched for timing faults, soft holds accepted, a soft path followed, ends within the
tolerances, no thrashing; a reached QP motion whose variables progress unevenly rebuilt
as the A²ML path through its own path, else as two movements through where a collision
damper let go of it), a thrashing search given other seeds, a QP
stalled against its soft holds tried again with them given way (by the RRT where they give
way on another IK branch), until one finishes it."""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.execution.acceptance import (
    THRASHING_RESEARCHES,
    not_thrashing,
    on_target_or_stalled,
    slowed_down,
)
from a2ml_tamp.execution.contact_exit import through_contact_exit
from a2ml_tamp.execution.qp_as_corridor import qp_as_corridor
from a2ml_tamp.execution.soft_holds import (
    accept_soft_holds,
    relax_soft_holds,
    relaxed_completion,
)
from a2ml_tamp.execution.soft_paths import followed_in_one_bell, reached_in_one_bell
from a2ml_tamp.execution.solver_choice import SolverCache
from a2ml_tamp.language import Segment
from a2ml_tamp.scene import CollisionWorld

RESEED = 7919  # seed step between the searches (and the decompositions) of one action
MIN_ATTEMPT_TIME = 0.05  # [s] a solver is not started with less time than this


@dataclass(frozen=True)
class SegmentTask:
    """One segment of a decomposition to solve from `q_start`: `segment` has its T; `soft`
    are its soft holds; `soft_path`: its path may stop short (types V, VII); the attempts
    share the time to `deadline` (`time.perf_counter()`), each at most `segment_budget` s."""

    arm: Arm
    world: CollisionWorld
    segment: Segment
    q_start: np.ndarray
    index: int
    soft: frozenset[Any]
    soft_path: bool
    seed: int
    safety_distance: float
    deadline: float
    segment_budget: float
    predicted: np.ndarray | None = None
    """The configuration the decomposition predicts the action to end in (its optimisers'
    IK, nearest the start), if it computed one."""


@dataclass(frozen=True)
class SegmentOutcome:
    """The last answer (None: no solver had time to start), the solver that gave it, and
    every attempt as (solver, status, its reason in full)."""

    result: SegmentResult | None
    backend: str
    attempts: tuple[tuple[str, str, str], ...]


def solve_segment(task: SegmentTask, order: list[str], solvers: SolverCache) -> SegmentOutcome:
    """The solvers of `order` tried in turn on `task` until one finishes the segment. A QP
    that stalls while holding soft holds is tried once more with them given way (`_retry`,
    `_retried`)."""
    attempts: list[tuple[str, str, str]] = []
    result: SegmentResult | None = None
    used = order[0]
    tries: list[tuple[str, int, Retry | None]] = [(name, 0, None) for name in order]
    while tries:
        name, reseed, retry = tries.pop(0)
        remaining = min(task.deadline - time.perf_counter(), task.segment_budget)
        if remaining <= MIN_ATTEMPT_TIME:
            break
        target, soft = _target(task, name) if retry is None else (retry.target, frozenset())
        if target is None:
            continue
        result = solvers.get(name, soft).solve(
            task.arm,
            task.world,
            target,
            task.q_start,
            time_budget=remaining,
            seed=task.seed + task.index + reseed * RESEED,
        )
        used = name
        result = _judged(task, name, target, result, solvers)
        attempts.append((name, result.status.value, result.message))
        if result.done:
            break
        thrashing = result.status is SegmentStatus.THRASHING and name == "rrt"
        if thrashing and reseed < THRASHING_RESEARCHES:  # another search may do better
            tries.insert(0, (name, reseed + 1, None))
        elif _retry(task, name, retry is not None, result):
            again = _retried(task, result.q_final, order)
            if again is not None:
                tries.insert(0, (again[0], reseed, again[1]))
    return SegmentOutcome(result=result, backend=used, attempts=tuple(attempts))


@dataclass(frozen=True)
class Retry:
    """A retry's segment: its soft holds given way, at the completion `q`."""

    target: Segment
    q: np.ndarray


def _retry(task: SegmentTask, name: str, retried: bool, result: SegmentResult) -> bool:
    """Whether the QP is tried again with the soft holds given way: it stalled (a joint limit
    between its soft-held values and its goals) on its first try of a segment with soft
    holds. Its goals then become the completion nearest the configuration the decomposition
    predicts the action to end in, else nearest where it stalled (`_target`), and the QP's
    continuous motion keeps the start's IK branch. (The RRT plans to the IK branch of that
    completion nearest the start, which can be another, as far from the start — Centauro's
    raise-hand of wave_and_point: two branches 14.0 rad² away — and the branch decides what
    the next segments and actions can do: there, every later one stalled on j_arm2_1 or
    j_arm2_2. Nearest the stall alone is not enough: the Panda's drop of push_box then
    ended where its MS2 could not turn the swivel to G3 past panda_joint5.)"""
    stalled = result.status is SegmentStatus.STALLED and len(result.trajectory) > 1
    return name == "qp" and not retried and bool(task.soft) and stalled


def _retried(
    task: SegmentTask, stalled_at: np.ndarray, order: list[str]
) -> tuple[str, Retry] | None:
    """The solver and segment of the retry (`_retry`): the soft holds given way at the
    completion nearest the predicted end, else nearest where the QP stalled (None: no such
    completion, the retry is skipped); by the QP when the completion lies on the start's IK
    branch (`Arm.branch_of`), else by the RRT if it is in `order`: the QP's continuous
    motion reaches another branch only through a singularity, and goes round it (the
    Panda's drop of push_box: its completion on the other wrist branch, past q6 = π, J_cs's
    least singular value 0.002 on the way; joints 5 and 7 swung 4.3 and 4.1 rad, 6.93 rad
    for 2.31 straight, O_w 8 peaks); the RRT plans in joint space through it, its A²ML
    path split where the wrist crosses (`via_path`)."""
    near = stalled_at if task.predicted is None else task.predicted
    relaxed = relaxed_completion(
        task.arm, task.world, task.segment, task.soft, near, task.safety_distance
    )
    if relaxed is None:
        return None
    retry = Retry(*relaxed)
    same = task.arm.branch_of(retry.q) == task.arm.branch_of(task.q_start)
    return ("qp" if same or "rrt" not in order else "rrt"), retry


def _target(task: SegmentTask, name: str) -> tuple[Segment | None, frozenset[Any]]:
    """The segment a solver is given and its soft holds: as decomposed; the RRT's with the
    soft holds given way at the completion nearest the start."""
    if name == "rrt" and task.soft:
        relaxed = relax_soft_holds(
            task.arm, task.world, task.segment, task.soft, task.q_start, task.safety_distance
        )
        return relaxed or task.segment, task.soft
    return task.segment, task.soft


def _judged(
    task: SegmentTask, name: str, target: Segment, result: SegmentResult, solvers: SolverCache
) -> SegmentResult:
    """A solver's answer as the action sees it (see the module docstring)."""
    arm, world, timed, soft = task.arm, task.world, task.segment, task.soft
    result = slowed_down(arm, world, result, target, soft)
    result = accept_soft_holds(result, timed, soft)
    if task.soft_path and name == "qp" and result.status is SegmentStatus.STALLED:
        # a soft path (types V, VII) is followed as far as it goes (sec. 5.2); the
        # next segment takes the arm to G1 from where it stopped
        result = replace(
            result,
            status=SegmentStatus.FOLLOWED,
            message=f"soft path followed as far as it goes ({result.message})",
        )
        result = followed_in_one_bell(arm, world, result, timed, task.q_start)
    result = on_target_or_stalled(result, timed, soft)
    if name == "qp":  # a damper that took hold mid-way: the realised path in one bell
        result = reached_in_one_bell(arm, world, result, timed)
        remaining = min(task.deadline - time.perf_counter(), task.segment_budget)
        rrt = solvers.get("rrt", frozenset())  # its A²ML path through the QP's path
        result = qp_as_corridor(arm, world, result, target, rrt, max(0.0, remaining))
        remaining = min(task.deadline - time.perf_counter(), task.segment_budget)
        qp = solvers.get("qp", frozenset())  # a damper let go: two movements through there
        result = through_contact_exit(arm, world, result, target, qp, max(0.0, remaining))
    return not_thrashing(arm, world, result)
