"""Loading domains and problems: every shipped one, the paper's table on push_box, the scene
names each domain documents, and bad PDDL located in the file it is in."""

from __future__ import annotations

from dataclasses import fields, is_dataclass
from pathlib import Path

import pytest

from a2ml_tamp.errors import InputError, UnknownNameError
from a2ml_tamp.language.expressions import Call, Name
from a2ml_tamp.pddl import (
    ActionParameter,
    Atom,
    load_domain,
    load_problem,
    shipped_domain_file,
    shipped_domains,
    shipped_problem_file,
    shipped_problems,
)

from .helpers import PLAIN_DOMAIN, PLAIN_PROBLEM, SHIPPED, position, shipped_domain, shipped_problem


def test_the_shipped_domains_and_problems() -> None:
    assert {"push_box", "shelf_pick_place", "wave_and_point"} <= set(shipped_domains())
    assert "paper_task" in shipped_problems("push_box")
    for name in shipped_domains():
        assert len(shipped_problems(name)) >= 2
        assert shipped_domain(name).annotations, f"{name} is not annotated"
    with pytest.raises(UnknownNameError, match="valid: push_box"):
        shipped_domain_file("push-box")
    with pytest.raises(UnknownNameError, match="paper_task"):
        shipped_problem_file("push_box", "paper")


@pytest.mark.parametrize(("domain", "problem"), SHIPPED)
def test_every_shipped_problem_loads(domain: str, problem: str) -> None:
    loaded = shipped_problem(domain, problem)
    assert loaded.domain is shipped_domain(domain)
    assert loaded.name == problem and loaded.objects and loaded.goal.startswith("(")
    assert loaded.source == str(shipped_problem_file(domain, problem))
    for atom in loaded.initial_state:
        assert loaded.accepts(atom)


def test_push_box_carries_the_papers_table() -> None:
    """Sec. 6.4: A1 III, A2 IV, A3 V, A4 II, A5 I, A6 V, A7 I; what moves, what is removed."""
    domain = shipped_domain("push_box")
    types = {name: a.action_type for name, a in domain.annotations.items()}
    assert types == {
        "drop": "III",
        "retract": "IV",
        "raise-hand": "V",
        "approach-to-move": "II",
        "move-away": "I",
        "approach-to-push": "V",
        "push": "I",
        "withdraw": "II",
    }
    push = domain.annotations["push"]
    assert push.objects("carries", ["box-a"]) == ("box-a",)
    assert push.failure_facts("collision", ["box-a"], "box-b") == (
        Atom("obstructs", ("box-b", "box-a")),
        Atom("path-blocked", ("box-a",)),
    )
    assert domain.annotations["drop"].objects("removes", ["thing"]) == ("thing",)
    assert domain.annotations["move-away"].objects("carries", ["box-b", "box-a"]) == ("box-b",)
    assert domain.parameters("move-away") == (
        ActionParameter("o", "box"),
        ActionParameter("b", "box"),
    )
    problem = shipped_problem("push_box", "paper_task")
    assert problem.objects == {"box-a": "box", "box-b": "box", "thing": "item"}
    assert problem.initial_state == {Atom("holding", ("thing",))}
    assert problem.goal == "(pushed-aside box-a)"
    assert problem.objects_of("movable") == ("box-a", "box-b", "thing")
    assert problem.objects_of("box") == ("box-a", "box-b")


def _scene_names(value: object, found: set[str]) -> set[str]:
    if isinstance(value, Name):
        found.add(value.name)
    elif isinstance(value, Call):
        found.add(value.function)
        _scene_names(value.args, found)
    elif isinstance(value, (tuple, list)):
        for item in value:
            _scene_names(item, found)
    elif is_dataclass(value) and not isinstance(value, type):
        for f in fields(value):
            _scene_names(getattr(value, f.name), found)
    return found


BUILTINS = {"sin", "cos", "tan", "asin", "acos", "atan2", "sqrt", "norm", "unit", "cross", "dot"}


@pytest.mark.parametrize("name", shipped_domains())
def test_each_domain_documents_the_scene_names_it_uses(name: str) -> None:
    """The header comment lists every name and function the annotations ask the scene for."""
    domain = shipped_domain(name)
    header = domain.text.split("(define", 1)[0]
    used: set[str] = set()
    for annotation in domain.annotations.values():
        _scene_names((annotation.gc, annotation.pc), used)
    used -= BUILTINS
    assert used, "the annotations should refer to the scene"
    missing = sorted(n for n in used if n not in header)
    assert not missing, f"{name}'s header does not document {missing}"
    small = {"position", "top", "side"}
    functions = {n for n in used if f"{n}(?" in header or f"{n}(" in header} & small
    assert functions <= small


