"""Ground atoms and ground actions: the symbolic values the planner layer hands around.

Names are PDDL names as unified-planning reads them (lower case). `str()` of either is its PDDL
text, `(on box-a table)`, `(push box-a)`; `parse` reads that text back.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from a2ml_tamp.errors import InputError, Location

_NAME = r"[^\s()?;]+"
_GROUND = re.compile(rf"\(\s*({_NAME})((?:\s+{_NAME})*)\s*\)")


def _ground(text: str, what: str) -> tuple[str, tuple[str, ...]]:
    match = _GROUND.fullmatch(text.strip())
    if match is None:
        raise InputError(
            f"{text.strip()!r} is not a ground {what} such as '(on box-a table)'",
            Location("<text>"),
        )
    return match.group(1).lower(), tuple(a.lower() for a in match.group(2).split())


@dataclass(frozen=True, order=True)
class Atom:
    """A ground atom: a predicate applied to object names, e.g. (obstructs box-b box-a)."""

    predicate: str
    args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "args", tuple(self.args))

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"

    @classmethod
    def parse(cls, text: str) -> Atom:
        """The atom written `(predicate object ...)`."""
        return cls(*_ground(text, "atom"))


@dataclass(frozen=True)
class GroundAction:
    """An action of a plan: its name and its arguments, object names of the problem."""

    name: str
    args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "args", tuple(self.args))

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"

    @classmethod
    def parse(cls, text: str) -> GroundAction:
        """The action written `(name object ...)`."""
        return cls(*_ground(text, "action"))


State = frozenset[Atom]
"""A symbolic state: the ground atoms that are true (closed world)."""


def as_atoms(facts: Iterable[Atom | str]) -> tuple[Atom, ...]:
    """`facts` as Atoms; strings are read as `(predicate object ...)`."""
    return tuple(f if isinstance(f, Atom) else Atom.parse(f) for f in facts)


def pddl_text(atoms: Iterable[Atom]) -> str:
    """The atoms as PDDL text, one after the other: `(a x) (b y)`."""
    return " ".join(str(a) for a in atoms)
