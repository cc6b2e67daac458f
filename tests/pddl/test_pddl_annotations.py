"""Annotations: the keys, continuation lines, the parsed (ungrounded) constraints, failure
rules, and every located error (file, line, column, action)."""

from __future__ import annotations

import pytest

from a2ml_tamp.errors import A2mlError, A2mlSyntaxError, InputError, UnknownNameError
from a2ml_tamp.language import GoalConstraint, PathConstraint, Strength
from a2ml_tamp.language.expressions import Call, Parameter
from a2ml_tamp.pddl import Atom, load_domain

from .helpers import PLAIN_DOMAIN, domain_text, position

FULL = """\
    ;; @gc {Pw Ow^g(Pw=position(?b) + [0, 0, 0.1],
    ;;              Ow=(f=[1, 0, 0], p=[0, 1, 0]))}
    ;; @pc {Os^p(rotation, axis=l), soft}
    ;; @carries ?b
    ;; @releases ?c home
    ;; @backend rrt
    ;; @on-failure collision(?other) => (near ?other ?b) (at ?other)
    ;; @on-failure any => (at home)
    ;;
    ;; prose after an empty ';;' line is a comment, not part of a key"""


def test_every_key_of_an_annotated_action() -> None:
    text = domain_text(FULL)
    domain = load_domain(text, source="arm.pddl")
    annotation = domain.annotation("push")
    assert annotation is not None and annotation.action == "push"
    assert isinstance(annotation.gc, GoalConstraint) and annotation.gc.secondary is None
    assert isinstance(annotation.pc, PathConstraint) and annotation.pc.strength is Strength.SOFT
    assert annotation.action_type == "V"
    assert annotation.parameters == ("b", "c")
    assert annotation.carries == ("?b",) and annotation.releases == ("?c", "home")
    assert annotation.grasps == () and annotation.removes == ()
    assert annotation.backend == "rrt"
    collision, anything = annotation.on_failure
    assert (collision.cause, collision.variable) == ("collision", "other")
    assert [str(f) for f in collision.facts] == ["(near ?other ?b)", "(at ?other)"]
    assert anything.cause == "any" and anything.variable is None
    assert annotation.gc_text.startswith("{Pw Ow^g(Pw=position(?b)") and "p=[0, 1, 0]))}" in (
        annotation.gc_text
    )
    assert annotation.location.line == position(text, "@gc")[0]
    assert annotation.location.field == "action push"
    assert domain.annotation("wait") is None  # purely symbolic
    assert set(domain.annotations) == {"push"} and not domain.is_symbolic


def test_values_stay_ungrounded_and_are_located_in_the_file() -> None:
    text = domain_text(FULL)
    gc = load_domain(text, source="arm.pddl").annotations["push"].gc
    goal = gc.primary.basic(gc.primary.variables[1]).goal  # Pw (variables are sorted Ow, Pw)
    call = goal.left
    assert isinstance(call, Call) and call.function == "position"
    assert call.args == (Parameter("b"),)
    assert (call.args[0].location.line, call.args[0].location.column) == position(text, "?b)")
    assert call.args[0].location.source == "arm.pddl"


def test_bind_objects_and_failure_facts() -> None:
    annotation = load_domain(domain_text(FULL)).annotations["push"]
    assert annotation.bind(["box-a", "box-b"]) == {"b": "box-a", "c": "box-b"}
    assert annotation.objects("carries", ["box-a", "box-b"]) == ("box-a",)
    assert annotation.objects("releases", ["box-a", "box-b"]) == ("box-b", "home")
    facts = annotation.failure_facts("collision", ["box-a", "box-b"], blocker="box-c")
    assert facts == (
        Atom("near", ("box-c", "box-a")),
        Atom("at", ("box-c",)),
        Atom("at", ("home",)),
    )
    assert annotation.failure_facts("unreachable", ["box-a", "box-b"]) == (Atom("at", ("home",)),)
    with pytest.raises(A2mlError, match="blocking object"):
        annotation.failure_facts("collision", ["box-a", "box-b"])
    with pytest.raises(UnknownNameError, match="valid: collision, unreachable, limits"):
        annotation.failure_facts("crash", ["box-a", "box-b"])
    with pytest.raises(A2mlError, match="takes 2 arguments"):
        annotation.bind(["box-a"])
    with pytest.raises(UnknownNameError):
        annotation.objects("holds", ["box-a", "box-b"])


