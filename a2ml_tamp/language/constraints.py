"""The geometric constraints of an action, GC(A) and PC(A) (sec. 5.1-5.2, fig. 3).

GC(A) = void | {G} | {G1 // G2}: one goal, or two goals in different spaces where G1 has
priority over G2 (`//`). Each G is a goal-directed primitive; its T may be left unknown.
PC(A) = void | {P, S} | {P, hard} | {P, soft}: one path, a path-constrained primitive whose
sizes S may be unknown (the decomposition's Opt2 computes them). A path over several variables
of one space is one path constraint (footnote 2). Which action type a pair (GC, PC) makes is
the decomposition's business (`motion.action_types`); these are the values and their notation.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.language.expressions import Expr
from a2ml_tamp.language.primitives import Primitive
from a2ml_tamp.language.variables import Kind, common_spaces

GOAL_RULE = "sec. 5.1-5.2: a goal constraint G is a goal-directed primitive"
PRIORITY_RULE = "sec. 5.2, type III: G1 // G2 are goals of different spaces"
PATH_RULE = "sec. 5.1-5.2: a path constraint P is a path-constrained primitive"


class Strength(Enum):
    """Whether a path constraint may give way to the goal at the end (sec. 5.2, types IV-VII)."""

    HARD = "hard"  # never violated
    SOFT = "soft"  # respected as far as possible, violated at the end to reach the goal


@dataclass(frozen=True)
class GoalConstraint:
    """GC(A): void (no goals), {primary} or {primary // secondary}."""

    primary: Primitive | None = None
    secondary: Primitive | None = None

    def __post_init__(self) -> None:
        for goal in (self.primary, self.secondary):
            if goal is not None and goal.kind is not Kind.GOAL:
                raise LanguageRuleError("a goal constraint has only goal-directed parts", GOAL_RULE)
        if self.secondary is not None:
            if self.primary is None:
                raise LanguageRuleError("G2 needs a G1 to be below", PRIORITY_RULE)
            both = self.primary.variables + self.secondary.variables
            if common_spaces(both) or len(set(both)) < len(both):
                raise LanguageRuleError(
                    "G1 and G2 share a space or a variable; one goal would do", PRIORITY_RULE
                )

    @property
    def is_void(self) -> bool:
        return self.primary is None

    @property
    def goals(self) -> tuple[Primitive, ...]:
        """The goals by priority, highest first."""
        return tuple(g for g in (self.primary, self.secondary) if g is not None)

    def is_complete(self) -> bool:
        """Whether every goal value is known (T does not matter for a constraint)."""
        return all(
            b.goal is not None and not isinstance(b.goal, Expr)
            for goal in self.goals
            for b in goal.basics
        )


@dataclass(frozen=True)
class PathConstraint:
    """PC(A): void, {P} (type I's {P, S}: S inside P), {P, hard} or {P, soft}."""

    primitive: Primitive | None = None
    strength: Strength | None = None

    def __post_init__(self) -> None:
        if self.primitive is None:
            if self.strength is not None:
                raise LanguageRuleError(
                    "a void path constraint is neither hard nor soft", PATH_RULE
                )
        elif self.primitive.kind is not Kind.PATH:
            raise LanguageRuleError("a path constraint has only path-constrained parts", PATH_RULE)

    @property
    def is_void(self) -> bool:
        return self.primitive is None

    def is_complete(self) -> bool:
        """Whether the path's features and sizes are known (T does not matter)."""
        if self.primitive is None:
            return True
        return all(
            b.feature is not None and b.feature.is_complete() and isinstance(b.size, float)
            for b in self.primitive.basics
        )
