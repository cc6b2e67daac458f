"""Helpers of the PDDL layer's tests: the shipped domains and problems, a tiny plain domain,
and where a snippet sits in a text (line, column)."""

from __future__ import annotations

import functools

from a2ml_tamp.pddl import (
    load_domain,
    load_problem,
    shipped_domain_file,
    shipped_domains,
    shipped_problem_file,
    shipped_problems,
)

SHIPPED = [(d, p) for d in shipped_domains() for p in shipped_problems(d)]

# push_box/paper_task (sec. 6.4): the first plan, not knowing B is in A's way, and the
# paper's A1-A7, once the failure of pushing A has been fed back
FIRST_PLAN = [
    "(drop thing)",
    "(retract)",
    "(raise-hand)",
    "(approach-to-push box-a)",
    "(push box-a)",
]
PAPER_A1_A7 = [
    "(drop thing)",
    "(retract)",
    "(raise-hand)",
    "(approach-to-move box-b)",
    "(move-away box-b box-a)",
    "(approach-to-push box-a)",
    "(push box-a)",
]

PLAIN_DOMAIN = """(define (domain corridor)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (robot-at ?c - cell) (next ?a - cell ?b - cell) (visited ?c - cell))
  (:action go
    :parameters (?from - cell ?to - cell)
    :precondition (and (robot-at ?from) (next ?from ?to))
    :effect (and (not (robot-at ?from)) (robot-at ?to) (visited ?to))))
"""

ANNOTATED_TEMPLATE = """(define (domain arm)
  (:requirements :strips :typing)
  (:types box hand - object)
  (:constants home - box)
  (:predicates (at ?b - box) (near ?a - box ?b - box) (holds ?h - hand) (free))
{outside}
  (:action push
    :parameters (?b - box ?c - box)
{annotations}
    :precondition (at ?b)
    :effect (not (at ?b)))

  (:action wait
    :parameters ()
    :precondition (free)
    :effect (free))
)
"""


def domain_text(annotations: str, outside: str = "") -> str:
    """A domain whose action `push` (?b ?c - box) carries `annotations` (`;;` lines)."""
    return ANNOTATED_TEMPLATE.format(annotations=annotations, outside=outside)


PLAIN_PROBLEM = """(define (problem three) (:domain corridor)
  (:objects c1 c2 c3 - cell)
  (:init (robot-at c1) (next c1 c2) (next c2 c1) (next c2 c3) (next c3 c2))
  (:goal (and (visited c3) (robot-at c1))))
"""


@functools.cache
def shipped_domain(name: str):
    return load_domain(shipped_domain_file(name))


@functools.cache
def shipped_problem(domain: str, problem: str):
    return load_problem(shipped_domain(domain), shipped_problem_file(domain, problem))


def position(text: str, snippet: str, occurrence: int = 1, offset: int = 0) -> tuple[int, int]:
    """The 1-based line and column of the `occurrence`-th `snippet` in `text` (plus offset)."""
    index = -1
    for _ in range(occurrence):
        index = text.index(snippet, index + 1)
    index += offset
    line = text.count("\n", 0, index) + 1
    return line, index - (text.rfind("\n", 0, index) + 1) + 1
