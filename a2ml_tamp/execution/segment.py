"""One segment refined: its solvers tried in turn within the time left, each answer judged
(stretched for timing faults, soft holds accepted, a soft path followed, ends within the
tolerances, no thrashing), a thrashing search given other seeds, until one finishes it."""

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
from a2ml_tamp.execution.soft_holds import accept_soft_holds, relax_soft_holds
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


@dataclass(frozen=True)
class SegmentOutcome:
    """The last answer (None: no solver had time to start), the solver that gave it, and
    every attempt as (solver, status, its reason in full)."""

    result: SegmentResult | None
    backend: str
    attempts: tuple[tuple[str, str, str], ...]


def solve_segment(task: SegmentTask, order: list[str], solvers: SolverCache) -> SegmentOutcome:
    """The solvers of `order` tried in turn on `task` until one finishes the segment."""
    attempts: list[tuple[str, str, str]] = []
    result: SegmentResult | None = None
    used = order[0]
    tries = [(name, 0) for name in order]
    while tries:
        name, reseed = tries.pop(0)
        remaining = min(task.deadline - time.perf_counter(), task.segment_budget)
        if remaining <= MIN_ATTEMPT_TIME:
            break
        target = task.segment
        if name == "rrt" and task.soft:
            relaxed = relax_soft_holds(
                task.arm, task.world, task.segment, task.soft, task.q_start, task.safety_distance
            )
            target = relaxed or task.segment
        result = solvers.get(name, task.soft).solve(
            task.arm,
            task.world,
            target,
            task.q_start,
            time_budget=remaining,
            seed=task.seed + task.index + reseed * RESEED,
        )
        used = name
        result = _judged(task, name, target, result)
        attempts.append((name, result.status.value, result.message))
        if result.done:
            break
        thrashing = result.status is SegmentStatus.THRASHING and name == "rrt"
        if thrashing and reseed < THRASHING_RESEARCHES:  # another search may do better
            tries.insert(0, (name, reseed + 1))
    return SegmentOutcome(result=result, backend=used, attempts=tuple(attempts))


def _judged(task: SegmentTask, name: str, target: Segment, result: SegmentResult) -> SegmentResult:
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
    return not_thrashing(arm, world, result)
