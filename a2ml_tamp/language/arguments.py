"""The parameters of a primitive in the notation: values, expressions and the slots of eq. 3.

`Reader` turns the value part of a parse tree into expressions (constant ones folded to
numbers and vectors) and bracketed groups. `bind` gives a primitive head's arguments their
meaning: MPB^g(t, G, T) and MPB^p(t, P, S, T), positional as eq. 3 writes them or by name, a
leading time symbol t, t1 ignored, the paper's symbols of unknowns (G5, S3, T1, P3) read as
unknown (None). Errors are InputErrors located at the value that is wrong.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial
from typing import TypeVar

from lark import Token, Tree

from a2ml_tamp.errors import A2mlError, InputError, Location
from a2ml_tamp.language.expressions import (
    ORIENTATION_FIELDS,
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
    fold,
    is_constant,
)
from a2ml_tamp.language.features import FEATURES, Axis, Feature, Linear, Monotonic, Rotation, Void
from a2ml_tamp.language.primitives import BasicPrimitive
from a2ml_tamp.language.values import AXIS_NAMES, Orientation, Position, Vector3, as_vector3
from a2ml_tamp.language.variables import Kind, StateVariable, ValueKind, variable_from_symbol

_T = TypeVar("_T")


def located(location: Location, build: Callable[[], _T]) -> _T:
    """build(), with the language's own errors located at `location` if they are not yet."""
    try:
        return build()
    except InputError as error:
        if error.location.line is not None:
            raise
        raise InputError(error.message, location) from error
    except A2mlError as error:
        raise InputError(str(error), location) from error


@dataclass(frozen=True)
class Arg:
    """A value (an Expr or a Group), where it was written, and where its name was if any."""

    value: object
    location: Location
    key: Location | None = None

    @property
    def name_location(self) -> Location:
        return self.key or self.location


@dataclass(frozen=True)
class Group:
    """A bracketed list of values: (...) or, with braces, the paper's set of features {...}."""

    positional: tuple[Arg, ...]
    keywords: tuple[tuple[str, Arg], ...]
    braces: bool
    location: Location


def unknown(value: object, letter: str) -> bool:
    """Whether `value` is the paper's symbol of an unknown parameter: G, S3, T_1, P₃, t1..."""
    return (
        isinstance(value, Name)
        and re.fullmatch(rf"{letter}(_?\d+|[₀-₉]+)?", value.name) is not None
    )


def _name_of(value: object) -> str | None:
    return value.name if isinstance(value, Name) else None


_NUMBER = re.compile(r"(?P<digits>.*?)(?P<deg>deg|°)?")
_BINARY = {"add": "+", "subtract": "-", "multiply": "*", "divide": "/"}


