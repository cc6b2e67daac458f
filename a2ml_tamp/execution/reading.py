"""The action as a user gives it — one text `GC(A) = {…}; PC(A) = {…}`, the constraints as
objects or texts, or explicit segments — read and decomposed into segments."""

from __future__ import annotations

import re

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.decompose.decomposition import Decomposition, decompose
from a2ml_tamp.errors import A2mlError, InputError, Location
from a2ml_tamp.language import Action, GoalConstraint, PathConstraint, Segment, parse
from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.scene import CollisionWorld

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


def decomposition_of(
    arm: Arm,
    world: CollisionWorld,
    q_start: np.ndarray,
    action: str | Action | Segment | None,
    goal: GoalConstraint | str | None,
    path: PathConstraint | str | None,
    seed: int,
    safety_distance: float,
) -> Decomposition:
    """The decomposition of the action given as `action` (a text or segments) or as
    `goal`/`path` constraints (objects or texts), with the optimisers' `seed`."""
    if action is not None and (goal is not None or path is not None):
        raise A2mlError("give either an action (text or segments) or goal/path constraints")
    given: object = action
    if isinstance(action, str):
        stripped = action.lstrip()
        if stripped.startswith(("GC", "PC")):
            goal, path = parse_constraints(action)
            given = None
        else:
            given = parse(action, source="<action>")
    if isinstance(given, Segment):
        given = Action((given,))
    if isinstance(given, Action):
        return Decomposition(
            type=ActionType.I,
            goal=GoalConstraint(),
            path=PathConstraint(),
            action=given,
            notes=("explicit segments",),
        )
    if given is not None:
        raise A2mlError(f"an action is a text, an Action or a Segment, got {type(given).__name__}")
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
