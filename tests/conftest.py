"""Shared fixtures: the shipped arms, built once per session; the tests that start the HTTP
service are marked slow."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm, robot_names

# The arms written for the planner (capsules, exact angles): the generic tests run on each.
# The real robots of the robots extra (example-robot-data's URDFs and meshes, as a user has
# them) have their own tests: tests/arm/test_real_robots.py and its neighbours.
ROBOTS = [
    n for n in robot_names() if n in ("centauro_right_arm", "coman_right_arm", "human_right_arm")
]
REAL_ROBOTS = ["human_model_right_arm", "romeo_right_arm", "simple_humanoid_right_arm"]
SERVICE_FIXTURES = {"service", "bounded_service", "client"}  # tests/api/conftest.py


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """A test against the running service (server processes, their planning workers) takes
    seconds of CPU: it is `slow`, and `pytest -m "not slow"` leaves it out."""
    for item in items:
        if SERVICE_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session", params=ROBOTS)
def arm(request):
    """Each shipped arm in turn."""
    return load_arm(request.param)


def random_configurations(arm, count: int, seed: int = 0, margin: float = 0.02) -> np.ndarray:
    """`count` configurations drawn uniformly inside the joint limits (minus a margin)."""
    rng = np.random.default_rng(seed)
    return rng.uniform(arm.lower + margin, arm.upper - margin, size=(count, 7))