def test_the_action_types_of_fig_3() -> None:
    cases = {
        "I": ";; @pc {Pw^p(linear, d=[0, 1, 0], S=0.1)}",
        "II": ";; @gc {Pw Ow theta_sw^g(Pw=[0.3, 0, 0])}",
        "III": ";; @gc {Pw Ow^g(Pw=[0.3, 0, 0]) // Os^g(r=[0, 0, -1], l=[0, 1, 0])}",
        "IV": ";; @gc {Pw Ow^g}\n"
        ";; @pc {Os theta_e^p(Os=(rotation, axis=z_b), theta_e=void), hard}",
        "V": ";; @gc {Pw theta_sw^g(theta_sw=90deg)}\n;; @pc {Os^p(rotation, axis=l), soft}",
        "VI": ";; @gc {Pw Ow^g // Os^g}\n;; @pc {Os^p(rotation, axis=r), hard}",
        "VII": ";; @gc {Pw Ow^g // Os^g}\n;; @pc {Os^p(rotation, axis=-z_b), 'soft'}",
    }
    for expected, lines in cases.items():
        domain = load_domain(domain_text(lines))
        assert domain.annotations["push"].action_type == expected, lines


def test_a_plain_domain_is_purely_symbolic() -> None:
    domain = load_domain(PLAIN_DOMAIN)
    assert domain.is_symbolic and domain.annotations == {}
    assert domain.annotation("go") is None


# ---- located errors ---------------------------------------------------------------------------

# (annotations, the snippet the error points at (occurrence, offset), what the message says)
ERRORS = [
    (";; @goal {Pw^g}", ("@goal", 1, 0), "unknown key @goal; valid keys: gc, pc"),
    (";; @", ("@", 1, 0), "'@' starts a key"),
    (";; @gc", ("@gc", 1, 0), "@gc needs a value"),
    (";; @gc {Pw^g(G=position(?x))}", ("?x", 1, 0), "?x is not a parameter of push"),
    (";; @carries ?x", ("?x", 1, 0), "?x is not a parameter of push (its parameters: ?b ?c)"),
    (";; @removes table", ("table", 1, 0), "table is neither a ?parameter nor a constant"),
    (";; @gc {Pw^g(G=[0, 0, 0.1])}\n    ;; @gc {Pw^g}", ("@gc", 2, 0), "@gc is given twice"),
    (
        ";; @pc {Pw^p(linear, d=[0, 1, 0], S=0.1)}\n    ;; @pc {Os^p(void)}",
        ("@pc", 2, 0),
        "@pc is given twice (first at line",
    ),
    (";; @gc {Ow^p(void)}", ("{Ow^p", 1, 0), "expected a goal constraint, got a PathConstraint"),
    (";; @gc void\n    ;; @pc void", ("@pc", 1, 0), "GC and PC are both void"),
    (";; @pc {Os^p(rotation, axis=l, S=0.2), hard}", ("@pc", 1, 0), "with a void GC the path"),
    (";; @pc {Os^p(rotation, axis=l)}", ("@pc", 1, 0), "type I is {P, S}: give the size S of Os"),
    (
        ";; @gc {Pw^g}\n    ;; @pc {Os^p(rotation, axis=l, S=0.2)}",
        ("@pc", 1, 0),
        "with a goal, PC is {P, hard} or {P, soft}",
    ),
    (";; @backend ompl", ("ompl", 1, 0), "unknown backend 'ompl'; valid: auto, qp, rrt"),
    (
        ";; @gc {Pw^g}\n    ;; @grasps ?b\n    ;; @releases ?b",
        ("@releases", 1, 0),
        "?b cannot be both @grasps and @releases",
    ),
    (";; @gc {Pw^g}\n    ;; @on-failure crash => (free)", ("crash", 1, 0), "unknown failure cause"),
    (
        ";; @gc {Pw^g}\n    ;; @on-failure collision(?b) => (at ?b)",
        ("?b)", 1, 0),
        "name the blocker",
    ),
    (
        ";; @gc {Pw^g}\n    ;; @on-failure limits(?o) => (free)",
        ("(?o", 1, 0),
        "limits takes no variable",
    ),
    (
        ";; @gc {Pw^g}\n    ;; @on-failure any => (blocks ?b)",
        ("blocks", 1, 0),
        "no predicate blocks",
    ),
    (
        ";; @gc {Pw^g}\n    ;; @on-failure any => (near ?b)",
        ("(near", 1, 0),
        "near takes 2 arguments",
    ),
    (
        ";; @gc {Pw^g}\n    ;; @on-failure any => (holds ?b)",
        ("?b)", 1, 0),
        "?b is a box, but holds",
    ),
    (";; @gc {Pw^g}\n    ;; @on-failure any => (at ?z)", ("?z", 1, 0), "?z is not a parameter"),
    (";; @gc {Pw^g}\n    ;; @on-failure any => (not (at ?b))", ("not", 1, 0), "positive atoms"),
    (";; @gc {Pw^g}\n    ;; @on-failure any =>", ("=>", 1, 2), "at least one fact"),
    (";; @gc {Pw^g}\n    ;; @on-failure collision(?o) (at ?o)", ("(at", 1, 0), "expected '=>'"),
    (
        ";; @gc {Pw^g}\n    ;; @on-failure any => (free)\n    ;; @on-failure any => (free)",
        ("@on-failure", 2, 0),
        "@on-failure any is given twice",
    ),
]


