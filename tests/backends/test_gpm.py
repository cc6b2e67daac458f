"""The GPM baseline (eqs. 15–16) on every shipped arm: it tracks a free wrist line, runs
through a joint limit when the line demands it (reported UNSAFE with the joint and by how
much), and tracks explicit wrist paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.gpm.path import WristPath
from a2ml_tamp.backends.gpm.solver import GpmSolver
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.language import parse, progress
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from tests.backends.test_qp import LINE, _elbow_limit_segment


def _between_home_and_median(arm):
    """Halfway from home to the median joint angles Q̄ of eq. 16: near enough to Q̄ that the
    null-space term k (I − J⁺J) ∇H does not start with a jump beyond the velocity limits
    (from home it does on two of the arms: k = 10 acts at once on the whole distance)."""
    return np.array(arm.home) + 0.5 * (0.5 * (arm.lower + arm.upper) - np.array(arm.home))


def test_the_gpm_tracks_a_free_line(arm):
    q0 = _between_home_and_median(arm)
    world = CollisionWorld(arm)
    result = GpmSolver().solve(arm, world, parse(LINE), q0, time_budget=30)
    # the GPM limits nothing: from rest, its null-space term acts at once and may exceed the
    # joint acceleration limits at the start (on Centauro it does); nothing else breaks
    report = validate_trajectory(arm, world, result.trajectory)
    assert {v.kind for v in report.violations} <= {"acceleration_limit"}, report
    expected = SegmentStatus.REACHED if report.ok else SegmentStatus.UNSAFE
    assert result.status is expected, result.message
    assert result.backend == "gpm"
    start = arm.cpsa(q0)
    for q in result.trajectory.q:
        offset = arm.cpsa(q).P_w - start.P_w
        assert np.linalg.norm(offset[0:2]) < 1e-3 and -1e-3 < offset[2] < 0.1 + 1e-3
    assert result.residuals["Pw"] < 1e-3 and result.residuals["Ow"] < 1e-2


def test_a_joint_limit_in_the_way_is_crossed_and_reported(arm):
    """The wrist line of test_qp's limit test: 3 cm closer to the shoulder than the elbow's
    flexion limit allows. The GPM follows the line, so the elbow goes beyond its limit by
    exactly what the law of cosines says (the QP stops at the limit instead)."""
    q0 = _between_home_and_median(arm)
    segment, excess = _elbow_limit_segment(arm, q0, beyond=0.03)
    result = GpmSolver().solve(arm, CollisionWorld(arm), segment, q0, time_budget=30)
    assert result.status is SegmentStatus.UNSAFE
    elbow = arm.joint_names[3]
    assert result.stats["limit_excess"][elbow] == pytest.approx(excess, abs=2e-3)
    assert f"{elbow} by " in result.message and "beyond the joint limits" in result.message
    assert result.stats["first_violation"]["kind"] in (
        "position_limit",
        "velocity_limit",
        "acceleration_limit",
        "collision",
    )
    assert result.residuals["Pw"] < 1e-3  # the wrist itself got there


def test_an_explicit_wrist_path_is_tracked(arm):
    """A semi-elliptic detour (fig. 12's kind): 10 cm up with a 4 cm sideways bulge, O_w held,
    given as a function and as samples; both give the same motion."""
    q0 = _between_home_and_median(arm)
    start = arm.cpsa(q0)

    def wrist(t):
        s = float(progress(t, 2.0)[0])
        bulge = 0.04 * math.sin(math.pi * s)
        return start.P_w + np.array([0.0, bulge, 0.1 * s]), start.O_w

    path = WristPath.from_function(wrist, 2.0, dt=0.05)
    world = CollisionWorld(arm)
    result = GpmSolver().track(arm, world, path, q0, time_budget=30)
    report = validate_trajectory(arm, world, result.trajectory)  # see the free line's test
    assert {v.kind for v in report.violations} <= {"acceleration_limit"}, report
    expected = SegmentStatus.REACHED if report.ok else SegmentStatus.UNSAFE
    assert result.status is expected, result.message
    assert set(result.residuals) == {"Pw", "Ow"}
    for t, q in zip(result.trajectory.t, result.trajectory.q, strict=True):
        if t <= 2.0:
            assert np.linalg.norm(arm.cpsa(q).P_w - wrist(t)[0]) < 1e-3
    sampled = WristPath.from_samples(path.t, path.P_w, path.O_w)
    again = GpmSolver().track(arm, world, sampled, q0, time_budget=30)
    np.testing.assert_allclose(again.trajectory.q, result.trajectory.q, atol=1e-12)


def test_wrist_path_samples_and_velocities():
    turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    path = WristPath.from_samples([0.0, 1.0], [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0]], [np.eye(3), turn])
    positions, rotations, linear, angular = path.sample(np.linspace(0.0, 1.0, 11))
    np.testing.assert_allclose(positions[5], [0.05, 0.0, 0.0])
    np.testing.assert_allclose(linear, np.tile([0.1, 0.0, 0.0], (11, 1)), atol=1e-12)
    np.testing.assert_allclose(angular, np.tile([0.0, 0.0, math.pi / 2], (11, 1)), atol=1e-9)
    half = rotations[5]
    np.testing.assert_allclose(half @ half, turn, atol=1e-12)  # slerp: half the turn
    with pytest.raises(A2mlError):
        WristPath.from_samples([0.0, 0.0], np.zeros((2, 3)), [np.eye(3)] * 2)
    with pytest.raises(A2mlError):
        WristPath.from_samples([0.0, 1.0], np.zeros((2, 3)), [np.eye(3), 2 * np.eye(3)])
    with pytest.raises(A2mlError):
        WristPath.from_samples([0.0], np.zeros((1, 3)), [np.eye(3)])


def test_only_complete_cpsa_segments(arm):
    solver = get_solver("gpm", k=10.0)
    assert isinstance(solver, GpmSolver) and solver.k == 10.0
    hat = parse("Os^p(rotation, axis=r, S=0.3, T=2) +Pa Os^-p(void, T=2)")
    assert solver.supports(parse(LINE)) and not solver.supports(hat)
    with pytest.raises(A2mlError):
        solver.solve(arm, None, hat, arm.home, time_budget=1.0)
    with pytest.raises(A2mlError):
        GpmSolver(dt=0.0)