class Reader:
    """Reads values from the trees of the grammar's `value` and `expr` rules."""

    def __init__(self, source: str) -> None:
        self.source = source

    def at(self, node: Tree | Token) -> Location:
        if isinstance(node, Token):
            return Location(self.source, node.line, node.column)
        if getattr(node.meta, "empty", True):
            return Location(self.source)
        return Location(self.source, node.meta.line, node.meta.column)

    def number(self, token: Token) -> float:
        """A number [m, s, rad]; with the suffix deg or °, degrees turned into radians."""
        match = _NUMBER.fullmatch(str(token))
        assert match is not None
        value = float(match.group("digits"))
        if match.group("deg"):
            value = math.radians(value)
        if not math.isfinite(value):
            raise InputError(f"the number {token!s} is too large", self.at(token))
        return value

    def group(self, tree: Tree, braces: bool) -> Group:
        positional: list[Arg] = []
        keywords: list[tuple[str, Arg]] = []
        for child in tree.children:
            if isinstance(child, Tree) and child.data == "keyword":
                name, value = child.children
                if any(key == str(name) for key, _ in keywords):
                    raise InputError(f"{name} is given twice", self.at(name))
                keywords.append((str(name), Arg(self.value(value), self.at(value), self.at(name))))
            elif keywords:
                raise InputError("positional values come before named ones", self.at(child))
            else:
                positional.append(Arg(self.value(child), self.at(child)))
        return Group(tuple(positional), tuple(keywords), braces, self.at(tree))

    def value(self, node: Tree | Token) -> Expr | Group:
        """An expression, or a bracketed group; `(x)` is the expression x."""
        if isinstance(node, Tree) and node.data == "features":
            return self.group(node, braces=True)
        if isinstance(node, Tree) and node.data == "parenthesised":
            group = self.group(node.children[0], braces=False)
            if len(group.positional) == 1 and not group.keywords:
                return as_expr(group.positional[0])
            return group
        return self.expr(node)

    def expr(self, node: Tree | Token) -> Expr:
        location = self.at(node)
        if isinstance(node, Token):
            raise InputError(f"expected a value, got {node!s}", location)
        data, children = node.data, node.children
        if data == "number":
            token = children[0]
            assert isinstance(token, Token)  # the grammar's number is one NUMBER token
            return Number(self.number(token), location)
        if data == "parameter":
            return Parameter(str(children[0])[1:], location)
        if data == "name":
            text = str(children[0])
            return Name(text[1:-1] if text.startswith("'") else text, location)
        if data == "vector":
            return self.fold(Vector(tuple(self.operand(c) for c in children), location))
        if data == "call":
            name, arguments = children
            group = self.group(arguments, braces=False)
            if group.keywords:
                raise InputError(f"{name}() takes positional arguments only", group.location)
            args = tuple(as_expr(arg) for arg in group.positional)
            return self.fold(Call(str(name), args, location))
        if data == "field":
            target, name = children
            return Field(self.operand(target), str(name), location)
        if data == "negate":
            return self.fold(Negate(self.operand(children[0]), location))
        if data in _BINARY:
            left, right = (self.operand(c) for c in children)
            return self.fold(Binary(_BINARY[data], left, right, location))
        return as_expr(Arg(self.value(node), location))

    def operand(self, node: Tree | Token) -> Expr:
        return as_expr(Arg(self.value(node), self.at(node)))

    @staticmethod
    def fold(expr: Expr) -> Expr:
        return located(expr.location or Location(), lambda: fold(expr))


def as_expr(arg: Arg) -> Expr:
    if isinstance(arg.value, Expr):
        return arg.value
    raise InputError("expected a value here, not a bracketed list", arg.location)


# ---- static shapes: catch a vector where a number goes (and back) before grounding ----------

_SCALAR_FUNCTIONS = ("norm", "dot", "sin", "cos", "tan", "asin", "acos", "atan2", "sqrt")


def _shape(expr: Expr) -> int | None:
    """0 for a number, n for a vector of n, None when only evaluation can tell."""
    if isinstance(expr, Number):
        return 0
    if isinstance(expr, Vector):
        return len(expr.items)
    if isinstance(expr, Negate):
        return _shape(expr.operand)
    if isinstance(expr, Binary):
        left, right = _shape(expr.left), _shape(expr.right)
        if expr.op in "+-":
            return left if left is not None else right
        if expr.op == "*":
            return None if left is None or right is None else max(left, right)
        return left
    if isinstance(expr, Call) and expr.function in _SCALAR_FUNCTIONS:
        return 0
    if isinstance(expr, Call) and expr.function == "cross":
        return 3
    return None


def _shape_words(shape: int | None) -> str:
    return "a number" if shape == 0 else f"a vector of {shape}"


# ---- slots -----------------------------------------------------------------------------------


def scalar(arg: Arg, what: str) -> float | Expr:
    expr = as_expr(arg)
    if isinstance(expr, Number):
        return expr.value
    if _shape(expr) not in (None, 0):
        raise InputError(f"{what} must be a number, got {_shape_words(_shape(expr))}", arg.location)
    return expr


def vector(arg: Arg, what: str, size: int = 3) -> tuple[float, ...] | Expr:
    expr = as_expr(arg)
    if _shape(expr) not in (None, size):
        words = _shape_words(_shape(expr))
        raise InputError(f"{what} must be a vector of {size} numbers, got {words}", arg.location)
    if isinstance(expr, Vector) and is_constant(expr):
        return tuple(item.value for item in expr.items if isinstance(item, Number))
    return expr


def vector3(arg: Arg, what: str) -> Vector3 | Expr:
    value = vector(arg, what)
    if isinstance(value, Expr):
        return value
    x, y, z = value
    return (x, y, z)


def duration(arg: Arg) -> float | Expr | None:
    if unknown(arg.value, "T"):
        return None
    value = scalar(arg, "the duration T")
    if isinstance(value, float) and value <= 0.0:
        raise InputError(f"the duration T must be positive, got {value!r} s", arg.location)
    return value


