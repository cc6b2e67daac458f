"""Soft holds (the decomposition's "keep the rest" of types III-VII, see `Decomposition`):
held only as far as the segment's goals allow. The QP weighs them low; a sampling planner
gets them as goals at the nearest completion (so does the QP's retry after a stall,
`execution.segment`); a stalled QP segment that meets every goal and user path is reached,
its soft holds having given way."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.decompose.optimizers import ConfigurationSearch, nearest_completion
from a2ml_tamp.execution.acceptance import on_target
from a2ml_tamp.language import Kind, Primitive, Segment
from a2ml_tamp.motion.state_values import goal_primitive, goal_values
from a2ml_tamp.scene import CollisionWorld

SOFT_HOLD_WEIGHT = 0.05  # QP weight of a soft hold: below a goal's weight even at its dip


def soft_hold_settings(name: str, settings: dict[str, Any], soft: frozenset[Any]) -> dict[str, Any]:
    """A solver's settings for a segment with soft holds: the QP's weights of the soft-held
    variables at SOFT_HOLD_WEIGHT (copies: the caller's dicts are left as they were)."""
    settings = dict(settings)
    if name == "qp" and soft:
        weights = dict(settings.get("weights", {}))
        variables = dict(weights.get("variables", {}))
        variables.update({v.symbol: SOFT_HOLD_WEIGHT for v in soft})
        weights["variables"] = variables
        settings["weights"] = weights
    return settings


def accept_soft_holds(
    result: SegmentResult, segment: Segment, soft: frozenset[Any]
) -> SegmentResult:
    """A stalled QP segment whose goals and user paths are all met is accomplished: only
    its soft holds (the decomposition's "keep the rest") gave way (see Decomposition)."""
    if result.status is not SegmentStatus.STALLED or not soft or result.backend != "qp":
        return result
    if not on_target(result, segment, soft):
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


def relax_soft_holds(
    arm: Arm,
    world: CollisionWorld,
    segment: Segment,
    soft: frozenset[Any],
    q: np.ndarray,
    safety_distance: float,
) -> Segment | None:
    """The segment for a sampling planner with its soft holds given way: they become goals
    at the completion of the segment's goals nearest (in joint space) `q` — the start: what
    the QP's low weights do; for the QP's retry, the predicted end or where it stalled.
    None when there is no such completion (or nothing to relax)."""
    relaxed = relaxed_completion(arm, world, segment, soft, q, safety_distance)
    return None if relaxed is None else relaxed[0]


def relaxed_completion(
    arm: Arm,
    world: CollisionWorld,
    segment: Segment,
    soft: frozenset[Any],
    q: np.ndarray,
    safety_distance: float,
) -> tuple[Segment, np.ndarray] | None:
    """`relax_soft_holds`'s segment and the configuration of its completion."""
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
    assert completion.q is not None  # feasible
    rest = goal_primitive(dict(completion.values)).with_duration(segment.duration)
    return Segment(Primitive(tuple(goals)), rest), completion.q
