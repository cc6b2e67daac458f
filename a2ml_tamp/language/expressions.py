"""Value expressions: parameters a primitive takes from an action and a scene.

An annotated PDDL action writes its goal and path constraints with values that are
known only once the action is grounded: `?box` (a parameter), `box_a.position` (a name and a
field), `offset(?box, [0, 0, 0.1])` (a function), `+`, `-`, `*`, `/` and unary `-`. They parse
into this small AST; `evaluate` computes a value with a `Resolver` the caller supplies.

Built-in functions (always available, evaluated when the parser sees constant arguments):
sin, cos, tan, asin, acos, atan2, sqrt, norm, unit, cross, dot. Vectors have fields x, y, z.
Arithmetic: number ± number, vector ± vector (same length), number * vector, vector * number,
number * number, and division by a number.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from a2ml_tamp.errors import A2mlError, InputError, Location
from a2ml_tamp.language.values import Orientation, as_vector3


class Expr:
    """Base of the expression nodes; nodes compare and hash by content, not by location."""

    location: Location | None


@dataclass(frozen=True)
class Number(Expr):
    value: float
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Vector(Expr):
    items: tuple[Expr, ...]
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Parameter(Expr):
    """A PDDL action parameter, written `?name` (the name is kept without '?')."""

    name: str
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Name(Expr):
    """A name the resolver knows (a scene object, a stored pose)."""

    name: str
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Field(Expr):
    """`target.name`: a mapping key, an attribute, or x/y/z of a 3-vector."""

    target: Expr
    name: str
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Call(Expr):
    function: str
    args: tuple[Expr, ...]
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Negate(Expr):
    operand: Expr
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Binary(Expr):
    """`left op right` with op one of + - * /."""

    op: str
    left: Expr
    right: Expr
    location: Location | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        if self.op not in _OPERATORS:
            raise A2mlError(f"unknown operator {self.op!r}")


ORIENTATION_FIELDS = (("f", "p"), ("r", "l"), ("rpy",), ("quat_xyzw",))
"""The ways to write an orientation: by its two axes (f, p for O_w; r, l for O_s), by roll,
pitch, yaw [rad], or by a quaternion [x, y, z, w]."""


@dataclass(frozen=True)
class OrientationExpr(Expr):
    """An orientation written with expressions, e.g. `(f=?f, p=[0, 1, 0])` or `(rpy=?rpy)`."""

    fields: tuple[tuple[str, Expr], ...]
    location: Location | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        keys = tuple(key for key, _ in self.fields)
        if keys not in ORIENTATION_FIELDS:
            raise A2mlError(f"an orientation is written by one of {ORIENTATION_FIELDS}, got {keys}")


class Resolver(Protocol):
    """What an expression's names mean; each method raises LookupError for an unknown name."""

    def parameter(self, name: str) -> object:
        """The value of the action parameter `?name`."""
        ...

    def name(self, name: str) -> object:
        """The value of `name` (a scene object, a pose...)."""
        ...

    def call(self, function: str, args: tuple[object, ...]) -> object:
        """The value of `function(*args)`."""
        ...


@dataclass(frozen=True)
class MappingResolver:
    """A Resolver from three mappings: parameters, names and functions (callables)."""

    parameters: Mapping[str, object] = field(default_factory=dict)
    names: Mapping[str, object] = field(default_factory=dict)
    functions: Mapping[str, Callable[..., object]] = field(default_factory=dict)

    def parameter(self, name: str) -> object:
        return self.parameters[name]

    def name(self, name: str) -> object:
        return self.names[name]

    def call(self, function: str, args: tuple[object, ...]) -> object:
        return self.functions[function](*args)


class _NoResolver:
    """Resolves nothing: for expressions that are constant."""

    def parameter(self, name: str) -> object:
        raise LookupError(name)

    def name(self, name: str) -> object:
        raise LookupError(name)

    def call(self, function: str, args: tuple[object, ...]) -> object:
        raise LookupError(function)


def evaluate(expr: Expr, resolver: Resolver) -> object:
    """The value of `expr`: a float, a 1-D float array, an Orientation, or whatever the
    resolver gives for a name. Errors are InputErrors located at the offending node."""
    try:
        return _evaluate(expr, resolver)
    except RecursionError:
        raise InputError("expression nested too deeply", expr.location) from None


