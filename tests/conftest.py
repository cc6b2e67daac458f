"""Shared fixtures: the shipped arms, built once per session."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm, robot_names

ROBOTS = robot_names()


@pytest.fixture(scope="session", params=ROBOTS)
def arm(request):
    """Each shipped arm in turn."""
    return load_arm(request.param)


def random_configurations(arm, count: int, seed: int = 0, margin: float = 0.02) -> np.ndarray:
    """`count` configurations drawn uniformly inside the joint limits (minus a margin)."""
    rng = np.random.default_rng(seed)
    return rng.uniform(arm.lower + margin, arm.upper - margin, size=(count, 7))
