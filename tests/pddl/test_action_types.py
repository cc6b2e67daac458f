"""The one fig. 3 table: every (GC, PC) combination classified by `classify` and by the PDDL
reader, which must agree — one action has one type whether it comes from a domain file or from
`plan_action`'s text. The combinations are those the decomposer's and the PDDL reader's former
copies of the table each handled; where the copies disagreed, the case says why it reads so."""

from __future__ import annotations

import pytest

from a2ml_tamp.errors import InputError, LanguageRuleError
from a2ml_tamp.language import GoalConstraint, PathConstraint, parse
from a2ml_tamp.motion.action_types import ActionType, classify
from a2ml_tamp.pddl import load_domain

from .helpers import domain_text

G_CPSA = "Pw Ow^g(Pw=[0.3, 0, 0], Ow=(f=[1, 0, 0], p=[0, 1, 0]))"
G_HAT = "Os^g(r=[0, 0, -1], l=[0, 1, 0])"
G_UNGROUNDED = "Pw^g(G=position(?b) + [0, 0, 0.1])"
G_OW = "Ow^g(f=[1, 0, 0], p=[0, 1, 0])"
P_HAT = "Os^p(rotation, axis=l"  # closed below, with or without S
P_CPSA = "theta_sw^p(monotonic"  # in G_CPSA's space, on a variable G_CPSA leaves free


def _path(primitive: str, size: str = "", strength: str = "") -> str:
    inner = primitive + (f", S={size})" if size else ")")
    return "{" + inner + (f", {strength}" if strength else "") + "}"


# (GC, PC, the type, or the error's words); ids say where the two former copies disagreed
CASES = [
    pytest.param("void", "void", "both void", id="both-void"),
    pytest.param("void", _path(P_HAT, "0.2"), ActionType.I, id="I"),
    pytest.param("void", _path(P_HAT), "give the size S of Os", id="I-without-S"),
    # the decomposer ignored the strength (type I); the paper's type I is {P, S}, and sec. 5.2
    # gives 'hard'/'soft' only to types IV-VII, to say how the path yields to the goal: with no
    # goal the word means nothing, and accepting it would hide a forgotten goal
    pytest.param("void", _path(P_HAT, "0.2", "hard"), "with a void GC", id="was-I:void-GC-hard"),
    pytest.param("void", _path(P_HAT, "0.2", "soft"), "with a void GC", id="was-I:void-GC-soft"),
    pytest.param("{" + G_CPSA + "}", "void", ActionType.II, id="II"),
    pytest.param("{" + G_CPSA + " // " + G_HAT + "}", "void", ActionType.III, id="III"),
    pytest.param("{" + G_CPSA + "}", _path(P_HAT, strength="hard"), ActionType.IV, id="IV"),
    pytest.param("{" + G_CPSA + "}", _path(P_HAT, strength="soft"), ActionType.V, id="V"),
    pytest.param("{" + G_UNGROUNDED + "}", _path(P_HAT, strength="soft"), ActionType.V, id="V-?b"),
    pytest.param("{" + G_OW + "}", _path(P_HAT, strength="hard"), ActionType.IV, id="IV-Ow-goal"),
    pytest.param(
        "{" + G_CPSA + " // " + G_HAT + "}", _path(P_HAT, strength="hard"), ActionType.VI, id="VI"
    ),
    pytest.param(
        "{" + G_CPSA + " // " + G_HAT + "}",
        _path(P_HAT, strength="soft"),
        ActionType.VII,
        id="VII",
    ),
    # the decomposer took a missing strength as 'hard' (IV, VI); the strength is what tells IV
    # from V and VI from VII, and the paper gives no default
    pytest.param(
        "{" + G_CPSA + "}", _path(P_HAT, "0.2"), "with a goal, PC is", id="was-IV:no-strength"
    ),
    pytest.param(
        "{" + G_CPSA + " // " + G_HAT + "}",
        _path(P_HAT, "0.2"),
        "with a goal, PC is",
        id="was-VI:no-strength",
    ),
    # the PDDL reader made these IV / V / refused; footnote 3: a goal and a path of one space
    # do not conflict, the action is done "by keeping the rest of the local state variable(s)
    # constant" — one type II segment; IV-VII are for paths in the other space (Opt2, eq. 6)
    pytest.param(
        "{" + G_CPSA + "}", _path(P_CPSA, "0.2", "hard"), ActionType.II, id="was-IV:same-space"
    ),
    pytest.param(
        "{" + G_CPSA + "}", _path(P_CPSA, "0.2", "soft"), ActionType.II, id="was-V:same-space"
    ),
    pytest.param(
        "{" + G_CPSA + "}", _path(P_CPSA, "0.2"), ActionType.II, id="was-refused:same-space-{P,S}"
    ),
    # nothing computes S in the footnote-3 segment, so it must be written
    pytest.param(
        "{" + G_CPSA + "}", _path(P_CPSA, strength="hard"), "keeps its S", id="was-IV:same-no-S"
    ),
    pytest.param(
        "{Pw^g(G=[0.2, 0, 0])}",
        "{Pw^p(linear, d=[1, 0, 0], S=0.1), hard}",
        "both constrain Pw",
        id="was-IV:same-variable",
    ),
    # eq. 14 maps the path's space onto G1's complete state: the path must be in the other space
    pytest.param(
        "{" + G_CPSA + " // " + G_HAT + "}",
        _path(P_CPSA, "0.2", "soft"),
        "other space than G1",
        id="was-VII:path-in-G1-space",
    ),
]


def _constraints(gc: str, pc: str) -> tuple[GoalConstraint, PathConstraint]:
    goal = GoalConstraint() if gc == "void" else parse(gc, start="goal_constraint")
    path = PathConstraint() if pc == "void" else parse(pc, start="path_constraint")
    return goal, path


@pytest.mark.parametrize(("gc", "pc", "expected"), CASES)
def test_classify_and_the_pddl_reader_give_one_answer(gc, pc, expected) -> None:
    goal, path = _constraints(gc, pc)
    annotations = f";; @gc {gc}\n    ;; @pc {pc}"
    if isinstance(expected, ActionType):
        assert classify(goal, path).type is expected
        assert load_domain(domain_text(annotations)).annotations["push"].action_type is expected
    else:
        with pytest.raises(LanguageRuleError, match=expected):
            classify(goal, path)
        with pytest.raises(InputError, match=expected) as caught:
            load_domain(domain_text(annotations))
        assert caught.value.location.field == "action push"


def test_the_footnote_3_case_says_why_it_is_type_II() -> None:
    classification = classify(*_constraints("{" + G_CPSA + "}", _path(P_CPSA, "0.2", "hard")))
    assert classification.same_space_path and "footnote 3" in classification.note


def test_an_action_type_compares_with_its_numeral() -> None:
    assert ActionType.VII == "VII" and f"{ActionType.IV}" == "IV"