def is_constant(expr: Expr) -> bool:
    """Whether `expr` needs no resolver (numbers, vectors, arithmetic and built-ins of them)."""
    if isinstance(expr, Number):
        return True
    if isinstance(expr, Vector):
        return all(is_constant(item) for item in expr.items)
    if isinstance(expr, Negate):
        return is_constant(expr.operand)
    if isinstance(expr, Binary):
        return is_constant(expr.left) and is_constant(expr.right)
    if isinstance(expr, Call):
        return expr.function in _BUILTINS and all(is_constant(a) for a in expr.args)
    return False


def fold(expr: Expr) -> Expr:
    """`expr` with its value in place if it is constant (a Number or a Vector of Numbers)."""
    if not is_constant(expr) or isinstance(expr, Number):
        return expr
    value = evaluate(expr, _NoResolver())
    if isinstance(value, float):
        return Number(value, expr.location)
    assert isinstance(value, np.ndarray), "a constant is a number or a vector"
    return Vector(tuple(Number(float(v), expr.location) for v in value), expr.location)


def _evaluate(expr: Expr, resolver: Resolver) -> object:
    location = expr.location
    if isinstance(expr, Number):
        return _finite(expr.value, location)
    if isinstance(expr, Vector):
        items = [_evaluate(item, resolver) for item in expr.items]
        return np.array([_scalar(item, "a vector's entry", location) for item in items])
    if isinstance(expr, Parameter):
        return _lookup(lambda: resolver.parameter(expr.name), f"parameter ?{expr.name}", location)
    if isinstance(expr, Name):
        return _lookup(lambda: resolver.name(expr.name), f"name {expr.name}", location)
    if isinstance(expr, Field):
        return _field(_evaluate(expr.target, resolver), expr.name, location)
    if isinstance(expr, Call):
        args = tuple(_evaluate(arg, resolver) for arg in expr.args)
        if expr.function in _BUILTINS:
            return _builtin(expr.function, args, location)
        return _lookup(
            lambda: resolver.call(expr.function, args), f"function {expr.function}", location
        )
    if isinstance(expr, Negate):
        return _arithmetic("-", 0.0, _evaluate(expr.operand, resolver), location, unary=True)
    if isinstance(expr, Binary):
        left = _evaluate(expr.left, resolver)
        return _arithmetic(expr.op, left, _evaluate(expr.right, resolver), location)
    if isinstance(expr, OrientationExpr):
        values = {key: _evaluate(value, resolver) for key, value in expr.fields}
        return _orientation(values, location)
    raise A2mlError(f"not an expression: {expr!r}")


def _lookup(get: Callable[[], object], what: str, location: Location | None) -> object:
    try:
        value = get()
    except LookupError:
        raise InputError(f"unknown {what}", location) from None
    except (TypeError, ValueError, ArithmeticError) as error:
        raise InputError(f"{what} failed: {error}", location) from error
    return _plain(value)


def _plain(value: object) -> object:
    """A resolver's number or numeric sequence as a float or a float array."""
    if isinstance(value, (int, np.integer, np.floating)) and not isinstance(value, bool):
        return float(value)
    if isinstance(value, (list, tuple)) and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) for v in value
    ):
        return np.array(value, dtype=float)
    if isinstance(value, np.ndarray) and value.dtype.kind in "iuf":
        return value.astype(float)
    return value


def _finite(value: float, location: Location | None) -> float:
    if not math.isfinite(value):
        raise InputError(f"the value {value!r} is not finite", location)
    return value


def _scalar(value: object, what: str, location: Location | None) -> float:
    if not isinstance(value, float):
        raise InputError(f"{what} must be a number, got {_kind_of(value)}", location)
    return value


def _kind_of(value: object) -> str:
    if isinstance(value, float):
        return "a number"
    if isinstance(value, np.ndarray):
        return f"a vector of {value.shape[0]}" if value.ndim == 1 else f"an array {value.shape}"
    return type(value).__name__


def _field(value: object, name: str, location: Location | None) -> object:
    if isinstance(value, np.ndarray) and value.shape == (3,) and name in "xyz" and len(name) == 1:
        return float(value["xyz".index(name)])
    if isinstance(value, Mapping):
        if name in value:
            return _lookup(lambda: value[name], f"field {name}", location)
    elif hasattr(value, name):
        return _lookup(lambda: getattr(value, name), f"field {name}", location)
    raise InputError(f"{_kind_of(value)} has no field {name!r}", location)


_OPERATORS = ("+", "-", "*", "/")