def size(arg: Arg) -> float | Expr | None:
    return None if unknown(arg.value, "S") else scalar(arg, "the size S")


def _orientation_hint(variable: StateVariable) -> str:
    return "(" + ", ".join(f"{axis}=[...]" for axis in AXIS_NAMES[variable]) + ")"


def goal(variable: StateVariable, arg: Arg) -> Position | Orientation | float | Expr | None:
    """A goal G of `variable`, or None for an unknown symbol (G, G5)."""
    if unknown(arg.value, "G"):
        return None
    what = f"the goal of {variable.symbol}"
    if variable.value_kind is ValueKind.ROTATION:
        if isinstance(arg.value, Group):
            return orientation(variable, arg.value)
        expr = as_expr(arg)
        if _shape(expr) is not None:
            raise InputError(
                f"{what} is an orientation, e.g. {_orientation_hint(variable)}", arg.location
            )
        return expr
    if variable.value_kind is ValueKind.VECTOR3:
        position = vector3(arg, what)
        return position if isinstance(position, Expr) else Position(position)
    return scalar(arg, what)


def orientation(variable: StateVariable, group: Group) -> Orientation | OrientationExpr:
    """(f=.., p=..) for O_w, (r=.., l=..) for O_s, (rpy=[roll, pitch, yaw]) or
    (quat_xyzw=[x, y, z, w])."""
    if group.positional or group.braces:
        raise InputError(
            f"write an orientation by name, e.g. {_orientation_hint(variable)}", group.location
        )
    given = dict(group.keywords)
    ways = [AXIS_NAMES[variable], *ORIENTATION_FIELDS[2:]]
    keys = next((way for way in ways if set(way) == set(given)), None)
    if keys is None:
        options = " or ".join("(" + ", ".join(f"{k}=..." for k in way) + ")" for way in ways)
        raise InputError(f"{variable.symbol} is written {options}", group.location)
    values = [vector(given[key], key, 4 if key == "quat_xyzw" else 3) for key in keys]
    constants = [v for v in values if not isinstance(v, Expr)]
    if len(constants) == len(values):
        if keys == ("rpy",):
            return located(group.location, lambda: Orientation.from_rpy(*constants[0]))
        if keys == ("quat_xyzw",):
            return located(group.location, lambda: Orientation.from_quaternion(constants[0]))
        x = as_vector3(constants[0], "an orientation's first axis")
        y = as_vector3(constants[1], "an orientation's second axis")
        return located(group.location, lambda: Orientation(x, y))
    fields = tuple(
        (key, v if isinstance(v, Expr) else Vector(tuple(Number(x) for x in v)))
        for key, v in zip(keys, values, strict=True)
    )
    return OrientationExpr(fields, group.location)


def feature(arg: Arg, params: dict[str, Arg]) -> Feature | None:
    """A feature P: its name ('void', 'linear' with d=, 'rotation' with axis=, 'monotonic'),
    the paper's set {name, parameter}, or an unknown symbol (P, P3)."""
    params = dict(params)
    value, location = arg.value, arg.location
    extra_positional: Arg | None = None
    if isinstance(value, Group):
        if not value.positional or len(value.positional) > 2:
            raise InputError("a set of features is {name} or {name, parameter}", value.location)
        params.update(value.keywords)
        if len(value.positional) == 2:
            extra_positional = value.positional[1]
        first = value.positional[0]
        value, location = first.value, first.location
    if unknown(value, "P"):
        if params or extra_positional:
            raise InputError("an unknown feature P has no parameters", location)
        return None
    name = _name_of(value)
    if name not in FEATURES:
        raise InputError(
            f"unknown path feature {name or 'value'}; valid: {', '.join(FEATURES)}", location
        )
    wanted = {"linear": "d", "rotation": "axis"}.get(name)
    if extra_positional is not None:
        if wanted is None or wanted in params:
            raise InputError(
                f"'{name}' takes {'no' if wanted is None else 'one'} parameter",
                extra_positional.location,
            )
        params[wanted] = extra_positional
    for key, item in params.items():
        if key != wanted:
            raise InputError(f"'{name}' has no parameter {key}", item.name_location)
    if wanted is not None and wanted not in params:
        raise InputError(f"a '{name}' path needs {wanted}=...", location)
    if name == "linear":
        given = params["d"]
        return located(given.location, lambda: Linear(vector3(given, "the direction d")))
    if name == "rotation":
        given = params["axis"]
        return located(given.location, lambda: Rotation(axis(given)))
    without: dict[str, Callable[[], Feature]] = {"void": Void, "monotonic": Monotonic}
    return without[name]()


