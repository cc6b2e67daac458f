"""Movement primitives: basic (eq. 3), combined within one space (eq. 2), and the library.

A basic primitive is MPB^g(t, G, T) (towards the goal G in T seconds) or MPB^p(t, P, S, T)
(along the path features P by the size S in T seconds). A primitive combines basic primitives
of distinct variables of ONE space in parallel, all with the same T (eq. 4, lines 9-11); each
keeps its own kind. Any parameter may be unknown (None) until the decomposition fills it, or an
expression (`Expr`) until the action is grounded; `is_complete()` says when neither is left.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass, replace

from a2ml_tamp.errors import InputError, LanguageRuleError
from a2ml_tamp.language.expressions import Expr, OrientationExpr
from a2ml_tamp.language.features import Feature, Void
from a2ml_tamp.language.values import AXIS_NAMES, Goal, as_float, as_goal
from a2ml_tamp.language.variables import (
    Kind,
    Space,
    StateVariable,
    common_spaces,
    complete_variables,
    in_space_order,
)

ONE_SPACE_RULE = "eq. 4, lines 9-11: only primitives of one space combine in parallel"
PARALLEL_RULE = (
    "eq. 4, lines 9-10 (sec. 4.3): parallel primitives start together and last the same T"
)
DISTINCT_RULE = "eq. 2: a primitive combines distinct variables"
COMPLEMENT_RULE = "eq. 4, lines 14-15: MP^- complements MP within MP's space"


def _duration(value: float | Expr | None) -> float | Expr | None:
    if value is None or isinstance(value, Expr):
        return value
    number = as_float(value, "the duration T")
    if number <= 0.0:
        raise InputError(f"the duration T must be positive, got {number!r} s")
    return number


@dataclass(frozen=True)
class BasicPrimitive:
    """MPB^g(t, G, T) or MPB^p(t, P, S, T) of eq. 3 for one state variable.

    goal: G (goal-directed only): a Position [m], an Orientation, or an angle [rad].
    feature, size: P and S (path-constrained only); S is signed: [m] along d, [rad] about an
    axis or of an angle. A 'void' path has S = 0. duration: T [s] > 0.
    """

    variable: StateVariable
    kind: Kind
    goal: Goal | Expr | None = None
    feature: Feature | None = None
    size: float | Expr | None = None
    duration: float | Expr | None = None

    def __post_init__(self) -> None:
        if self.kind is Kind.GOAL:
            if self.feature is not None or self.size is not None:
                raise InputError(
                    f"{self.variable.symbol}^g has a goal G, not a path feature P or size S"
                )
            if isinstance(self.goal, OrientationExpr):
                names = AXIS_NAMES.get(self.variable)
                keys = tuple(key for key, _ in self.goal.fields)
                if names is None or (len(keys) == 2 and keys != names):
                    raise InputError(
                        f"{self.variable.symbol} is not written by the axes {', '.join(keys)}"
                    )
            elif self.goal is not None and not isinstance(self.goal, Expr):
                object.__setattr__(self, "goal", as_goal(self.variable, self.goal))
        else:
            if self.goal is not None:
                raise InputError(f"{self.variable.symbol}^p has a path (P, S), not a goal G")
            if self.feature is not None:
                self.feature.check(self.variable)
            size = self.size
            if isinstance(self.feature, Void):
                if size is not None and (isinstance(size, Expr) or as_float(size, "S") != 0.0):
                    raise InputError(f"a void path has S = 0, got S = {size!r}")
                size = 0.0
            elif size is not None and not isinstance(size, Expr):
                size = as_float(size, "the size S")
            object.__setattr__(self, "size", size)
        object.__setattr__(self, "duration", _duration(self.duration))

    @classmethod
    def goal_directed(
        cls,
        variable: StateVariable,
        goal: Goal | Expr | None = None,
        duration: float | Expr | None = None,
    ) -> BasicPrimitive:
        """MPB^g(t, G, T); G may also be given as 3 numbers (P_w) or a rotation matrix."""
        return cls(variable, Kind.GOAL, goal=goal, duration=duration)

    @classmethod
    def path_constrained(
        cls,
        variable: StateVariable,
        feature: Feature | None = None,
        size: float | Expr | None = None,
        duration: float | Expr | None = None,
    ) -> BasicPrimitive:
        """MPB^p(t, P, S, T)."""
        return cls(variable, Kind.PATH, feature=feature, size=size, duration=duration)

    @classmethod
    def held(cls, variable: StateVariable, duration: float | Expr | None = None) -> BasicPrimitive:
        """MPB^p(t, void, 0, T): the variable stays where it is."""
        return cls(variable, Kind.PATH, feature=Void(), size=0.0, duration=duration)

    def is_complete(self) -> bool:
        """Whether every parameter is known and no expression is left to evaluate."""
        if self.kind is Kind.GOAL:
            values: tuple[object, ...] = (self.goal, self.duration)
        else:
            if self.feature is None or not self.feature.is_complete():
                return False
            values = (self.size, self.duration)
        return all(v is not None and not isinstance(v, Expr) for v in values)

    def with_duration(self, duration: float | Expr | None) -> BasicPrimitive:
        return replace(self, duration=duration)


@dataclass(frozen=True)
class Primitive:
    """MP: one or more basic primitives of distinct variables of one space, in parallel (eq. 2,
    eq. 4 lines 9-11). The basic primitives are kept in their space's order (eq. 4, 12-13)."""

    basics: tuple[BasicPrimitive, ...]

    def __post_init__(self) -> None:
        basics = tuple(self.basics)
        if not basics or not all(isinstance(b, BasicPrimitive) for b in basics):
            raise InputError("a primitive needs one or more basic primitives")
        variables = [b.variable for b in basics]
        if len(set(variables)) != len(variables):
            twice = sorted({v.symbol for v in variables if variables.count(v) > 1})
            raise LanguageRuleError(f"{', '.join(twice)} appears twice", DISTINCT_RULE)
        if not common_spaces(variables):
            names = " ".join(v.symbol for v in variables)
            raise LanguageRuleError(f"{names} mixes CPSA and HAT variables", ONE_SPACE_RULE)
        if len({b.duration for b in basics}) > 1:
            durations = ", ".join(f"{b.variable.symbol}: T={b.duration!r}" for b in basics)
            raise LanguageRuleError(f"the durations differ ({durations})", PARALLEL_RULE)
        order = in_space_order(variables)
        object.__setattr__(
            self, "basics", tuple(sorted(basics, key=lambda b: order.index(b.variable)))
        )

    @classmethod
    def of(cls, *basics: BasicPrimitive) -> Primitive:
        return cls(basics)

    @property
    def variables(self) -> tuple[StateVariable, ...]:
        return tuple(b.variable for b in self.basics)

    @property
    def spaces(self) -> frozenset[Space]:
        """The spaces that hold all the variables: one, or both for O_w alone."""
        return common_spaces(self.variables)

    @property
    def space(self) -> Space | None:
        """The primitive's space, or None for O_w alone (it belongs to both)."""
        spaces = self.spaces
        return next(iter(spaces)) if len(spaces) == 1 else None

    @property
    def kind(self) -> Kind | None:
        """The kind of all the basic primitives, or None if they differ."""
        kinds = {b.kind for b in self.basics}
        return kinds.pop() if len(kinds) == 1 else None

    @property
    def duration(self) -> float | Expr | None:
        return self.basics[0].duration

    @property
    def signature(self) -> tuple[tuple[StateVariable, Kind], ...]:
        """Which variables with which kind: the primitive's entry in the library."""
        return tuple((b.variable, b.kind) for b in self.basics)

    def basic(self, variable: StateVariable) -> BasicPrimitive:
        for b in self.basics:
            if b.variable is variable:
                return b
        raise InputError(f"the primitive has no {variable.symbol}")

    def is_complete(self) -> bool:
        return all(b.is_complete() for b in self.basics)

    def with_duration(self, duration: float | Expr | None) -> Primitive:
        return Primitive(tuple(b.with_duration(duration) for b in self.basics))


