"""Planning: both planners on every shipped problem (plans checked by UP's simulator), the
compilations chosen, misuse, unsupported features, time bounds and reproducibility."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from a2ml_tamp.errors import InputError, UnknownNameError
from a2ml_tamp.pddl import (
    PLANNERS,
    GroundAction,
    PlannerWorker,
    PlanStatus,
    load_domain,
    load_problem,
    plan,
)

from .helpers import FIRST_PLAN, PLAIN_DOMAIN, PLAIN_PROBLEM, SHIPPED, shipped_problem

# the plan lengths both planners find (satisficing, but these problems leave no slack)
LENGTHS = {
    ("push_box", "paper_task"): 5,
    ("push_box", "one_box"): 5,
    ("push_box", "boxes_swapped"): 5,
    ("shelf_pick_place", "cup_to_shelf"): 6,
    ("shelf_pick_place", "swap"): 18,
    ("wave_and_point", "one_visitor"): 4,
    ("wave_and_point", "two_visitors"): 8,
}


def test_every_shipped_problem_has_an_expected_length() -> None:
    assert set(LENGTHS) == set(SHIPPED)


@pytest.mark.parametrize("planner", PLANNERS)
@pytest.mark.parametrize(("domain", "problem"), SHIPPED)
def test_both_planners_solve_every_shipped_problem(worker, domain, problem, planner) -> None:
    loaded = shipped_problem(domain, problem)
    result = worker.plan(loaded, planner, timeout_s=30.0)
    assert result.status is PlanStatus.SOLVED and result.solved, result.message
    assert result.planner == planner and result.planning_time_s > 0.0
    assert len(result.plan) == LENGTHS[(domain, problem)]
    assert all(step.name in loaded.domain.action_names for step in result.plan)
    assert loaded.is_goal(loaded.state_after(result.plan))  # UP's simulator agrees
    # every shipped domain has negative preconditions: pyperplan needs them compiled away
    expected = ("negative-conditions-removing",) if planner == "pyperplan" else ()
    assert result.compilations == expected


def test_the_flagship_first_plan_pushes_a_directly(worker) -> None:
    """Not knowing that B is in the way, the planner goes straight for A (sec. 6.4 minus A4, A5)."""
    problem = shipped_problem("push_box", "paper_task")
    for planner in PLANNERS:
        steps = [str(s) for s in worker.plan(problem, planner, 30.0).plan]
        assert steps == FIRST_PLAN


def test_a_plain_domain_plans_without_compilations(worker) -> None:
    problem = load_problem(load_domain(PLAIN_DOMAIN), PLAIN_PROBLEM)
    for planner in PLANNERS:
        result = worker.plan(problem, planner, 30.0)
        assert result.compilations == ()
        assert [str(s) for s in result.plan] == [
            "(go c1 c2)",
            "(go c2 c3)",
            "(go c3 c2)",
            "(go c2 c1)",
        ]


def test_an_unsolvable_problem_is_a_result(worker) -> None:
    text = PLAIN_PROBLEM.replace("(next c2 c3) ", "")
    problem = load_problem(load_domain(PLAIN_DOMAIN), text)
    for planner in PLANNERS:
        result = worker.plan(problem, planner, 30.0)
        assert result.status is PlanStatus.UNSOLVABLE and result.plan == ()
        assert result.message


def test_misuse_raises(worker) -> None:
    problem = load_problem(load_domain(PLAIN_DOMAIN), PLAIN_PROBLEM)
    with pytest.raises(UnknownNameError, match="valid: pyperplan, fast-downward"):
        worker.plan(problem, "lama")
    assert worker.plan(problem, "fast-downward", 1e12).solved  # a huge budget is no budget
    for budget in (0, -1.0, float("nan")):
        with pytest.raises(InputError) as caught:
            worker.plan(problem, "pyperplan", budget)
        assert caught.value.location.field == "timeout_s"


NUMERIC_DOMAIN = """(define (domain fuel)
  (:requirements :strips :numeric-fluents)
  (:predicates (there))
  (:functions (fuel))
  (:action fly
    :parameters ()
    :precondition (> (fuel) 0)
    :effect (and (there) (decrease (fuel) 1))))
