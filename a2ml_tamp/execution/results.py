"""What planning one action returns: the record of each segment (its solver, every attempt)
and the action's result (status, decomposition, segments, trajectory, validation)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from a2ml_tamp.backends.base import SegmentResult
from a2ml_tamp.decompose.decomposition import Decomposition
from a2ml_tamp.language import Action, Segment, to_text
from a2ml_tamp.scene import ValidationReport
from a2ml_tamp.status import ActionStatus, FailureCause
from a2ml_tamp.trajectory import JointTrajectory


@dataclass(frozen=True, eq=False)
class SegmentRecord:
    """How one segment was solved: the segment with its T, its notation, the solver that
    produced the trajectory, every attempt (solver, status, its reason in full), and its times
    in the action."""

    index: int
    segment: Segment
    text: str
    backend: str
    result: SegmentResult
    attempts: tuple[tuple[str, str, str], ...]
    t_start: float
    t_end: float


@dataclass(frozen=True, eq=False)
class ActionResult:
    """The outcome of one action: its `status`, for a failure its `cause`, and `blocking`,
    the scene bodies that stopped the motion."""

    status: ActionStatus
    decomposition: Decomposition
    segments: tuple[SegmentRecord, ...]
    trajectory: JointTrajectory
    validation: ValidationReport | None
    message: str = ""
    cause: FailureCause | None = None
    blocking: tuple[str, ...] = ()
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == ActionStatus.SOLVED

    @property
    def q_final(self) -> np.ndarray:
        return self.trajectory.q[-1]

    @property
    def a2ml(self) -> str:
        """The executed action in A²ML notation (segments with every parameter)."""
        if not self.segments:
            return ""
        overlaps = [
            max(0.0, self.segments[i].t_end - self.segments[i + 1].t_start)
            for i in range(len(self.segments) - 1)
        ]
        return to_text(Action(tuple(r.segment for r in self.segments), tuple(overlaps)))