def axis(arg: Arg) -> Axis | Vector3 | Expr:
    """r, l, z_b, -z_b, a vector, or an expression."""
    name = _name_of(arg.value)
    if name in ("r", "l", "z_b"):
        return Axis(name)
    if isinstance(arg.value, Negate):
        inner = _name_of(arg.value.operand)
        if inner == "z_b":
            return Axis.MINUS_Z_B
        if inner in ("r", "l"):
            raise InputError(
                f"write axis={inner} with a negative S to turn about -{inner}", arg.location
            )
    return vector3(arg, "the rotation axis")


# ---- binding a primitive's arguments (eq. 3) ---------------------------------------------------


def bind(
    group: Group, targets: tuple[StateVariable, ...], kind: Kind, head: str, location: Location
) -> tuple[BasicPrimitive, ...]:
    """The basic primitives that the arguments `group` of the primitive `head` describe."""
    positional = list(group.positional)
    if positional and unknown(positional[0].value, "t"):
        positional.pop(0)  # eq. 3's time variable t, t1, ...: the primitive's own clock
    if kind is Kind.GOAL:
        return _bind_goal(positional, group, targets, head, location)
    return _bind_path(positional, group.keywords, targets, head, location)


def _bind_goal(
    positional: list[Arg],
    group: Group,
    targets: tuple[StateVariable, ...],
    head: str,
    location: Location,
) -> tuple[BasicPrimitive, ...]:
    """X^g(t, G, T): positional G, T; by name G=, T=, a variable (Pw=...), or for a single
    orientation its axes (f=, p= / r=, l=), rpy= or quat_xyzw=."""
    if len(positional) > 2:
        raise InputError(
            f"{head}(t, G, T) takes at most G and T, got {len(positional)} values",
            positional[2].location,
        )
    slots = dict(zip(("G", "T"), positional, strict=False))
    goals: dict[StateVariable, Arg] = {}
    fields: list[tuple[str, Arg]] = []
    single = targets[0] if len(targets) == 1 else None
    axis_words = {word for way in ORIENTATION_FIELDS for word in way}
    for key, arg in group.keywords:
        variable = variable_from_symbol(key)
        if key in ("G", "T"):
            if key in slots:
                raise InputError(f"{key} is given twice", arg.name_location)
            slots[key] = arg
        elif variable in targets:
            goals[variable] = arg
        elif single is not None and single.value_kind is ValueKind.ROTATION and key in axis_words:
            fields.append((key, arg))
        else:
            raise InputError(
                f"{head} has no parameter {key!r}; it takes {_goal_names(targets)}",
                arg.name_location,
            )
    if single is not None and fields:
        goals[single] = Arg(Group((), tuple(fields), False, group.location), group.location)
    if "G" in slots:
        _spread_goal(slots["G"], goals, targets, head)
    time = duration(slots["T"]) if "T" in slots else None
    basics = []
    for variable in targets:
        given = goals.get(variable)
        value = goal(variable, given) if given is not None else None
        where = given.location if given is not None else location
        basics.append(
            located(where, partial(BasicPrimitive, variable, Kind.GOAL, goal=value, duration=time))
        )
    return tuple(basics)


def _spread_goal(
    arg: Arg, goals: dict[StateVariable, Arg], targets: tuple[StateVariable, ...], head: str
) -> None:
    """G of one variable, or of several as (Pw=..., Ow=...), or an unknown symbol."""
    if len(targets) == 1:
        if targets[0] in goals:
            raise InputError(f"the goal of {targets[0].symbol} is given twice", arg.location)
        goals[targets[0]] = arg
        return
    value = arg.value
    if isinstance(value, Group) and not value.positional and not value.braces:
        for key, item in value.keywords:
            variable = variable_from_symbol(key)
            if variable not in targets or variable in goals:
                raise InputError(
                    f"G of {head} has no part {key!r}, or it is given twice", item.name_location
                )
            goals[variable] = item
    elif not unknown(value, "G"):
        parts = ", ".join(f"{v.symbol}=..." for v in targets)
        raise InputError(f"G of {head} is written ({parts})", arg.location)