"""


def test_a_feature_no_compiler_removes_is_named(worker) -> None:
    domain = load_domain(NUMERIC_DOMAIN, source="fuel.pddl")
    problem = load_problem(
        domain, "(define (problem p) (:domain fuel) (:init (= (fuel) 2)) (:goal (there)))"
    )
    with pytest.raises(InputError, match="pyperplan cannot take this problem") as caught:
        worker.plan(problem, "pyperplan", 10.0)
    assert "NUMERIC" in caught.value.message and "fast-downward" in caught.value.message
    assert caught.value.location.source == "fuel.pddl"


EQUALITY_DOMAIN = """(define (domain rooms)
  (:requirements :strips :typing :equality :negative-preconditions :disjunctive-preconditions)
  (:types room)
  (:predicates (at ?r - room) (lit ?r - room))
  (:action move
    :parameters (?a - room ?b - room)
    :precondition (and (at ?a) (not (at ?b)) (not (= ?a ?b)) (or (lit ?a) (lit ?b)))
    :effect (and (not (at ?a)) (at ?b))))
"""


@pytest.mark.slow  # three compilations and two planners
def test_what_pyperplan_lacks_is_compiled_away_and_mapped_back(worker) -> None:
    domain = load_domain(EQUALITY_DOMAIN)
    text = """(define (problem p) (:domain rooms) (:objects r1 r2 r3 - room)
      (:init (at r1) (lit r2) (lit r3)) (:goal (at r3)))"""
    problem = load_problem(domain, text)
    result = worker.plan(problem, "pyperplan", 30.0)
    assert result.compilations == (
        "disjunctive-conditions-removing",
        "grounding",  # resolves (= ?a ?b); UP predicts it would not, so it is tried for real
        "negative-conditions-removing",
    )
    assert result.plan == (GroundAction("move", ("r1", "r3")),)  # mapped back three times
    assert problem.is_goal(problem.state_after(result.plan))
    assert worker.plan(problem, "fast-downward", 30.0).compilations == ()


def pigeonholes(pigeons: int, holes: int) -> tuple[str, str]:
    """More pigeons than holes: the delete relaxation says yes, the search never ends."""
    domain = """(define (domain holes)
  (:requirements :strips :typing)
  (:types pigeon hole)
  (:predicates (unplaced ?p - pigeon) (placed ?p - pigeon) (empty ?h - hole)
               (in ?p - pigeon ?h - hole))
  (:action place
    :parameters (?p - pigeon ?h - hole)
    :precondition (and (unplaced ?p) (empty ?h))
    :effect (and (not (unplaced ?p)) (placed ?p) (not (empty ?h)) (in ?p ?h)))
  (:action take
    :parameters (?p - pigeon ?h - hole)
    :precondition (in ?p ?h)
    :effect (and (unplaced ?p) (not (placed ?p)) (empty ?h) (not (in ?p ?h)))))
