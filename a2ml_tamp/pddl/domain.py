"""An annotated PDDL domain: the text, unified-planning's reading of it, and the GC/PC
annotations of its actions (annotations.py)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, NamedTuple

from a2ml_tamp.errors import UnknownNameError
from a2ml_tamp.pddl.annotations import ActionAnnotation, read_annotations
from a2ml_tamp.pddl.reader import read_domain, source_text

if TYPE_CHECKING:
    from unified_planning.model import Problem


class ActionParameter(NamedTuple):
    """A parameter of a PDDL action: its name (without '?') and its type."""

    name: str
    type: str


@dataclass(frozen=True, eq=False)
class AnnotatedDomain:
    """A PDDL domain read by unified-planning, with the annotations of its actions.

    name: the domain's name (lower case, as PDDL reads); text: the file as written; source:
    where it came from, for errors; annotations: action name -> ActionAnnotation, for the
    annotated actions only (the others are purely symbolic).
    """

    name: str
    text: str
    source: str
    annotations: Mapping[str, ActionAnnotation]
    action_names: tuple[str, ...]
    _problem: Problem = field(repr=False)

    @property
    def up_domain(self) -> Problem:
        """unified-planning's reading of the domain (a Problem without objects); do not modify."""
        return self._problem

    def parameters(self, action: str) -> tuple[ActionParameter, ...]:
        """The parameters of `action`, in order."""
        return tuple(
            ActionParameter(p.name, getattr(p.type, "name", "object"))
            for p in self._action(action).parameters
        )

    def annotation(self, action: str) -> ActionAnnotation | None:
        """The annotation of `action`, or None if it is purely symbolic."""
        self._action(action)
        return self.annotations.get(action.lower())

    @property
    def is_symbolic(self) -> bool:
        """Whether no action carries an annotation (a plain PDDL domain)."""
        return not self.annotations

    def _action(self, action: str):
        name = action.lower()
        if name not in self.action_names:
            raise UnknownNameError("action", action, self.action_names)
        return self._problem.action(name)


def load_domain(path_or_text: str | Path, source: str | None = None) -> AnnotatedDomain:
    """The domain in the file (a Path, or a string without '(') or in the PDDL text; `source`
    names it in errors. Bad PDDL and bad annotations raise InputErrors located in it."""
    text, source = source_text(path_or_text, source, "domain")
    problem = read_domain(text, source)
    annotations = read_annotations(text, source, problem)
    return AnnotatedDomain(
        name=problem.name,
        text=text,
        source=source,
        annotations=MappingProxyType(annotations),
        action_names=tuple(a.name for a in problem.actions),
        _problem=problem,
    )
