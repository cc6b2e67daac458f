"""The one protocol every segment solver implements, its result, and the registry.

A solver turns one complete movement segment (every parameter numeric) into a joint
trajectory from a start configuration. Expected failures are results: a solver that
cannot finish a segment returns a `SegmentResult` whose status says why (stalled
against an obstacle or a limit, no valid goal, search exhausted, budget spent), with the
closest configuration it reached. Misuse (an incomplete segment, an unknown solver)
raises.

The solvers are found by name in `backends.registry`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from a2ml_tamp.trajectory import JointTrajectory

if TYPE_CHECKING:
    from a2ml_tamp.arm import Arm
    from a2ml_tamp.language import Segment


class SegmentStatus(str, Enum):
    """How a segment solve ended."""

    REACHED = "reached"  # the segment's goal / path end was reached within tolerance
    STALLED = "stalled"  # stopped short (an obstacle, a limit, a local minimum)
    NO_VALID_GOAL = "no_valid_goal"  # no goal configuration is valid (IK, limits, collision)
    NOT_FOUND = "not_found"  # the search ended without a path
    TIMEOUT = "timeout"  # the time budget ran out
    UNSAFE = "unsafe"  # a trajectory was produced but breaks limits or collides
    THRASHING = "thrashing"  # within every limit, but the joints or wrist travel absurdly far
    FOLLOWED = "followed"  # a soft path followed as far as it goes (types V, VII, sec. 5.2):
    # its goals are left above tolerance for the next segment to reach


@dataclass(frozen=True, eq=False)
class SegmentResult:
    """A solver's answer for one segment.

    `trajectory` starts at the start configuration and ends at `q_final` (the goal, or
    the closest configuration reached). `residuals` maps each state variable's ascii name
    to its final error [m or rad]; `stats` holds solver-specific counters.
    """

    status: SegmentStatus
    backend: str
    trajectory: JointTrajectory
    message: str = ""
    residuals: Mapping[str, float] = field(default_factory=dict)
    stats: Mapping[str, Any] = field(default_factory=dict)

    @property
    def q_final(self) -> np.ndarray:
        return self.trajectory.q[-1]

    @property
    def reached(self) -> bool:
        return self.status is SegmentStatus.REACHED

    @property
    def done(self) -> bool:
        """Whether the action may go on from here: reached, or a soft path followed."""
        return self.status in (SegmentStatus.REACHED, SegmentStatus.FOLLOWED)


@runtime_checkable
class SegmentSolver(Protocol):
    """Solves one complete segment. `world` is an `a2ml_tamp.scene.CollisionWorld`."""

    name: str

    def supports(self, segment: Segment) -> bool:
        """Whether this solver can solve `segment` at all (e.g. the GPM baseline needs
        a CPSA segment)."""

    def prefers(self, segment: Segment) -> bool:
        """Whether this solver is a first choice for `segment` (sec. 5.3: the QP for one
        with a path constraint, the RRT for a free motion to a goal); "auto" tries the
        solvers that prefer a segment before the others that support it."""

    def solve(
        self,
        arm: Arm,
        world: Any,
        segment: Segment,
        q_start: np.ndarray,
        *,
        time_budget: float,
        seed: int = 0,
    ) -> SegmentResult:
        """The segment's joint trajectory from `q_start`, within `time_budget` seconds."""


@runtime_checkable
class CorridorRebuilder(Protocol):
    """A solver that can make a segment's motion again as the A²ML path through another
    solver's motion (the RRT's `through_path`: the wrist follows it, the other goal
    variables move straight in step with the wrist, via states where need be)."""

    def through_path(
        self,
        arm: Arm,
        world: Any,
        segment: Segment,
        reference: JointTrajectory,
        time_budget: float,
    ) -> tuple[JointTrajectory | None, dict[str, Any]]:
        """The A²ML path through `reference`, from its start to its end, validated and not
        much slower or longer than it; or None; and how it was made or why it was refused."""
        ...