"""
    names = " ".join(f"p{i}" for i in range(pigeons))
    spots = " ".join(f"h{i}" for i in range(holes))
    init = [f"(unplaced p{i})" for i in range(pigeons)] + [f"(empty h{i})" for i in range(holes)]
    goal = " ".join(f"(placed p{i})" for i in range(pigeons))
    problem = (
        f"(define (problem holes) (:domain holes) (:objects {names} - pigeon {spots} - hole)"
        f" (:init {' '.join(init)}) (:goal (and {goal})))"
    )
    return domain, problem


@pytest.mark.slow
@pytest.mark.parametrize("planner", PLANNERS)
def test_a_hard_problem_times_out_within_about_its_budget(worker, planner) -> None:
    domain, text = pigeonholes(14, 13)
    hard = load_problem(load_domain(domain), text)
    worker.plan(load_problem(load_domain(PLAIN_DOMAIN), PLAIN_PROBLEM), planner, 30.0)  # warm
    began = time.perf_counter()
    result = worker.plan(hard, planner, timeout_s=1.0)
    waited = time.perf_counter() - began
    assert result.status is PlanStatus.TIMEOUT and result.plan == ()
    assert "budget of 1 s" in result.message
    # the call gives up at budget + 0.5 s; the margin is for a loaded machine
    assert 1.0 <= waited < 2.5 and result.planning_time_s < 2.5
    # the worker (restarted if it had to be killed) plans again
    small = load_problem(load_domain(domain), pigeonholes(2, 2)[1])
    after = worker.plan(small, planner, 30.0)
    assert after.solved and len(after.plan) == 2


@pytest.mark.slow
def test_runs_are_reproducible_in_one_worker_and_across_fresh_ones(worker) -> None:
    """swap leaves the planner a choice of buffer place; the plan must not change."""
    problem = shipped_problem("shelf_pick_place", "swap")
    assert worker.info is not None and worker.info["hash_randomization"] == 0
    with PlannerWorker() as first, PlannerWorker() as second:
        first.start()
        second.start()  # both import at once
        for planner in PLANNERS:
            plans = {tuple(worker.plan(problem, planner, 30.0).plan) for _ in range(3)}
            assert len(plans) == 1
            for fresh in (first, second):
                assert tuple(fresh.plan(problem, planner, 30.0).plan) in plans
        assert first.pid != second.pid != worker.pid


def test_the_module_level_plan_uses_the_shared_worker(worker) -> None:
    problem = load_problem(load_domain(PLAIN_DOMAIN), PLAIN_PROBLEM)
    worker.plan(problem)  # a worker restarted by a timeout test is ready again
    first = plan(problem)
    assert first.planner == "pyperplan" and first.solved
    second = plan(problem)
    assert first.startup_time_s == second.startup_time_s == 0.0 and second.plan == first.plan
    assert isinstance(first.plan[0], GroundAction) and str(first.plan[0]) == "(go c1 c2)"


def test_a_forked_child_starts_its_own_worker(worker) -> None:
    """A pre-fork server's children must not talk through their parent's pipes."""
    problem = load_problem(load_domain(PLAIN_DOMAIN), PLAIN_PROBLEM)
    assert worker.plan(problem).solved
    parent = worker.pid
    child = os.fork()
    if child == 0:  # the child: its first start() spawns a worker of its own
        worker.start()
        os._exit(0 if worker.pid not in (None, parent) else 1)
    _, status = os.waitpid(child, 0)
    assert os.WEXITSTATUS(status) == 0
    assert worker.pid == parent and worker.plan(problem).solved


_KILLED_PARENT = """
import sys, threading
sys.path.insert(0, {tests!r})
from a2ml_tamp.pddl import PlannerWorker, load_domain, load_problem
from pddl.test_pddl_planning import pigeonholes
domain, text = pigeonholes(14, 13)
worker = PlannerWorker()
worker.start()
hard = load_problem(load_domain(domain), text)
threading.Thread(target=worker.plan, args=(hard, {planner!r}, 120.0), daemon=True).start()
print(worker.pid, flush=True)
threading.Event().wait()
"""


def _gone(pid: int) -> bool:
    """No such process, or a zombie left for init to reap."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return True
    return stat[stat.rfind(")") + 2] == "Z"


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc").is_dir(), reason="finds processes through /proc (Linux)")
@pytest.mark.parametrize("planner", PLANNERS)
def test_a_worker_whose_parent_is_killed_stops_planning(planner) -> None:
    """A parent killed mid-plan (SIGKILL: a Celery hard time limit, the OOM killer) leaves no
    planner running for nobody: the worker notices within ORPHAN_CHECK_S and exits."""
    tests = str(Path(__file__).resolve().parent.parent)
    code = _KILLED_PARENT.format(tests=tests, planner=planner)
    parent = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert parent.stdout is not None
        worker = int(parent.stdout.readline())
        time.sleep(3.0)  # the worker imports and starts planning (it never finishes)
        assert not _gone(worker)
    finally:
        parent.kill()
        parent.wait()
    deadline = time.monotonic() + 10.0
    while not _gone(worker) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _gone(worker), "the planner worker plans on after its parent was killed"
