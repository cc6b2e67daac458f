"""The normal form of the A²ML notation: one text per structure, parsed back to the same value.

Rules of the normal form (the parser accepts much more, see NOTATION.md):
- ASCII symbols; variables of a primitive in their space's order (eq. 4, lines 12-13);
- a parameter that is unknown (None) is left out: `Os^p(rotation, axis=r)` has S and T unknown;
- a primitive of one kind is one head, `Ow Pw^g(...)`; of mixed kinds, a group `(A^g +Pa B^p)`;
- a segment is `MP +Pa X^-k(...)` with the complement shorthand of eq. 12 when it applies;
- numbers are the shortest text that reads back as the same float; integers print bare.
"""

from __future__ import annotations

import math

from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language.constraints import GoalConstraint, PathConstraint
from a2ml_tamp.language.expressions import (
    Binary,
    Call,
    Expr,
    Field,
    Name,
    Negate,
    Number,
    OrientationExpr,
    Parameter,
    Vector,
)
from a2ml_tamp.language.features import Axis, Feature, Linear, Rotation, Void
from a2ml_tamp.language.primitives import BasicPrimitive, Primitive
from a2ml_tamp.language.structure import Action, Segment, Task
from a2ml_tamp.language.values import AXIS_NAMES, Orientation, Position
from a2ml_tamp.language.variables import Kind, StateVariable, ValueKind

Printable = BasicPrimitive | Primitive | Segment | Action | Task | GoalConstraint | PathConstraint


def to_text(obj: Printable | Expr) -> str:
    """The normal form of `obj` in the A²ML notation."""
    if isinstance(obj, Task):
        return "\n+Se ".join(_action(a) for a in obj.actions)
    if isinstance(obj, Action):
        return _action(obj)
    if isinstance(obj, Segment):
        return _segment(obj)
    if isinstance(obj, Primitive):
        return _primitive(obj)
    if isinstance(obj, BasicPrimitive):
        return _primitive(Primitive((obj,)))
    if isinstance(obj, GoalConstraint):
        if obj.primary is None:
            return "void"
        goals = " // ".join(_primitive(g) for g in obj.goals)
        return "{" + goals + "}"
    if isinstance(obj, PathConstraint):
        if obj.primitive is None:
            return "void"
        strength = f", {obj.strength.value}" if obj.strength is not None else ""
        return "{" + _primitive(obj.primitive) + strength + "}"
    if isinstance(obj, Expr):
        return _expr(obj)
    raise A2mlError(f"cannot write a {type(obj).__name__} in the A²ML notation")


def format_number(x: float) -> str:
    """The shortest text that parses back to exactly `x` ('2' for 2.0, '-0.0' kept)."""
    if x == 0.0:
        return "-0.0" if math.copysign(1.0, x) < 0 else "0"
    if x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    return repr(x)


def _action(action: Action) -> str:
    parts = [_segment(action.segments[0])]
    for overlap, segment in zip(action.overlaps, action.segments[1:], strict=True):
        connector = "+Tr" if overlap is None else f"+Tr({format_number(overlap)})"
        parts.append(f"  {connector} {_segment(segment)}")
    return "\n".join(parts)


def _segment(segment: Segment) -> str:
    mp, rest = segment.primitive, segment.complement
    text = _primitive(mp)
    if rest is None:
        return text
    if rest.kind is not None and mp.space is not None:
        return f"{text} +Pa {_head(rest.basics, mp.variables, complement=True)}"
    return f"{text} +Pa " + " +Pa ".join(_head(g, _variables(g)) for g in _by_kind(rest))


def _primitive(primitive: Primitive) -> str:
    if primitive.kind is not None:
        return _head(primitive.basics, primitive.variables)
    return "(" + " +Pa ".join(_head(g, _variables(g)) for g in _by_kind(primitive)) + ")"


def _by_kind(primitive: Primitive) -> list[tuple[BasicPrimitive, ...]]:
    groups = [tuple(b for b in primitive.basics if b.kind is kind) for kind in Kind]
    return [group for group in groups if group]


def _variables(basics: tuple[BasicPrimitive, ...]) -> tuple[StateVariable, ...]:
    return tuple(b.variable for b in basics)


def _head(
    basics: tuple[BasicPrimitive, ...],
    head: tuple[StateVariable, ...],
    complement: bool = False,
) -> str:
    kind = basics[0].kind
    text = " ".join(v.symbol for v in head) + ("^-" if complement else "^") + kind.value
    args = _goal_args(basics) if kind is Kind.GOAL else _path_args(basics)
    if basics[0].duration is not None:
        args.append(f"T={_scalar(basics[0].duration)}")
    return text + (f"({', '.join(args)})" if args else "")


