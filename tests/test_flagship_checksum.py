"""The flagship's motion, pinned: push_box/paper_task solved as the README runs it (COMAN,
pyperplan, seed 0, the default segment solvers) must give the same motion as when the
constant below was made, so that moving code between modules provably changes nothing.

What is pinned is everything that does not depend on the wall clock: the plan, each
action's type, which solver produced each segment, every sample (t, q, q̇) of every QP
segment, and the start and end configuration of every RRT segment. The interior of an RRT
segment is left out: the OMPL simplifier and the constrained space's shortcut run for a
time allowance (proportional to how long the search took), so on a loaded machine the
same seeded search is shortened differently (seen here: 1819 to 2462 samples in all, with
identical QP segments). Values are rounded to 1e-9 before hashing, -0.0 made 0.0, so that
last-bit float noise between machines cannot flip it.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from a2ml_tamp.facade import solve

pytestmark = pytest.mark.slow  # a full solve: 6-12 s here

FLAGSHIP_SHA256 = "5bc7215ffe770a933002ed7947b1eedc5e67d0465b1bb4ba7d033f61231e0ad5"
WALL_CLOCK_SOLVERS = frozenset({"rrt"})  # their interior samples depend on the time taken


def _update(digest: hashlib._Hash, array: np.ndarray) -> None:
    rounded = np.round(np.asarray(array, dtype=float), 9) + 0.0  # + 0.0: -0.0 becomes 0.0
    digest.update(np.ascontiguousarray(rounded).tobytes())


def flagship_digest(result) -> str:
    """SHA-256 over the plan, the types, the solver of each segment, the QP segments'
    samples and the RRT segments' end configurations."""
    digest = hashlib.sha256()
    for step in result.steps:
        digest.update(f"{step.action}|{step.result.decomposition.type.value}|".encode())
        for record in step.result.segments:
            digest.update(f"{record.backend}|".encode())
            trajectory = record.result.trajectory
            if record.backend in WALL_CLOCK_SOLVERS:
                _update(digest, trajectory.q[[0, -1]])
            else:
                for array in (trajectory.t, trajectory.q, trajectory.qd):
                    _update(digest, array)
    return digest.hexdigest()


def test_the_flagship_motion_matches_its_checksum() -> None:
    result = solve("push_box", "push_box/paper_task", planner="pyperplan", seed=0)
    assert result.status == "solved", result.message
    assert flagship_digest(result) == FLAGSHIP_SHA256
