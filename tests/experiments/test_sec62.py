"""Sec. 6.2 (figs. 7–8) on Centauro: the QP stalls at the forward bar where the RRT, keeping
the wrist on its line at every state, reaches the goal; with the bar turned across the line
the RRT reports failure in its budget and the QP returns its closest configuration
(experiments/sec62.py; the set-up and its reasons are in its docstring)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.rrt.space import ConstrainedSpace
from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.scene import validate_trajectory
from experiments import sec62

pytestmark = pytest.mark.slow  # every test here takes seconds (a full solve or a server)


@pytest.fixture(scope="module")
def outcome() -> sec62.Sec62Result:
    return sec62.run(seed=0)


def test_the_decomposition_puts_the_goal_on_the_line(outcome):
    d = outcome.decomposition
    assert d.type is ActionType.IV and d.feasible and not d.approached_only
    opt2 = d.optimisations[0]
    # the goal was built 0.30 m up the line: Opt2 (eq. 6) recovers S2 and G3 exactly
    assert opt2.size == pytest.approx(sec62.SIZE, abs=1e-4)
    assert all(v < 1e-3 for v in opt2.residuals.values())
    for world in outcome.worlds.values():
        assert world.clearance(outcome.q_start) > 0.05
        assert world.clearance(outcome.q_goal) > 0.05


def test_forward_bar_qp_stalls_short_of_the_goal(outcome):
    run = outcome.runs["qp forward"]
    assert run.result.status is SegmentStatus.STALLED
    assert "bar" in run.result.message  # it stopped against the bar (a damper row)
    # the elbow could not swing up past the bar: θ_sw ends far below the goal's 100°
    assert run.theta_sw[-1] < math.radians(70.0)
    assert run.result.residuals["theta_sw"] > math.radians(20.0)
    world = outcome.worlds["forward"]
    assert validate_trajectory(outcome.arm, world, run.result.trajectory).ok


def test_forward_bar_rrt_reaches_with_the_wrist_on_its_line(outcome):
    run = outcome.runs["rrt forward"]
    assert run.result.status is SegmentStatus.REACHED, run.result.message
    assert run.result.stats["mode"] == "constrained CPSA space"
    world = outcome.worlds["forward"]
    assert validate_trajectory(outcome.arm, world, run.result.trajectory).ok
    # the path constraint holds by construction at every sample (IK of the sampled state)
    assert np.max(run.off_line) < 1e-6
    assert run.along[-1] == pytest.approx(sec62.SIZE, abs=1e-6)
    assert np.max(run.along) > sec62.SIZE + 0.05  # stretched beyond the goal, then back
    # the segment's goal is Opt2's (S2, G3), within 1e-4 of the built goal configuration
    np.testing.assert_allclose(run.result.q_final, outcome.q_goal, atol=1e-3)
    assert all(v < 1e-6 for v in run.result.residuals.values())


def test_lateral_bar_rrt_fails_within_budget_and_no_exact_solution_exists(outcome):
    run = outcome.runs["rrt lateral"]
    assert run.result.status in (SegmentStatus.NOT_FOUND, SegmentStatus.TIMEOUT)
    assert run.seconds < sec62.RRT_FAILURE_BUDGET + 0.5
    assert run.result.stats["states_checked"] > 0 and run.result.stats["invalid_states"] > 0
    # why: with the wrist at the bar's axis (σ = 0.5 on the line) every configuration the
    # constrained space can map to collides, whatever θ_sw and the wrist joints are
    space = ConstrainedSpace(outcome.arm, outcome.segment, outcome.q_start)
    world = outcome.worlds["lateral"]
    rng = np.random.default_rng(0)
    free = 0
    for _ in range(300):
        x = np.concatenate(
            [
                [0.5],
                rng.uniform(outcome.arm.lower[4:7], outcome.arm.upper[4:7]),
                [rng.uniform(-math.pi, math.pi)],
            ]
        )
        q = space.configuration(x)
        free += q is not None and not world.in_collision(q)
    assert free == 0


def test_lateral_bar_qp_returns_its_closest_configuration(outcome):
    run = outcome.runs["qp lateral"]
    assert run.result.status is SegmentStatus.STALLED
    world = outcome.worlds["lateral"]
    assert validate_trajectory(outcome.arm, world, run.result.trajectory).ok
    # it followed the line (within the weights' give) and stopped between start and goal,
    # before the bar across the line's middle
    assert 0.05 < run.along[-1] < 0.5 * sec62.SIZE
    assert np.max(run.off_line) < 0.03
    assert run.result.residuals["Pw"] == pytest.approx(sec62.SIZE - run.along[-1], abs=0.03)
