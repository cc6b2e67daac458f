"""Grounding: the same structure with every value expression evaluated (the step from an
annotated PDDL action to numbers). Unknown parameters (None) stay unknown; the values are
validated as they are put in place, and errors are located at the expression that gave them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TypeVar, cast

from a2ml_tamp.errors import A2mlError, InputError, Location
from a2ml_tamp.language.constraints import GoalConstraint, PathConstraint
from a2ml_tamp.language.expressions import Expr, Resolver, evaluate
from a2ml_tamp.language.features import Feature, Linear, Rotation
from a2ml_tamp.language.primitives import BasicPrimitive, Primitive
from a2ml_tamp.language.structure import Action, Segment, Task
from a2ml_tamp.language.values import as_float, as_goal, as_vector3

Groundable = BasicPrimitive | Primitive | Segment | Action | Task | GoalConstraint | PathConstraint
_G = TypeVar("_G", bound=Groundable)
_V = TypeVar("_V")


def ground(obj: _G, resolver: Resolver) -> _G:
    """`obj` with all its expressions evaluated by `resolver` (see expressions.Resolver)."""
    return cast(_G, _ground(obj, resolver))


def _ground(obj: Groundable, resolver: Resolver) -> Groundable:
    if isinstance(obj, BasicPrimitive):
        return _basic(obj, resolver)
    if isinstance(obj, Primitive):
        return Primitive(tuple(_basic(b, resolver) for b in obj.basics))
    if isinstance(obj, Segment):
        rest = ground(obj.complement, resolver) if obj.complement is not None else None
        return Segment(ground(obj.primitive, resolver), rest)
    if isinstance(obj, Action):
        return Action(tuple(ground(s, resolver) for s in obj.segments), obj.overlaps)
    if isinstance(obj, Task):
        return Task(tuple(ground(a, resolver) for a in obj.actions))
    if isinstance(obj, GoalConstraint):
        return GoalConstraint(*(ground(g, resolver) for g in obj.goals))
    if isinstance(obj, PathConstraint):
        path = ground(obj.primitive, resolver) if obj.primitive is not None else None
        return PathConstraint(path, obj.strength)
    raise A2mlError(f"cannot ground a {type(obj).__name__}")


def _basic(basic: BasicPrimitive, resolver: Resolver) -> BasicPrimitive:
    what = basic.variable.symbol
    goal, size, duration = basic.goal, basic.size, basic.duration
    if isinstance(goal, Expr):
        goal = _located(goal, lambda v: as_goal(basic.variable, v), resolver)
    if isinstance(size, Expr):
        size = _located(size, lambda v: as_float(v, f"S of {what}"), resolver)
    if isinstance(duration, Expr):
        duration = _located(duration, lambda v: _positive(as_float(v, f"T of {what}")), resolver)
    feature = _feature(basic.feature, resolver) if basic.feature is not None else None
    return replace(basic, goal=goal, feature=feature, size=size, duration=duration)


def _feature(feature: Feature, resolver: Resolver) -> Feature:
    if isinstance(feature, Linear) and isinstance(feature.direction, Expr):
        return _located(feature.direction, lambda v: Linear(as_vector3(v, "d")), resolver)
    if isinstance(feature, Rotation) and isinstance(feature.axis, Expr):
        return _located(feature.axis, lambda v: Rotation(as_vector3(v, "the axis")), resolver)
    return feature


def _positive(value: float) -> float:
    if value <= 0.0:
        raise InputError(f"the duration T must be positive, got {value!r} s")
    return value


def _located(expr: Expr, convert: Callable[[object], _V], resolver: Resolver) -> _V:
    """convert(evaluate(expr)), with conversion errors located at the expression."""
    value = evaluate(expr, resolver)
    try:
        return convert(value)
    except InputError as error:
        raise InputError(error.message, expr.location or Location()) from error