def _arithmetic(
    op: str, left: object, right: object, location: Location | None, unary: bool = False
) -> float | np.ndarray:
    """number ± number, vector ± vector, number * vector, vector * number, x / number, -x."""
    result = _combine(op, _operand(left), _operand(right), location, unary)
    if result is None:
        operands = _kind_of(right) if unary else f"{_kind_of(left)} and {_kind_of(right)}"
        raise InputError(f"cannot apply {op!r} to {operands}", location)
    if not np.all(np.isfinite(result)):
        raise InputError(f"{op!r} gives a value that is not finite", location)
    return result


def _operand(value: object) -> float | np.ndarray | None:
    """`value` if arithmetic takes it (a number or a 1-D vector), else None."""
    if isinstance(value, float) or (isinstance(value, np.ndarray) and value.ndim == 1):
        return value
    return None


def _combine(
    op: str,
    left: float | np.ndarray | None,
    right: float | np.ndarray | None,
    location: Location | None,
    unary: bool,
) -> float | np.ndarray | None:
    """`left op right` (or `-right`), or None where the operands do not go together."""
    if right is None:
        return None
    if unary:
        return -right
    if left is None:
        return None
    if op in "+-":
        if isinstance(left, float) != isinstance(right, float) or np.shape(left) != np.shape(right):
            return None
        return left + right if op == "+" else left - right
    if op == "*":
        both_vectors = isinstance(left, np.ndarray) and isinstance(right, np.ndarray)
        return None if both_vectors else left * right
    if not isinstance(right, float):
        return None
    if right == 0.0:
        raise InputError("division by zero", location)
    return left / right


def _vector_arg(value: object, name: str, location: Location | None) -> np.ndarray:
    if not (isinstance(value, np.ndarray) and value.ndim == 1):
        raise InputError(f"{name}() takes vectors, got {_kind_of(value)}", location)
    return value


def _unit(v: np.ndarray) -> np.ndarray:
    norm = float(np.linalg.norm(v))
    if norm == 0.0 or not math.isfinite(norm):
        raise ValueError("the vector is zero or too large")
    return v / norm


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    if a.shape != (3,) or b.shape != (3,):
        raise ValueError("it takes two 3-vectors")
    return np.cross(a, b)


def _dot(a: np.ndarray, b: np.ndarray) -> float:
    if a.shape != b.shape:
        raise ValueError("it takes two vectors of the same length")
    return float(np.dot(a, b))


# name -> (number of arguments, takes vectors, function)
_BUILTINS: dict[str, tuple[int, bool, Callable[..., object]]] = {
    "sin": (1, False, math.sin),
    "cos": (1, False, math.cos),
    "tan": (1, False, math.tan),
    "asin": (1, False, math.asin),
    "acos": (1, False, math.acos),
    "atan2": (2, False, math.atan2),
    "sqrt": (1, False, math.sqrt),
    "norm": (1, True, lambda v: float(np.linalg.norm(v))),
    "unit": (1, True, _unit),
    "cross": (2, True, _cross),
    "dot": (2, True, _dot),
}


def _builtin(name: str, args: tuple[object, ...], location: Location | None) -> object:
    arity, takes_vectors, function = _BUILTINS[name]
    if len(args) != arity:
        raise InputError(f"{name}() takes {arity} argument(s), got {len(args)}", location)
    values: list[np.ndarray] | list[float]
    if takes_vectors:
        values = [_vector_arg(a, name, location) for a in args]
    else:
        values = [_scalar(a, f"the argument of {name}()", location) for a in args]
    try:
        result = function(*values)
    except (ValueError, OverflowError) as error:
        raise InputError(f"{name}() is undefined here: {error}", location) from None
    if not np.all(np.isfinite(np.asarray(result, dtype=float))):
        raise InputError(f"{name}() gives a value that is not finite", location)
    return result


def _orientation(values: dict[str, object], location: Location | None) -> Orientation:
    try:
        if "rpy" in values:
            rpy = values["rpy"]
            if not (isinstance(rpy, np.ndarray) and rpy.shape == (3,)):
                raise InputError(f"rpy must be a vector of 3 angles, got {_kind_of(rpy)}")
            return Orientation.from_rpy(*rpy.tolist())
        if "quat_xyzw" in values:
            return Orientation.from_quaternion(values["quat_xyzw"])
        x, y = values.values()
        first = as_vector3(x, "an orientation's first axis")
        return Orientation(first, as_vector3(y, "an orientation's second axis"))
    except InputError as error:
        raise InputError(error.message, location) from error
