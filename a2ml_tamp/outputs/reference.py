"""The reference motion of a solved segment, as plan-result data: what each primitive was
asked to do (eq. 9), so that plots can draw the ideal next to what the arm did.

For every basic primitive of the segment: its variable, kind (goal / path), the distance D
it moves [m or rad] in its duration T [s], and its peak speed 2D/T at T/2 (eq. 9's cosine
profile s'(t) = (D/T)(1 − cos 2πt/T)); for P_w also the reference line's start and end
(relative to the shoulder centre S, base frame, [m]): the "shortest-distance" default
reference of sec. 5.3.1 (a straight line to a goal, along d for a linear path). The
reference starts where the segment's solver started, at the segment's `t_start`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import Kind, Segment, SegmentReference, SpaceState, StateVariable


def bell_speed(t: np.ndarray, distance: float, duration: float) -> np.ndarray:
    """Eq. 9: s'(t) = (D/T)(1 − cos 2πt/T) on [0, T], zero outside [m/s or rad/s]."""
    t = np.asarray(t, dtype=float)
    inside = (t >= 0.0) & (t <= duration)
    return np.where(inside, (distance / duration) * (1.0 - np.cos(2.0 * np.pi * t / duration)), 0.0)


def segment_reference_data(arm: Arm, segment: Segment, q_start: np.ndarray) -> dict[str, Any]:
    """The reference of a complete `segment` started at `q_start` (module docstring)."""
    cpsa, hat = arm.states(q_start)
    try:
        reference = SegmentReference(segment, SpaceState.from_states(cpsa, hat))
    except A2mlError as exc:  # an incomplete segment (a failed decomposition): no reference
        return {"space": segment.space.value, "primitives": [], "note": str(exc)}
    primitives = []
    for basic in segment.basics:
        part = reference.references[basic.variable]
        entry: dict[str, Any] = {
            "variable": basic.variable.symbol,
            "kind": "goal" if basic.kind is Kind.GOAL else "path",
            "distance": float(part.distance),
            "duration": float(part.duration),
            "peak_speed": float(part.peak_speed),
        }
        if basic.variable is StateVariable.P_W:
            entry["start"] = np.asarray(part.value(0.0), dtype=float).tolist()
            entry["end"] = np.asarray(part.value(part.duration), dtype=float).tolist()
        primitives.append(entry)
    return {"space": segment.space.value, "duration": reference.duration, "primitives": primitives}
