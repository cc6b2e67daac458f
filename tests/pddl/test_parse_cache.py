"""The domain-tree cache gives the very Problem unified-planning's public call gives, for every
shipped domain and problem, in any order, with a total-cost domain read in between."""

from __future__ import annotations

from pathlib import Path

import pytest
from unified_planning.io import PDDLReader

from a2ml_tamp.pddl import parse_cache

ROOT = Path(__file__).resolve().parents[2]
PAIRS = sorted(
    (domain, problem)
    for domain in (ROOT / "domains").glob("*/domain.pddl")
    for problem in (ROOT / "problems" / domain.parent.name).glob("*.pddl")
)
COSTED = """(define (domain costed) (:requirements :strips :action-costs)
  (:predicates (done)) (:functions (total-cost) - number)
  (:action finish :parameters () :precondition ()
    :effect (and (done) (increase (total-cost) 1))))"""
COSTED_PROBLEM = """(define (problem p) (:domain costed) (:init (= (total-cost) 0))
  (:goal (done)) (:metric minimize (total-cost)))"""


def test_every_shipped_pair_is_found():
    assert len(PAIRS) >= 6


@pytest.mark.slow
@pytest.mark.parametrize("repeat", [0, 1])
def test_cached_parses_equal_the_public_parse(repeat):
    pairs = PAIRS if repeat == 0 else list(reversed(PAIRS))
    for domain_path, problem_path in pairs:
        domain, problem = domain_path.read_text(), problem_path.read_text()
        expected = PDDLReader().parse_problem_string(domain, problem)
        for _ in range(2):  # the second parse takes the domain's tree from the cache
            parsed = parse_cache.parse_problem_string(PDDLReader(), domain, problem)
            assert parsed == expected and str(parsed) == str(expected)
        domain_only = parse_cache.parse_problem_string(PDDLReader(), domain)
        assert str(domain_only) == str(PDDLReader().parse_problem_string(domain))
        costed = parse_cache.parse_problem_string(PDDLReader(), COSTED, COSTED_PROBLEM)
        assert str(costed) == str(PDDLReader().parse_problem_string(COSTED, COSTED_PROBLEM))


def test_a_reader_without_the_private_members_gets_the_public_call():
    class Public:
        def parse_problem_string(self, domain, problem=None):
            return ("public", domain, problem)

    assert parse_cache.parse_problem_string(Public(), "(d)", "(p)") == ("public", "(d)", "(p)")
