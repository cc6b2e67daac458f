"""Durations T of segments the user left without one (eq. 9).

A primitive moving its variable by the distance D in T peaks at the speed 2D/T (eq. 9). A
segment without T gets the shortest T at which no primitive's peak exceeds its nominal
peak speed — human-like reaching speeds, well inside every shipped arm's joint velocity
limits — and never less than `MIN_DURATION`. The QP and RRT then slow down further where a
joint's velocity limit needs it.
"""

from __future__ import annotations

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.language import Segment, SegmentReference, SpaceState, StateVariable

PEAK_SPEED = {
    StateVariable.P_W: 0.30,  # m/s at the wrist centre
    StateVariable.O_W: 1.2,  # rad/s
    StateVariable.O_S: 0.9,  # rad/s
    StateVariable.THETA_SW: 1.0,  # rad/s
    StateVariable.THETA_E: 1.2,  # rad/s
}
MIN_DURATION = 0.6  # [s]


def segment_duration(segment: Segment, initial: SpaceState) -> float:
    """The T for `segment` from the state it starts in (eq. 9: peak = 2D/T)."""
    if isinstance(segment.duration, float):
        return segment.duration
    probe = SegmentReference(segment.with_duration(1.0), initial)
    needed = [
        2.0 * reference.distance / PEAK_SPEED[variable]
        for variable, reference in probe.references.items()
    ]
    return float(max(MIN_DURATION, *needed)) if needed else MIN_DURATION


def initial_state(arm: Arm, q: np.ndarray) -> SpaceState:
    """Both spaces' values at q, for references of either space."""
    cpsa, hat = arm.states(q)
    return SpaceState.from_states(cpsa, hat)
