"""Feedback (Cambon et al. 2009): forbid a grounded action from a state, add the facts a
failure cause declares, the state after a prefix, replanning from it; the flagship story."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from a2ml_tamp.errors import InputError, UnknownNameError
from a2ml_tamp.pddl import PLANNERS, Atom, GroundAction, load_domain, load_problem

from .helpers import FIRST_PLAN, PAPER_A1_A7, PLAIN_DOMAIN, PLAIN_PROBLEM, shipped_problem

BEFORE_THE_PUSH = FIRST_PLAN[:-1]  # the prefix executed when pushing A fails


def corridor():
    return load_problem(load_domain(PLAIN_DOMAIN), PLAIN_PROBLEM)


def test_forbid_blocks_exactly_that_grounding_until_another_action_is_applied() -> None:
    problem = corridor()
    at_c2 = problem.state_after(["(go c1 c2)"])
    forbidden = problem.forbid("go", ["c2", "c3"], at_c2)
    refuted = Atom("a2ml-refuted-go", ("c2", "c3"))
    assert forbidden.initial_state == at_c2 | {refuted}
    with pytest.raises(InputError, match=r"\(go c2 c3\), is not applicable: \(not \(a2ml-refuted"):
        forbidden.state_after(["(go c2 c3)"])
    # another grounding of the same action is allowed, and it changes the world
    back = forbidden.state_after(["(go c2 c1)"])
    assert refuted not in back
    # after any other action, the refuted one is possible again
    again = forbidden.state_after(["(go c2 c1)", "(go c1 c2)", "(go c2 c3)"])
    assert Atom("robot-at", ("c3",)) in again and refuted not in again
    # the original problem is untouched
    assert problem.state_after(["(go c1 c2)", "(go c2 c3)"])
    assert problem.modifications == ()
    (change,) = forbidden.modifications
    assert change.kind == "forbid" and change.pddl == "(a2ml-refuted-go c2 c3)"
    assert "(go c2 c3)" in change.description


def test_forbid_keeps_the_domain_strips_and_adds_the_predicate_once() -> None:
    problem = corridor()
    once = problem.forbid("go", ["c1", "c2"])
    twice = once.forbid("go", ["c2", "c1"])
    domain = twice.to_pddl().domain
    assert domain.count("(a2ml-refuted-go ?from - cell ?to - cell)") == 1  # declared once
    assert domain.count("(not (a2ml-refuted-go ?from ?to))") == 1  # required once
    assert "(not (a2ml-refuted-go c1 c2))" in domain and "(not (a2ml-refuted-go c2 c1))" in domain
    assert "forall" not in domain and "when" not in domain
    assert [m.pddl for m in twice.modifications] == [
        "(a2ml-refuted-go c1 c2)",
        "(a2ml-refuted-go c2 c1)",
    ]
    assert {Atom("a2ml-refuted-go", ("c1", "c2")), Atom("a2ml-refuted-go", ("c2", "c1"))} <= (
        twice.initial_state
    )


@pytest.mark.slow
def test_a_forbidden_first_step_changes_the_plan(worker) -> None:
    """c1 has one exit; from c2 the robot may not go on to c3 at once: it steps back first."""
    problem = corridor()
    at_c2 = problem.state_after(["(go c1 c2)"])
    forbidden = problem.forbid("go", ["c2", "c3"], at_c2)
    for planner in PLANNERS:
        steps = [str(s) for s in worker.plan(forbidden, planner, 30.0).plan]
        assert steps[0] != "(go c2 c3)" and "(go c2 c3)" in steps
        assert forbidden.is_goal(forbidden.state_after(steps))


def test_misuse_of_forbid_and_state_after() -> None:
    problem = corridor()
    with pytest.raises(UnknownNameError, match="valid: go"):
        problem.forbid("fly", ["c1"])
    with pytest.raises(UnknownNameError, match="valid: c1, c2, c3"):
        problem.state_after([GroundAction("go", ("c1", "c9"))])
    with pytest.raises(InputError, match="go takes 2 arguments, got 1"):
        problem.state_after(["(go c1)"])
    with pytest.raises(InputError, match=r"step 2, \(go c1 c2\), is not applicable"):
        problem.state_after(["(go c1 c2)", "(go c1 c2)"])


def test_with_facts_validates_and_records() -> None:
    problem = shipped_problem("push_box", "paper_task")
    facts = ["(obstructs box-b box-a)", Atom("path-blocked", ("box-a",))]
    added = problem.with_facts(facts)
    assert added.initial_state == problem.initial_state | {
        Atom("obstructs", ("box-b", "box-a")),
        Atom("path-blocked", ("box-a",)),
    }
    (change,) = added.modifications
    assert change.kind == "facts" and change.pddl == "(obstructs box-b box-a) (path-blocked box-a)"
    assert problem.accepts("(obstructs thing box-a)")  # an item is movable
    for bad, why in [
        ("(obstructs table box-a)", "no object table"),
        ("(obstructs box-b thing)", "thing is a item, but obstructs takes a box"),
        ("(blocks box-b box-a)", "no predicate blocks"),
        ("(path-blocked box-a box-b)", "takes 1 arguments, got 2"),
    ]:
        assert not problem.accepts(bad)
        with pytest.raises(InputError, match=why):
            problem.with_facts([bad])
    with pytest.raises(InputError, match="not a ground atom"):
        problem.with_facts(["obstructs box-b box-a"])


@pytest.mark.slow
def test_the_flagship_replans_with_the_declared_facts(worker) -> None:
    """Sec. 6.4: the first plan pushes A; the push collides with B; the facts push declares for
    a collision make the planner move B first: the paper's A1-A7."""
    problem = shipped_problem("push_box", "paper_task")
    first = worker.plan(problem, "pyperplan", 30.0)
    failed = first.plan[-1]
    assert [str(s) for s in first.plan] == FIRST_PLAN
    facts = problem.domain.annotation(failed.name).failure_facts(
        "collision", failed.args, blocker="box-b"
    )
    # B was not moved by the prefix: replan from the initial state with the facts
    replanned = problem.with_facts(facts)
    for planner in PLANNERS:
        result = worker.plan(replanned, planner, 30.0)
        assert [str(s) for s in result.plan] == PAPER_A1_A7
        assert replanned.is_goal(replanned.state_after(result.plan))


