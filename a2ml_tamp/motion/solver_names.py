"""The names of the segment solvers: the one list that the execution's choice, the PDDL
reader's `@backend`, the command line, the HTTP schema and the plan result JSON all read
(`backends.registry` maps each name to its solver)."""

from __future__ import annotations

from typing import Final, Literal, get_args

Backend = Literal["auto", "qp", "rrt"]
"""What a user may ask for, for an action or one of its segments."""
BACKENDS: Final[tuple[str, ...]] = get_args(Backend)
AUTO: Final = "auto"
"""Each segment's solvers in turn, the one that prefers the segment first (`automatic_order`
of `backends.registry`)."""
AUTOMATIC: Final[tuple[str, ...]] = tuple(name for name in BACKENDS if name != AUTO)
"""The solvers "auto" chooses among: the QP of eq. 7 and the RRT."""
BASELINES: Final[tuple[str, ...]] = ("gpm",)
"""Solvers kept for comparison (the GPM of eqs. 15-16), never chosen by the pipeline."""
SOLVERS: Final[tuple[str, ...]] = (*AUTOMATIC, *BASELINES)
"""Every registered segment solver."""