@pytest.mark.parametrize(("annotations", "where", "message"), ERRORS)
def test_errors_name_the_file_line_column_and_action(
    annotations: str, where: tuple[str, int, int], message: str
) -> None:
    text = domain_text("    " + annotations)
    with pytest.raises(InputError) as caught:
        load_domain(text, source="bad.pddl")
    error = caught.value
    snippet, occurrence, offset = where
    start = text.index(":action push")
    line, column = position(text[start:], snippet, occurrence, offset)
    line += text.count("\n", 0, start)
    assert message in error.message
    assert error.location.source == "bad.pddl"
    assert (error.location.line, error.location.column) == (line, column)
    assert error.location.field == "action push"
    assert str(error).startswith(f"bad.pddl:{line}:{column} [action push]: ")


def test_a_syntax_error_on_a_continuation_line_keeps_what_was_expected() -> None:
    annotations = (
        "    ;; @gc {Pw Ow^g(Pw=position(?b),\n    ;;             Ow=(f=[1, 0, 0], p=[0, 1, 0])}"
    )
    text = domain_text(annotations)
    with pytest.raises(A2mlSyntaxError) as caught:
        load_domain(text, source="bad.pddl")
    error = caught.value
    assert (error.location.line, error.location.column) == position(text, "0])}", offset=3)
    assert error.location.field == "action push"
    assert "')'" in error.expected and error.message.count("expected one of") == 1


def test_an_annotation_outside_any_action() -> None:
    text = domain_text("", outside="  ;; @gc {Pw^g}")
    with pytest.raises(InputError, match="outside any action") as caught:
        load_domain(text, source="bad.pddl")
    location = caught.value.location
    assert (location.line, location.column, location.field) == (*position(text, "@gc"), None)
    after = domain_text("").replace("\n)\n", "\n  ;; @pc {Os^p(rotation, axis=l, S=0.1)}\n)\n")
    with pytest.raises(InputError, match="outside any action"):
        load_domain(after, source="bad.pddl")


def test_an_annotation_takes_a_line_of_its_own() -> None:
    text = domain_text("").replace(":precondition (at ?b)", ":precondition (at ?b) ;; @gc {Pw^g}")
    with pytest.raises(InputError, match="a line of its own") as caught:
        load_domain(text, source="bad.pddl")
    assert (caught.value.location.line, caught.value.location.column) == position(text, "@gc")


def test_other_comments_are_left_alone() -> None:
    text = domain_text(
        "    ; @gc a single ';' is a plain comment\n"
        "    ;;; @gc so is ';;;'\n"
        "    ;; @pc {Pw^p(linear, d=[1, 0, 0], S=0.1)}\n"
        "\n"
        "    ;; a ';;' line after a blank line is prose again"
    )
    annotation = load_domain(text).annotations["push"]
    assert annotation.action_type == "I" and annotation.gc.is_void
