"""Small tasks for the service's tests, written here so that no test waits on the flagship."""

from __future__ import annotations

import itertools
from typing import Any

CORRIDOR_DOMAIN = """(define (domain corridor)
  (:requirements :strips)
  (:predicates (at ?room) (door ?from ?to))
  (:action walk
    :parameters (?from ?to)
    :precondition (and (at ?from) (door ?from ?to))
    :effect (and (at ?to) (not (at ?from)))))"""


def corridor_problem(rooms: int = 3) -> str:
    """A symbolic-only problem: walk through `rooms` rooms in a row (rooms - 1 steps)."""
    names = [f"room{i}" for i in range(rooms)]
    doors = " ".join(f"(door {a} {b})" for a, b in itertools.pairwise(names))
    return (
        f"(define (problem walk-{rooms}) (:domain corridor) (:objects {' '.join(names)})\n"
        f"  (:init (at room0) {doors}) (:goal (at {names[-1]})))"
    )


REACH_DOMAIN = """(define (domain reach)
  (:requirements :strips)
  (:predicates (at-rest) (reached))
  (:action reach-out
    :parameters ()
    ;; @gc {Pw^g(Pw=target.position)}
    :precondition (at-rest)
    :effect (and (reached) (not (at-rest)))))"""
REACH_PROBLEM = "(define (problem reach-once) (:domain reach) (:init (at-rest)) (:goal (reached)))"
REACH_SCENE: dict[str, Any] = {
    "frame": "shoulder",
    "named_poses": {
        "target": {"position": [0.22, -0.05, -0.18], "f": [1, 0, 0], "p": [0, 1, 0]},
    },
}


def hard_task(bits: int = 20) -> tuple[str, str]:
    """A symbolic task no planner finishes in seconds: (p) and (q) are exclusive, so the goal
    (and (p) (q)) is unreachable, but the relaxed problem reaches it, so a heuristic search
    explores all 2^bits settings of the switches (each relevant: make-q needs them all on)
    before it can say so."""
    switches = " ".join(f"s{i}" for i in range(bits))
    all_on = " ".join(f"(on s{i})" for i in range(bits))
    domain = f"""(define (domain switches)
  (:requirements :strips)
  (:constants {switches})
  (:predicates (on ?x) (off ?x) (p) (q))
  (:action set :parameters (?x) :precondition (off ?x) :effect (and (on ?x) (not (off ?x))))
  (:action reset :parameters (?x) :precondition (on ?x) :effect (and (off ?x) (not (on ?x))))
  (:action make-p :parameters () :precondition (q) :effect (and (p) (not (q))))
  (:action make-q :parameters () :precondition (and (p) {all_on}) :effect (and (q) (not (p)))))"""
    offs = " ".join(f"(off s{i})" for i in range(bits))
    problem = f"""(define (problem switches-{bits}) (:domain switches)
  (:init (p) {offs}) (:goal (and (p) (q))))"""
    return domain, problem


def plan_body(domain: str, problem: str, **fields: Any) -> dict[str, Any]:
    return {"domain": domain, "problem": problem, **fields}
