"""unified-planning's PDDL parse with the domain's parse kept: a domain text read once is not
parsed again for each of its problems (the loop re-reads the same domain for every replan;
pyparsing takes ~100 ms on an annotated domain, the problem ~10 ms).

`PDDLReader.parse_problem_string(domain, problem)` is, in unified-planning 1.x: lower-case
both texts, pyparsing `_pp_domain` and `_pp_problem`, then `_parse_problem(domain_res,
domain, problem_res, problem)`, which builds a new Problem from the parse trees without
changing them. This does the same with the domain's tree taken from a small cache; a reader
without those members (another unified-planning version) gets the public call.

Standalone (the standard library only): the planner worker loads this file by path, without
importing a2ml_tamp.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Any

_KEPT = 8
_domain_trees: OrderedDict[str, Any] = OrderedDict()


def _lowered(text: str) -> str:
    return text.replace("\t", " ").lower()


def parse_problem_string(reader: Any, domain: str, problem: str | None = None) -> Any:
    """`reader.parse_problem_string(domain, problem)`, reusing the parse of a domain text seen
    in one of the last few calls. Raises what the reader raises."""
    build = getattr(reader, "_parse_problem", None)
    domain_grammar = getattr(reader, "_pp_domain", None)
    problem_grammar = getattr(reader, "_pp_problem", None)
    if build is None or domain_grammar is None or problem_grammar is None:
        return reader.parse_problem_string(domain, problem)
    domain = _lowered(domain)
    tree = _domain_trees.get(domain)
    if tree is None:
        tree = domain_grammar.parse_string(domain, parse_all=True)
        _domain_trees[domain] = tree
        while len(_domain_trees) > _KEPT:
            _domain_trees.popitem(last=False)
    else:
        _domain_trees.move_to_end(domain)
    if problem is None:
        return build(tree, domain, None, None)
    problem = _lowered(problem)
    return build(tree, domain, problem_grammar.parse_string(problem, parse_all=True), problem)
