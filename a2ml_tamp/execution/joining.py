"""The segments' trajectories made one: joined end to start, or blended by eq. A.1 over
their overlap (appendix A) where the blend passes the validator."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.execution.results import SegmentRecord
from a2ml_tamp.language import Action, blend
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory


def join(pieces: list[JointTrajectory]) -> JointTrajectory:
    trajectory = pieces[0]
    for piece in pieces[1:]:
        trajectory = trajectory.then(piece)
    return trajectory


def blend_all(
    arm: Arm,
    world: CollisionWorld,
    action: Action,
    pieces: list[JointTrajectory],
    records: list[SegmentRecord],
) -> tuple[JointTrajectory, list[SegmentRecord]]:
    """Eq. A.1 between consecutive segments, each transition validated (else sequential)."""
    trajectory = pieces[0]
    out = [records[0]]
    for i in range(1, len(pieces)):
        end = trajectory.t_end
        requested = action.overlaps[i - 1]
        overlap = (
            requested
            if requested is not None
            else 0.2 * min(pieces[i - 1].duration, pieces[i].duration)
        )
        overlap = min(overlap, pieces[i - 1].duration, pieces[i].duration)
        joined = None
        if overlap > 1e-6:
            shifted = pieces[i].shifted(end - overlap - pieces[i].t_start)
            candidate = distinct_times(blend(trajectory, shifted, end - overlap, end))
            window = candidate.window(
                max(0.0, end - overlap - 0.05), min(candidate.t_end, end + 0.05)
            )
            if validate_trajectory(arm, world, window).ok:
                joined, start = candidate, end - overlap
        if joined is None:
            joined, start = trajectory.then(pieces[i]), end
        trajectory = joined
        record = records[i]
        out.append(replace(record, t_start=start, t_end=start + pieces[i].duration))
    return trajectory, out


def distinct_times(trajectory: JointTrajectory, tolerance: float = 1e-9) -> JointTrajectory:
    """`trajectory` without the samples closer than `tolerance` [s] to the one before: eq.
    A.1's blend keeps the second trajectory's samples after t_e¹, and a sample the shift
    put a rounding error (≈ 4e-16 s) after t_e¹ would be a duplicate of it — one that a
    later shift of the whole trajectory (by a few seconds) rounds onto the same time."""
    t = trajectory.t
    if len(t) < 2:
        return trajectory
    keep = np.ones(len(t), dtype=bool)
    last = t[0]
    for i in range(1, len(t)):
        if t[i] - last <= tolerance:
            keep[i] = False
        else:
            last = t[i]
    if keep.all():
        return trajectory
    return JointTrajectory(t[keep], trajectory.q[keep], trajectory.qd[keep])