def _goal_names(targets: tuple[StateVariable, ...]) -> str:
    if len(targets) > 1:
        return ", ".join([v.symbol for v in targets] + ["G", "T"])
    names = ["G", "T"]
    if targets[0].value_kind is ValueKind.ROTATION:
        names += [*AXIS_NAMES[targets[0]], "rpy", "quat_xyzw"]
    return ", ".join(names)


def _bind_path(
    positional: list[Arg],
    keywords: tuple[tuple[str, Arg], ...],
    targets: tuple[StateVariable, ...],
    head: str,
    location: Location,
) -> tuple[BasicPrimitive, ...]:
    """X^p(t, P, S, T): positional P, S, T; by name P=, S=, T=, the feature's d= or axis=, or
    one path per variable, Ow=(rotation, axis=l, S=0.3)."""
    shared, per_variable = _split_path(positional, keywords, targets, head, with_duration=True)
    time = duration(shared.pop("T")) if "T" in shared else None
    if per_variable and shared:
        raise InputError(
            "give the path for all the variables or one per variable, not both",
            next(iter(shared.values())).location,
        )
    basics = []
    for variable in targets:
        parts, where = shared, location
        if per_variable:
            spec = per_variable.get(variable)
            parts = _variable_path(variable, spec) if spec is not None else {}
            where = spec.location if spec is not None else location
        path, amount = _feature_and_size(parts)
        basics.append(
            located(
                where,
                partial(
                    BasicPrimitive, variable, Kind.PATH, feature=path, size=amount, duration=time
                ),
            )
        )
    return tuple(basics)


def _split_path(
    positional: list[Arg],
    keywords: tuple[tuple[str, Arg], ...],
    targets: tuple[StateVariable, ...],
    head: str,
    with_duration: bool,
) -> tuple[dict[str, Arg], dict[StateVariable, Arg]]:
    """Sort the parameters of a path: P, S (and T), d, axis, and per-variable paths."""
    slots = ("P", "S", "T") if with_duration else ("P", "S")
    if len(positional) > len(slots):
        raise InputError(
            f"{head} takes ({', '.join(slots)}), got {len(positional)} values",
            positional[len(slots)].location,
        )
    shared = dict(zip(slots, positional, strict=False))
    per_variable: dict[StateVariable, Arg] = {}
    for key, arg in keywords:
        variable = variable_from_symbol(key)
        if key in (*slots, "d", "axis"):
            if key in shared:
                raise InputError(f"{key} is given twice", arg.name_location)
            shared[key] = arg
        elif with_duration and variable in targets and len(targets) > 1:
            per_variable[variable] = arg
        else:
            names = [*slots, "d", "axis"]
            if with_duration and len(targets) > 1:
                names += [v.symbol for v in targets]
            raise InputError(
                f"{head} has no parameter {key!r}; it takes {', '.join(names)}", arg.name_location
            )
    return shared, per_variable


def _variable_path(variable: StateVariable, spec: Arg) -> dict[str, Arg]:
    """One variable's path: a feature (a name or a {set}) or (P, S) with named parameters."""
    if isinstance(spec.value, Group) and not spec.value.braces:
        group = spec.value
        shared, _ = _split_path(
            list(group.positional),
            group.keywords,
            (variable,),
            variable.symbol,
            with_duration=False,
        )
        return shared
    return {"P": spec}


def _feature_and_size(parts: dict[str, Arg]) -> tuple[Feature | None, float | Expr | None]:
    params = {key: arg for key, arg in parts.items() if key in ("d", "axis")}
    path: Feature | None = None
    if "P" in parts:
        path = feature(parts["P"], params)
    elif params:
        first = next(iter(params.values()))
        raise InputError(
            "d= and axis= belong to a feature: write linear or rotation first", first.location
        )
    amount = size(parts["S"]) if "S" in parts else None
    if isinstance(path, Void):
        if amount not in (None, 0.0):
            raise InputError(f"a void path has S = 0, got S = {amount!r}", parts["S"].location)
        amount = 0.0
    return path, amount


def with_size(
    basics: tuple[BasicPrimitive, ...], amount: float | Expr | None
) -> tuple[BasicPrimitive, ...] | None:
    """The basics with `amount` as the S of each moving part whose S is unknown (type I's
    {P, S}), or None if there is no such part."""
    open_parts = [b for b in basics if not isinstance(b.feature, Void) and b.size is None]
    if not open_parts:
        return None
    return tuple(replace(b, size=amount) if b in open_parts else b for b in basics)
