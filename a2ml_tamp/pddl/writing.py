"""unified-planning problems written back as PDDL text, the same text in every process.

UP's PDDLWriter keeps the constants it finds in the actions in sets, so their order in
`(:constants ...)` follows Python's string hashing, which changes from process to process; a
planner reading the text then grounds in another order and may return another plan. The writer
here lists them by name. The writer's name mapping takes a planner's names back to the
problem's.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from unified_planning.model import Problem


@dataclass(frozen=True)
class PddlText:
    """A problem as PDDL: the domain and problem texts and the writer that named its items."""

    domain: str
    problem: str
    writer: object  # the PDDLWriter, for its get_item_named

    def original_name(self, name: str) -> str:
        """The problem's name of the item the text calls `name`."""
        return self.writer.get_item_named(name).name  # type: ignore[attr-defined]


def write_pddl(problem: Problem) -> PddlText:
    """`problem` as PDDL domain and problem texts, deterministic across processes."""
    writer = _writer_class()(problem)
    return PddlText(writer.get_domain(), writer.get_problem(), writer)


@functools.cache
def _writer_class() -> type:
    from unified_planning.io import PDDLWriter

    class SortedConstantsWriter(PDDLWriter):
        """PDDLWriter listing the domain's constants by name (UP keeps them in sets)."""

        domain_objects: dict[Any, Any]  # the base class sets it untyped: type -> objects

        def _populate_domain_objects(self, obe) -> None:
            super()._populate_domain_objects(obe)
            self.domain_objects = {
                kind: sorted(objects, key=lambda o: o.name)
                for kind, objects in self.domain_objects.items()
            }

    return SortedConstantsWriter
