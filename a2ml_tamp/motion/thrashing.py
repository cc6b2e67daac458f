"""The bound past which a segment's joints travel absurdly far for where they go: the
thrashing rule the execution layer judges every reached segment by, and the sampling
backend keeps its via paths within."""

from __future__ import annotations

THRASHING_FACTOR = 5.0
"""A segment whose joint path ∫|q̇|dt is longer than THRASHING_FACTOR × its straight joint
distance |q_end − q_start| + THRASHING_SLACK is thrashing: not reached, whatever its end."""
THRASHING_SLACK = 1.0  # [rad]


def joint_travel_bound(straight: float) -> float:
    """[rad] the longest joint path that is not thrashing for a straight joint distance
    `straight` [rad]."""
    return THRASHING_FACTOR * straight + THRASHING_SLACK
