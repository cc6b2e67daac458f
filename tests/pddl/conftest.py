"""The session's planner worker: the shared default worker, so every PDDL test (and the
module-level `plan`) uses one process and pays its imports once."""

from __future__ import annotations

import pytest

from a2ml_tamp.pddl import default_worker


@pytest.fixture(scope="session")
def worker():
    """The shared planner worker, started before the first test needs it."""
    shared = default_worker()
    shared.start()
    yield shared
    shared.close()
