"""Which segment solvers an action's segments get, in which order: the names asked for (one
for the whole action or one per segment), "auto" resolved per segment by the registry
(`automatic_order`: the supporting solvers, those that prefer the segment first), and the
instances, made once per decomposition for each solver and set of soft holds."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from a2ml_tamp.backends.base import SegmentSolver
from a2ml_tamp.backends.registry import automatic_order, get_solver
from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.execution.soft_holds import soft_hold_settings
from a2ml_tamp.language import Segment
from a2ml_tamp.motion.solver_names import AUTO, BACKENDS


def backend_names(backend: str | Sequence[str], count: int) -> list[str]:
    """One name of `BACKENDS` per segment: `backend` for all `count`, or its own list."""
    names = [backend] * count if isinstance(backend, str) else list(backend)
    if len(names) != count:
        raise A2mlError(f"{count} segments need {count} backends, got {len(names)}")
    for name in names:
        if name not in BACKENDS:
            raise UnknownNameError("backend", name, BACKENDS)
    return names


class SolverCache:
    """The solvers of one decomposition: one instance per (name, soft holds), made with the
    caller's `options` per solver name (and the QP's soft-hold weights)."""

    def __init__(self, options: dict[str, dict[str, Any]]) -> None:
        self._options = options
        self._solvers: dict[tuple[str, frozenset[Any]], SegmentSolver] = {}

    def get(self, name: str, soft: frozenset[Any]) -> SegmentSolver:
        key = (name, soft)
        if key not in self._solvers:
            settings = soft_hold_settings(name, self._options.get(name, {}), soft)
            self._solvers[key] = get_solver(name, **settings)
        return self._solvers[key]

    def order(self, choice: str, segment: Segment, soft: frozenset[Any]) -> list[str]:
        """The solvers to try on `segment` in turn: the one asked for, or for "auto" the
        registry's order (the next is tried when one does not finish the segment)."""
        if choice != AUTO:
            return [choice]
        return automatic_order(segment, lambda name: self.get(name, soft))
