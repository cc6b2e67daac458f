"""The segment solvers by name, imported on first use, and the order in which "auto" tries
them for a segment: every automatic solver that supports it, those that prefer it first."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from a2ml_tamp.backends.base import SegmentSolver
from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.motion.solver_names import AUTOMATIC, SOLVERS

if TYPE_CHECKING:
    from a2ml_tamp.language import Segment

FACTORIES: dict[str, str] = {
    "qp": "a2ml_tamp.backends.qp.solver:QpSolver",
    "rrt": "a2ml_tamp.backends.rrt.solver:RrtSolver",
    "gpm": "a2ml_tamp.backends.gpm.solver:GpmSolver",
}
"""name (`motion.solver_names.SOLVERS`) -> "module:factory"; a test keeps the keys equal."""


def solver_names() -> list[str]:
    """Every registered segment solver, sorted."""
    return sorted(SOLVERS)


def get_solver(name: str, **options: Any) -> SegmentSolver:
    """A new solver instance by name ('qp', 'rrt', 'gpm'), with its options."""
    if name not in SOLVERS:
        raise UnknownNameError("segment solver", name, solver_names())
    module_name, factory = FACTORIES[name].split(":")
    module = importlib.import_module(module_name)
    solver: SegmentSolver = getattr(module, factory)(**options)
    return solver


def automatic_order(segment: Segment, solver_of: Callable[[str], SegmentSolver]) -> list[str]:
    """The automatic solvers that support `segment`, those that prefer it first (each group
    in `AUTOMATIC`'s order). `solver_of(name)` gives the instance to ask."""
    supporting = [name for name in AUTOMATIC if solver_of(name).supports(segment)]
    if not supporting:
        raise A2mlError(f"no segment solver of {', '.join(AUTOMATIC)} supports the segment")
    return sorted(supporting, key=lambda name: not solver_of(name).prefers(segment))
