"""The seven action types of section 5.2 (fig. 3), found by table lookup on GC(A), PC(A).

| type | GC(A)       | PC(A)          |
|------|-------------|----------------|
| I    | void        | {P, S}         |
| II   | {G}         | void           |
| III  | {G1 // G2}  | void           |
| IV   | {G1}        | {P2, hard}     |
| V    | {G1}        | {P2, soft}     |
| VI   | {G1 // G2}  | {P3, hard}     |
| VII  | {G1 // G2}  | {P3, soft}     |

Combinations that are no action type:
- GC and PC both void: nothing to do — refused.
- A path and a goal in the same space (footnote 3): "there will be no conflict … the action
  can be completed simply by keeping the rest of the local state variable(s) constant". It
  becomes one segment G^g +Pa P^p +Pa rest^p(void) — reported as type II (the goal drives it;
  the path only replaces part of the held complement), with a note. If the goal and the path
  share a variable, it is refused.
- Type I with hard/soft: a lone path constraint has nothing to give way to; the strength is
  ignored. {P} without S is refused for type I (its S is not computed by any optimiser).
- Two path constraints cannot be written in the notation (footnote 2: a path over several
  variables of one space is one path constraint).
- Types VI and VII need G1 and the path in different spaces (eq. 14 maps the path's space
  onto G1's complete state): a path in G1's space is refused.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.language import GoalConstraint, PathConstraint, Primitive, Space, Strength

TYPE_RULE = "sec. 5.2, fig. 3: an action type is a combination of GC(A) and PC(A)"


class ActionType(Enum):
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


def classify(goal: GoalConstraint, path: PathConstraint) -> Classification:
    """Table lookup of fig. 3; refuses what is no action type, naming the reason."""
    goals = goal.goals
    path_primitive = path.primitive
    if not goals and path_primitive is None:
        raise LanguageRuleError(
            "GC(A) and PC(A) are both void: the action moves nothing", TYPE_RULE
        )
    if not goals:
        assert path_primitive is not None
        if not path.is_complete():
            raise LanguageRuleError(
                "type I needs PC(A) = {P, S} with every size S given (no optimiser computes it)",
                TYPE_RULE,
            )
        return Classification(ActionType.I)
    if path_primitive is None:
        return Classification(ActionType.II if len(goals) == 1 else ActionType.III)
    g1 = goals[0]
    g1_space = primitive_space(g1, path_primitive)
    p_space = primitive_space(path_primitive, g1)
    if g1_space is p_space or (g1.space is None and path_primitive.space is None):
        if len(goals) == 2:
            raise LanguageRuleError(
                "types VI and VII need the path in the other space than G1 (eq. 14)", TYPE_RULE
            )
        shared = set(g1.variables) & set(path_primitive.variables)
        if shared:
            names = ", ".join(sorted(v.symbol for v in shared))
            raise LanguageRuleError(
                f"the goal and the path of one space both constrain {names} (footnote 3)",
                TYPE_RULE,
            )
        return Classification(
            ActionType.II,
            note="footnote 3: goal and path in one space; the path holds part of the complement",
            same_space_path=True,
        )
    strength = path.strength or Strength.HARD
    if len(goals) == 1:
        return Classification(ActionType.IV if strength is Strength.HARD else ActionType.V)
    return Classification(ActionType.VI if strength is Strength.HARD else ActionType.VII)