def _goal_args(basics: tuple[BasicPrimitive, ...]) -> list[str]:
    if len(basics) == 1:
        basic = basics[0]
        if basic.goal is None:
            return []
        if isinstance(basic.goal, (Orientation, OrientationExpr)):
            return _orientation_fields(basic.variable, basic.goal)
        return [f"G={_goal(basic.variable, basic.goal)}"]
    return [
        f"{b.variable.symbol}={_goal(b.variable, b.goal)}" for b in basics if b.goal is not None
    ]


def _goal(variable: StateVariable, goal: object) -> str:
    if isinstance(goal, (Orientation, OrientationExpr)):
        return "(" + ", ".join(_orientation_fields(variable, goal)) + ")"
    if isinstance(goal, Position):
        return _vector(goal.xyz)
    if isinstance(goal, Expr):
        return _expr(goal)
    assert variable.value_kind is ValueKind.ANGLE and isinstance(goal, float)
    return format_number(goal)


def _orientation_fields(variable: StateVariable, goal: Orientation | OrientationExpr) -> list[str]:
    if isinstance(goal, OrientationExpr):
        return [f"{key}={_expr(value)}" for key, value in goal.fields]
    first, second = AXIS_NAMES[variable]
    return [f"{first}={_vector(goal.x)}", f"{second}={_vector(goal.y)}"]


def _path_args(basics: tuple[BasicPrimitive, ...]) -> list[str]:
    specs = {(b.feature, b.size) for b in basics}
    if len(specs) == 1:
        return _spec(basics[0].feature, basics[0].size)
    args = []
    for b in basics:
        parts = _spec(b.feature, b.size)
        if len(parts) == 1 and "=" not in parts[0]:
            args.append(f"{b.variable.symbol}={parts[0]}")
        elif parts:
            args.append(f"{b.variable.symbol}=({', '.join(parts)})")
    return args


def _spec(feature: Feature | None, size: float | Expr | None) -> list[str]:
    parts = []
    if feature is not None:
        parts.append(feature.name)
        if isinstance(feature, Linear):
            parts.append(f"d={_vector_or_expr(feature.direction)}")
        elif isinstance(feature, Rotation):
            axis = feature.axis
            parts.append(f"axis={axis.value if isinstance(axis, Axis) else _vector_or_expr(axis)}")
    if size is not None and not isinstance(feature, Void):
        parts.append(f"S={_scalar(size)}")
    return parts


def _scalar(value: float | Expr) -> str:
    return _expr(value) if isinstance(value, Expr) else format_number(value)


def _vector(values: tuple[float, ...]) -> str:
    return "[" + ", ".join(format_number(v) for v in values) + "]"


def _vector_or_expr(value: tuple[float, float, float] | Expr) -> str:
    return _expr(value) if isinstance(value, Expr) else _vector(value)


# precedence: sum 1, product 2, unary 3, postfix and atoms 4
_PRECEDENCE = {"+": 1, "-": 1, "*": 2, "/": 2}


def _expr(expr: Expr, context: int = 0) -> str:
    text, precedence = _expr_with_precedence(expr)
    return f"({text})" if precedence < context else text


def _expr_with_precedence(expr: Expr) -> tuple[str, int]:
    if isinstance(expr, Number):
        text = format_number(expr.value)
        return text, 3 if text.startswith("-") else 4
    if isinstance(expr, Vector):
        return "[" + ", ".join(_expr(item) for item in expr.items) + "]", 4
    if isinstance(expr, Parameter):
        return f"?{expr.name}", 4
    if isinstance(expr, Name):
        return expr.name, 4
    if isinstance(expr, Field):
        return f"{_expr(expr.target, 4)}.{expr.name}", 4
    if isinstance(expr, Call):
        return f"{expr.function}({', '.join(_expr(a) for a in expr.args)})", 4
    if isinstance(expr, Negate):
        operand = _expr(expr.operand, 3)
        return ("- " if operand.startswith("-") else "-") + operand, 3
    if isinstance(expr, Binary):
        precedence = _PRECEDENCE[expr.op]
        # left-associative: the right operand binds tighter, so a - (b - c) keeps its parentheses
        left = _expr(expr.left, precedence)
        right = _expr(expr.right, precedence + 1)
        return f"{left} {expr.op} {right}", precedence
    if isinstance(expr, OrientationExpr):
        return "(" + ", ".join(f"{k}={_expr(v)}" for k, v in expr.fields) + ")", 4
    raise A2mlError(f"not an expression: {expr!r}")
