"""The seven action types of section 5.2 (fig. 3), found by table lookup on GC(A), PC(A).

The one copy of the table: the decomposer (`decompose`, for `plan_action`'s texts) and the
PDDL reader (`pddl.annotations`, for a domain's `@gc`/`@pc`) both call `classify`, so an action
has one type wherever it comes from. It looks only at the structure of the pair — the
variables, their spaces, whether each S is written, the strength — never at values, so it
works on ungrounded constraints (`?b`, `position(?b)`) as well as on numbers.

| type | GC(A)       | PC(A)          |
|------|-------------|----------------|
| I    | void        | {P, S}         |
| II   | {G}         | void           |
| III  | {G1 // G2}  | void           |
| IV   | {G1}        | {P2, hard}     |
| V    | {G1}        | {P2, soft}     |
| VI   | {G1 // G2}  | {P3, hard}     |
| VII  | {G1 // G2}  | {P3, soft}     |

Readings where a pair is not literally in the table (each pinned by a test):

- GC and PC both void: nothing to do — refused.
- A void GC with {P, hard} or {P, soft}: refused. Type I is {P, S}; sec. 5.2 introduces
  'hard' and 'soft' for types IV-VII only, to say whether the path may give way to the goal
  at the end. With no goal the word has no meaning, and accepting it would hide an action
  whose goal was forgotten.
- A goal with {P, S} (no strength), the path in the other space: refused. The strength is
  what tells IV from V and VI from VII; no default is in the paper.
- A goal and a path in the same space (footnote 3): "there will be no conflict if they are
  from the same space ... the action can be completed simply by keeping the rest of the local
  state variable(s) constant". Types IV-VII are defined for different spaces (Opt2, eq. 6,
  maps the path's space onto the goal's), so this is not IV/V: it is one segment
  G^g +Pa P^p +Pa rest^p(void) — the type II segment whose held complement is partly the
  path — reported as type II with a note. Nothing computes the path's S there, so it must be
  written; a strength, if written, changes nothing (nothing gives way). A goal and a path on
  the same variable, or G1 // G2 with the path in G1's space (eq. 14 needs the path in the
  other space), are refused.
- {P} needs every S written for type I and for footnote 3 (no optimiser computes it); for
  IV-VII, Opt2 computes S (eq. 6).
- Two path constraints cannot be written in the notation (footnote 2: a path over several
  variables of one space is one path constraint).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.language import GoalConstraint, PathConstraint, Primitive, Space, Strength, Void

TYPE_RULE = "sec. 5.2, fig. 3: an action type is a combination of GC(A) and PC(A)"
SAME_SPACE_NOTE = "footnote 3: goal and path in one space; the path holds part of the complement"


class ActionType(StrEnum):
    """Fig. 3's action types; the value is the Roman numeral (`ActionType.IV == "IV"`)."""

    I = "I"
    II = "II"
    III = "III"
    IV = "IV"
    V = "V"
    VI = "VI"
    VII = "VII"


@dataclass(frozen=True)
class Classification:
    """The type of an action and, for the footnote-3 case, why it is treated as type II."""

    type: ActionType
    note: str = ""
    same_space_path: bool = False  # footnote 3: goal and path merged into one segment


def primitive_space(primitive: Primitive, other: Primitive | None = None) -> Space:
    """The space of a primitive; O_w alone belongs to both, and takes the space that is *not*
    `other`'s (so a goal O_w and a path in HAT are in different spaces), else CPSA."""
    space = primitive.space
    if space is not None:
        return space
    if other is not None and other.space is not None:
        return Space.CPSA if other.space is Space.HAT else Space.HAT
    return Space.CPSA


def unsized(path: Primitive) -> tuple[str, ...]:
    """The variables of a path primitive whose size S is not written ('void' parts have S=0)."""
    return tuple(
        b.variable.symbol for b in path.basics if b.size is None and not isinstance(b.feature, Void)
    )


def classify(goal: GoalConstraint, path: PathConstraint) -> Classification:
    """Table lookup of fig. 3; refuses what is no action type, naming the reason."""
    goals = goal.goals
    p = path.primitive
    if not goals:
        if p is None:
            raise LanguageRuleError(
                "GC(A) and PC(A) are both void: the action moves nothing", TYPE_RULE
            )
        if path.strength is not None:
            raise LanguageRuleError(
                f"with a void GC the path is {{P, S}} (type I), not {{P, {path.strength.value}}}:"
                " hard and soft say how a path yields to a goal",
                TYPE_RULE,
            )
        missing = unsized(p)
        if missing:
            raise LanguageRuleError(
                f"type I is {{P, S}}: give the size S of {', '.join(missing)}"
                " (every size S given; no optimiser computes it)",
                TYPE_RULE,
            )
        return Classification(ActionType.I)
    if p is None:
        return Classification(ActionType.II if len(goals) == 1 else ActionType.III)
    g1 = goals[0]
    if primitive_space(g1, p) is primitive_space(p, g1) or (g1.space is None and p.space is None):
        return _same_space(goal, p)
    if path.strength is None:
        raise LanguageRuleError(
            "with a goal, PC is {P, hard} or {P, soft} (types IV-VII); {P, S} alone is type I,"
            " whose GC is void",
            TYPE_RULE,
        )
    hard = path.strength is Strength.HARD
    if len(goals) == 1:
        return Classification(ActionType.IV if hard else ActionType.V)
    return Classification(ActionType.VI if hard else ActionType.VII)


def _same_space(goal: GoalConstraint, path: Primitive) -> Classification:
    """Footnote 3: a goal and a path of one space — one type II segment, or refused."""
    g1 = goal.goals[0]
    if goal.secondary is not None:
        raise LanguageRuleError(
            "types VI and VII need the path in the other space than G1 (eq. 14)", TYPE_RULE
        )
    shared = set(g1.variables) & set(path.variables)
    if shared:
        names = ", ".join(sorted(v.symbol for v in shared))
        raise LanguageRuleError(
            f"the goal and the path of one space both constrain {names} (footnote 3)", TYPE_RULE
        )
    missing = unsized(path)
    if missing:
        raise LanguageRuleError(
            f"a path in the goal's own space keeps its S (footnote 3): give the size S of"
            f" {', '.join(missing)}",
            TYPE_RULE,
        )
    return Classification(ActionType.II, note=SAME_SPACE_NOTE, same_space_path=True)