# eq. 1 and eq. 2: the five basic variables and the eight combinations, in the paper's order
_VARIABLE_SETS: tuple[tuple[StateVariable, ...], ...] = (
    (StateVariable.O_S,),
    (StateVariable.THETA_E,),
    (StateVariable.O_W,),
    (StateVariable.P_W,),
    (StateVariable.THETA_SW,),
    (StateVariable.O_S, StateVariable.THETA_E),
    (StateVariable.O_S, StateVariable.O_W),
    (StateVariable.THETA_E, StateVariable.O_W),
    (StateVariable.O_S, StateVariable.THETA_E, StateVariable.O_W),
    (StateVariable.O_W, StateVariable.P_W),
    (StateVariable.O_W, StateVariable.THETA_SW),
    (StateVariable.P_W, StateVariable.THETA_SW),
    (StateVariable.O_W, StateVariable.P_W, StateVariable.THETA_SW),
)


def all_primitives() -> tuple[Primitive, ...]:
    """The library: each of the 13 variable sets of eqs. 1-2 with each choice of kind per
    variable, parameters unknown. Footnote 1: 5×2 + 6×2×2 + 2×2×2×2 = 50."""
    return tuple(
        Primitive(tuple(BasicPrimitive(v, k) for v, k in zip(variables, kinds, strict=True)))
        for variables in _VARIABLE_SETS
        for kinds in itertools.product(Kind, repeat=len(variables))
    )


def complement(
    primitive: Primitive | Iterable[StateVariable], space: Space | None = None
) -> tuple[StateVariable, ...]:
    """MP^- (eq. 4, lines 14-15): the variables of MP's space that MP leaves free, in the
    space's order. O_w alone is in both spaces: then `space` must say which."""
    variables = primitive.variables if isinstance(primitive, Primitive) else tuple(primitive)
    spaces = common_spaces(variables)
    if space is None:
        if len(spaces) != 1:
            names = " ".join(v.symbol for v in variables) or "no variable"
            raise LanguageRuleError(
                f"{names} is in both spaces: say whose complement (CPSA or HAT)", COMPLEMENT_RULE
            )
        space = next(iter(spaces))
    elif space not in spaces:
        names = " ".join(v.symbol for v in variables)
        raise LanguageRuleError(f"{names} is not in {space.value}", COMPLEMENT_RULE)
    return tuple(v for v in complete_variables(space) if v not in variables)