def test_replanning_from_the_failure_state_keeps_the_prefix(worker) -> None:
    problem = shipped_problem("push_box", "paper_task")
    prefix = [GroundAction.parse(s) for s in BEFORE_THE_PUSH]
    at_failure = problem.state_after(prefix)
    assert Atom("ready-to-push", ("box-a",)) in at_failure
    assert Atom("in-trash", ("thing",)) in at_failure
    facts = problem.domain.annotations["push"].failure_facts("collision", ["box-a"], "box-b")
    # forbid from the failure state, then add the facts to that problem's (new) initial state;
    # with_facts(facts, at_failure) would start again from at_failure, without the refutation
    learned = problem.forbid("push", ["box-a"], at_failure).with_facts(facts)
    assert learned.initial_state == at_failure | {
        Atom("a2ml-refuted-push", ("box-a",)),
        *facts,
    }
    assert [m.kind for m in learned.modifications] == ["forbid", "facts"]
    for planner in PLANNERS:
        rest = [str(s) for s in worker.plan(learned, planner, 30.0).plan]
        assert rest == [
            "(withdraw box-a)",
            "(approach-to-move box-b)",
            "(move-away box-b box-a)",
            "(approach-to-push box-a)",
            "(push box-a)",
        ]
    # the executed prefix and the new plan together reach the goal (with B in the way)
    whole = problem.with_facts(facts)
    assert whole.is_goal(whole.state_after([*BEFORE_THE_PUSH, *rest]))


def test_from_state_replaces_the_initial_state() -> None:
    problem = shipped_problem("push_box", "paper_task")
    prefix = ["(drop thing)", "(retract)"]
    state = problem.state_after(prefix)
    assert state == {
        Atom("hand-empty"),
        Atom("in-trash", ("thing",)),
        Atom("hand-beside-torso"),
    }
    later = problem.from_state(state)
    assert later.initial_state == state and later.modifications[0].kind == "state"
    assert later.state_after([]) == state
    assert later.state_after(["(raise-hand)"]) == (state - {Atom("hand-beside-torso")}) | {
        Atom("hand-over-table")
    }
    assert not later.is_goal(state)
    with pytest.raises(InputError, match=r"is not applicable: \(holding thing\)"):
        later.state_after(["(drop thing)"])


SCRIPT = """
import sys
from a2ml_tamp.pddl import load_domain, load_problem, shipped_domain_file, shipped_problem_file
domain = load_domain(shipped_domain_file("shelf_pick_place"))
problem = load_problem(domain, shipped_problem_file("shelf_pick_place", "swap"))
state = problem.state_after(["(reach-item cup table-left)", "(grasp cup)"])
changed = problem.forbid("lift", ["cup", "table-left"], state)
changed = changed.forbid("reach-item", ["can", "shelf-low"])
changed = changed.with_facts(["(out-of-reach shelf-high)"])
text = changed.to_pddl()
print(text.domain + text.problem)
"""


@pytest.mark.slow
def test_the_pddl_text_is_the_same_in_every_process() -> None:
    """The planner reads this text: it must not follow the caller's string hashing."""
    runs = [
        subprocess.Popen(
            [sys.executable, "-c", SCRIPT],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env={**os.environ, "PYTHONHASHSEED": seed},
        )
        for seed in ("1", "3")  # UP's own PDDLWriter lists the constants differently in these
    ]
    texts = set()
    for run in runs:
        out, err = run.communicate(timeout=120)
        assert run.returncode == 0, err
        texts.add(out)
    assert len(texts) == 1
    text = texts.pop()
    assert "(:constants" in text and json.dumps(text)  # constants exist, so their order matters


TALKING_CORRIDOR = PLAIN_DOMAIN.replace(
    "(visited ?to))))",
    "(visited ?to)))\n  (:action say\n    :parameters (?c - cell)\n"
    "    :precondition (robot-at ?c)\n    :effect (visited ?c)))",
)


def test_a_motionless_action_leaves_the_refutation_standing() -> None:
    """`say` (purely symbolic: no motion) does not change the world the refuted `go` failed
    in: the refutation stands after it; a `go` (a motion) still lifts it."""
    problem = load_problem(load_domain(TALKING_CORRIDOR), PLAIN_PROBLEM)
    at_c2 = problem.state_after(["(go c1 c2)"])
    refuted = Atom("a2ml-refuted-go", ("c2", "c3"))
    kept = problem.forbid("go", ["c2", "c3"], at_c2, motionless=["say"])
    assert refuted in kept.state_after(["(say c2)"])
    with pytest.raises(InputError, match=r"\(go c2 c3\), is not applicable"):
        kept.state_after(["(say c2)", "(go c2 c3)"])
    assert refuted not in kept.state_after(["(go c2 c1)"])
    assert "every action but say deletes" in kept.modifications[-1].description
    # without `motionless`, any action lifts it (as before)
    lifted = problem.forbid("go", ["c2", "c3"], at_c2)
    assert refuted not in lifted.state_after(["(say c2)"])
