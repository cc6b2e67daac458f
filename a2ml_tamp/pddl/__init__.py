"""Annotated PDDL domains and the symbolic planners (unified-planning).

A domain's actions carry their GC(A) and PC(A) in A²ML notation in `;;` comments (annotations
.py has the syntax); `load_domain` reads the domain through unified-planning's PDDLReader and
the annotations through the language layer, `load_problem` a problem over it. `plan` runs
pyperplan or Fast Downward in a persistent, reproducible, time-bounded worker. A geometric
failure becomes symbolic through `SymbolicProblem.forbid` (the grounded action refuted from
that state), `with_facts` (the facts an @on-failure rule declares), `state_after` and
`from_state` (replanning from the failure state), after Cambon et al. 2009.
"""

from a2ml_tamp.pddl.annotations import (
    BACKENDS,
    CAUSES,
    KEYS,
    ROLES,
    ActionAnnotation,
    FactPattern,
    FailureRule,
)
from a2ml_tamp.pddl.atoms import Atom, GroundAction, State
from a2ml_tamp.pddl.domain import ActionParameter, AnnotatedDomain, load_domain
from a2ml_tamp.pddl.feedback import REFUTED_PREFIX, refuted_predicate
from a2ml_tamp.pddl.planner import (
    PLANNERS,
    PlannerWorker,
    PlanStatus,
    SymbolicPlanResult,
    default_worker,
    plan,
)
from a2ml_tamp.pddl.problem import Modification, SymbolicProblem, load_problem
from a2ml_tamp.pddl.shipped import (
    shipped_domain_file,
    shipped_domains,
    shipped_problem_file,
    shipped_problems,
)
from a2ml_tamp.pddl.writing import PddlText

__all__ = [
    "BACKENDS",
    "CAUSES",
    "KEYS",
    "PLANNERS",
    "REFUTED_PREFIX",
    "ROLES",
    "ActionAnnotation",
    "ActionParameter",
    "AnnotatedDomain",
    "Atom",
    "FactPattern",
    "FailureRule",
    "GroundAction",
    "Modification",
    "PddlText",
    "PlanStatus",
    "PlannerWorker",
    "State",
    "SymbolicPlanResult",
    "SymbolicProblem",
    "default_worker",
    "load_domain",
    "load_problem",
    "plan",
    "refuted_predicate",
    "shipped_domain_file",
    "shipped_domains",
    "shipped_problem_file",
    "shipped_problems",
]