def test_domain_and_problem_from_text_paths_and_files(tmp_path: Path) -> None:
    domain = load_domain(PLAIN_DOMAIN)
    assert domain.source == "<domain>" and domain.name == "corridor"
    assert domain.action_names == ("go",)
    problem = load_problem(domain, PLAIN_PROBLEM, source="three.pddl")
    assert problem.source == "three.pddl" and problem.text == PLAIN_PROBLEM
    assert problem.objects == {"c1": "cell", "c2": "cell", "c3": "cell"}
    assert Atom("robot-at", ("c1",)) in problem.initial_state and len(problem.initial_state) == 5
    assert problem.goal == "(and (visited c3) (robot-at c1))"
    path = tmp_path / "corridor.pddl"
    path.write_text(PLAIN_DOMAIN, encoding="utf-8")
    assert load_domain(path).source == str(path)
    assert load_domain(str(path)).text == PLAIN_DOMAIN
    with pytest.raises(UnknownNameError, match="valid: go"):
        domain.parameters("fly")
    assert domain.parameters("GO") == (
        ActionParameter("from", "cell"),
        ActionParameter("to", "cell"),
    )


def test_files_that_cannot_be_read(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="cannot read the domain file") as caught:
        load_domain(tmp_path / "missing.pddl")
    assert caught.value.location.source == str(tmp_path / "missing.pddl")
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"\xff\xfe(define")
    with pytest.raises(InputError, match="not UTF-8"):
        load_domain(binary)
    with pytest.raises(InputError, match="cannot read the problem file"):
        load_problem(load_domain(PLAIN_DOMAIN), tmp_path / "missing-problem.pddl")


BAD_DOMAINS = [
    # (edit of PLAIN_DOMAIN, snippet located (offset), message)
    (("(visited ?to))))", "(visited ?to) ((())))"), None, "expected ')', found end of text"),
    (("(robot-at ?to)", "(robot-of ?to)"), ("(robot-of ?to)", 0), "not able to handle"),
    (("(next ?from ?to)", "(next ?from ?to ?to)"), ("(next ?from ?to ?to)", 0), "has arity 2"),
    (("?to - cell)", "?to - room)"), ("?to - room", 0), "undefined parameter's type"),
    (("(visited ?to)", "(visited ?where)"), ("?where", 0), "undefined name found: where"),
]


@pytest.mark.parametrize(("edit", "where", "message"), BAD_DOMAINS)
def test_bad_domains_are_located(edit: tuple[str, str], where, message: str) -> None:
    text = PLAIN_DOMAIN.replace(*edit)
    assert text != PLAIN_DOMAIN
    with pytest.raises(InputError) as caught:
        load_domain(text, source="corridor.pddl")
    error = caught.value
    assert error.location.source == "corridor.pddl" and message in error.message.lower()
    assert error.location.line is not None and error.location.column is not None
    if where is not None:
        assert (error.location.line, error.location.column) == position(text, where[0], 1, where[1])


BAD_PROBLEMS = [
    (("(next c3 c2))", "(next c3 c9))"), ("c9", 0), "invalid expression: c9"),
    (("(next c3 c2))", "(next c3 c2) (nest c1 c1))"), ("(nest c1 c1)", 0), "not able to handle"),
    (("- cell)", "- room)"), ("room", 0), "unknown name 'room'"),
    (("(:domain corridor)", "(:domain hallway)"), ("hallway", 0), "for domain hallway"),
    (("(robot-at c1))))", "(robot-at c1)))))"), None, "expected end of text"),
    (("(:init", "(:init ("), None, "expected"),
]


@pytest.mark.parametrize(("edit", "where", "message"), BAD_PROBLEMS)
def test_bad_problems_are_located_in_the_problem(
    edit: tuple[str, str], where, message: str
) -> None:
    domain = load_domain(PLAIN_DOMAIN, source="corridor.pddl")
    text = PLAIN_PROBLEM.replace(*edit)
    assert text != PLAIN_PROBLEM
    with pytest.raises(InputError) as caught:
        load_problem(domain, text, source="three.pddl")
    error = caught.value
    assert error.location.source == "three.pddl", error
    assert message in error.message.lower(), error
    assert error.location.line is not None
    if where is not None:
        assert (error.location.line, error.location.column) == position(text, where[0], 1, where[1])


def test_an_empty_text_is_bad_input() -> None:
    with pytest.raises(InputError, match=r"<domain>:1:2: bad PDDL domain: Expected 'define'"):
        load_domain("(")
