"""A PDDL problem over an annotated domain, and the changes the feedback loop makes to it.

Every change returns a new SymbolicProblem and records what it added (`modifications`), so a
plan result can report each replan's `fact_added` as PDDL text.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Literal

from a2ml_tamp.errors import InputError, Location
from a2ml_tamp.pddl import feedback
from a2ml_tamp.pddl.atoms import Atom, GroundAction, State, as_atoms, pddl_text
from a2ml_tamp.pddl.domain import AnnotatedDomain
from a2ml_tamp.pddl.reader import read_problem, source_text
from a2ml_tamp.pddl.writing import PddlText, write_pddl

if TYPE_CHECKING:
    from unified_planning.model import Problem


@dataclass(frozen=True)
class Modification:
    """One change to a problem: what kind, the ground facts it made true, and in words."""

    kind: Literal["forbid", "facts", "state"]
    facts: tuple[Atom, ...]
    description: str

    @property
    def pddl(self) -> str:
        """The facts added, as PDDL text: `(obstructs box-b box-a)`."""
        return pddl_text(self.facts)


@dataclass(frozen=True, eq=False)
class SymbolicProblem:
    """A problem read by unified-planning over `domain`: its objects (name -> type), its
    initial state (the true ground atoms), its goal (PDDL text), and the modifications that
    made it from the problem as written."""

    domain: AnnotatedDomain
    name: str
    source: str
    text: str  # the problem as written (before any modification)
    objects: Mapping[str, str]
    initial_state: State
    goal: str
    modifications: tuple[Modification, ...] = ()
    _problem: Problem = field(default=None, repr=False)

    @property
    def up_problem(self) -> Problem:
        """unified-planning's Problem (with every modification); do not modify it."""
        return self._problem

    def objects_of(self, type_name: str) -> tuple[str, ...]:
        """The objects of `type_name` or of its subtypes."""
        return tuple(
            o.name
            for o in self._problem.all_objects
            if o.type.name == type_name or _has_ancestor(o.type, type_name)
        )

    def accepts(self, fact: Atom | str) -> bool:
        """Whether `fact` is a ground atom of this problem (predicate, arity, objects, types)."""
        return feedback.fact_error(self._problem, as_atoms([fact])[0]) is None

    def to_pddl(self) -> PddlText:
        """The problem with its modifications as PDDL texts (UP's PDDLWriter)."""
        return write_pddl(self._problem)

    # -- the feedback loop's changes (feedback.py)

    def forbid(
        self,
        action: str,
        args: Sequence[str],
        state: Iterable[Atom] | None = None,
        motionless: Iterable[str] = (),
    ) -> SymbolicProblem:
        """The problem from `state` (default: this problem's initial state) with the grounded
        action `action(args)` refuted there: blocked until another grounded action is applied,
        one of `motionless` (purely symbolic actions: the world unchanged) excepted. A given
        `state` replaces the initial state as a whole."""
        start = self.initial_state if state is None else frozenset(state)
        keeping = tuple(m.lower() for m in motionless)
        new, fact = feedback.forbid(self._problem, action, tuple(args), start, keeping)
        step = GroundAction(action.lower(), tuple(a.lower() for a in args))
        predicate = feedback.refuted_predicate(step.name)
        but = f" but {', '.join(keeping)}" if keeping else ""
        text = (
            f"forbid {step}: {step.name} requires (not ({predicate} ...)), every action"
            f"{but} deletes {fact}"
        )
        return self._changed(new, Modification("forbid", (fact,), text))

    def with_facts(
        self, facts: Iterable[Atom | str], state: Iterable[Atom] | None = None
    ) -> SymbolicProblem:
        """The problem from `state` (default: this problem's initial state) with `facts` true
        as well. A given `state` replaces the initial state as a whole, so after `forbid(a,
        args, s)` call `with_facts(facts)`, not `with_facts(facts, s)`, to keep the refutation."""
        added = as_atoms(facts)
        start = self.initial_state if state is None else frozenset(state)
        new = feedback.with_state(self._problem, start | set(added))
        text = f"facts {pddl_text(added)} added"
        return self._changed(new, Modification("facts", added, text))

    def from_state(self, state: Iterable[Atom]) -> SymbolicProblem:
        """The same problem with `state` as its initial state."""
        wanted = frozenset(state)
        new = feedback.with_state(self._problem, wanted)
        text = f"initial state replaced ({len(wanted)} true atoms)"
        return self._changed(new, Modification("state", (), text))

    def state_after(self, prefix: Sequence[GroundAction | str]) -> State:
        """The state after applying the plan prefix from the initial state (UP's sequential
        simulator); InputError if a step is not applicable."""
        steps = [s if isinstance(s, GroundAction) else GroundAction.parse(s) for s in prefix]
        return feedback.state_after(self._problem, steps)

    def is_goal(self, state: Iterable[Atom]) -> bool:
        """Whether `state` satisfies the goal."""
        return feedback.is_goal(self._problem, frozenset(state))

    def _changed(self, new: Problem, change: Modification) -> SymbolicProblem:
        return _wrap(self.domain, new, self.source, self.text, (*self.modifications, change))


def _has_ancestor(kind: object, name: str) -> bool:
    current = getattr(kind, "father", None)
    while current is not None:
        if current.name == name:
            return True
        current = current.father
    return False


def _wrap(
    domain: AnnotatedDomain,
    problem: Problem,
    source: str,
    text: str,
    modifications: tuple[Modification, ...] = (),
) -> SymbolicProblem:
    goals = [feedback.pddl_of(problem, g) for g in problem.goals]
    goal = goals[0] if len(goals) == 1 else "(and " + " ".join(goals) + ")"
    return SymbolicProblem(
        domain=domain,
        name=problem.name,
        source=source,
        text=text,
        objects=MappingProxyType({o.name: o.type.name for o in problem.all_objects}),
        initial_state=feedback.true_atoms(problem),
        goal=goal,
        modifications=modifications,
        _problem=problem,
    )


_DOMAIN_OF = re.compile(r"\(\s*:domain\s+([^\s()]+)", re.IGNORECASE)


def load_problem(
    domain: AnnotatedDomain, path_or_text: str | Path, source: str | None = None
) -> SymbolicProblem:
    """The problem in the file (a Path, or a string without '(') or in the PDDL text, over
    `domain`; bad PDDL raises an InputError located in the problem."""
    text, source = source_text(path_or_text, source, "problem")
    _check_domain_name(text, source, domain.name)
    problem = read_problem(domain.text, text, source)
    return _wrap(domain, problem, source, text)


def _check_domain_name(text: str, source: str, name: str) -> None:
    """A problem names its domain in (:domain NAME); it must be this one."""
    code = "\n".join(line.split(";", 1)[0] for line in text.split("\n"))
    found = _DOMAIN_OF.search(code)
    if found is None or found.group(1).lower() == name:
        return
    line = code.count("\n", 0, found.start(1)) + 1
    column = found.start(1) - (code.rfind("\n", 0, found.start(1)) + 1) + 1
    message = f"the problem is for domain {found.group(1).lower()}, not {name}"
    raise InputError(message, Location(source, line, column))
