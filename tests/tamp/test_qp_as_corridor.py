"""A reached QP segment whose variables progress unevenly is rebuilt as the A²ML path
through its own path (a2ml_tamp.execution.qp_as_corridor): one bell per variable in each
movement, the same ends, validated; and left alone where it has one bell already, is not
reached, or the rebuilt path is refused."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.rrt import solver as rrt_solver
from a2ml_tamp.backends.rrt.solver import RrtSolver
from a2ml_tamp.execution import qp_as_corridor as rebuild
from a2ml_tamp.execution.soft_paths import bell_timed
from a2ml_tamp.language import Segment, StateVariable, parse
from a2ml_tamp.motion.state_values import state_values
from a2ml_tamp.scene import CollisionWorld, Scene, validate_trajectory


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def _vector(values: np.ndarray) -> str:
    return "[" + ", ".join(f"{x:.12f}" for x in values) + "]"


def _goal_segment(arm, q_end: np.ndarray) -> Segment:
    """A CPSA goal segment to the values at q_end (P_w, O_w, θ_sw)."""
    values = state_values(arm, q_end)
    frame = np.asarray(values[StateVariable.O_W])
    position = np.asarray(values[StateVariable.P_W])
    swivel = float(values[StateVariable.THETA_SW])  # type: ignore[arg-type]
    return parse(
        f"Pw Ow theta_sw^g(Pw={_vector(position)}, Ow=(f={_vector(frame[:, 0])}, "
        f"p={_vector(frame[:, 1])}), theta_sw={swivel:.12f}, T=2)"
    )


def _swinging_result(arm) -> tuple[SegmentResult, Segment]:
    """A QP-like REACHED result whose hand and elbow swing far out and back on the way to
    the goal, timed in one bell along the joints' arc length: the wrist and the swivel
    angle each speed up, slow down and speed up again (several peaks)."""
    q0 = np.array(arm.home)
    q1 = q0 + np.array([-0.5, -0.3, 0.2, -0.4, 0.2, 0.1, -0.2])
    bump = np.array([0.0, 0.0, 0.8, 0.0, 0.9, 0.0, 0.8])
    u = np.linspace(0.0, 1.0, 200)[:, None]
    q = q0 + u * (q1 - q0) + np.sin(np.pi * u) * bump
    trajectory = bell_timed(arm, q, at_least=3.0, dt=0.01)
    result = SegmentResult(
        status=SegmentStatus.REACHED,
        backend="qp",
        trajectory=trajectory,
        message="reached",
        residuals={"Pw": 0.0},
        stats={},
    )
    return result, _goal_segment(arm, q1)


def test_a_swinging_qp_motion_becomes_one_bell_per_variable_with_the_same_ends(arm):
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging_result(arm)
    before = rebuild.peaks(arm, result.trajectory, segment)
    assert before["Pw"] > 1 and before["theta_sw"] > 1, before
    rebuilt = rebuild.qp_as_corridor(arm, world, result, segment, RrtSolver(), 20.0)
    assert rebuilt is not result and "rebuilt as the A²ML path" in rebuilt.message
    path = rebuilt.trajectory
    np.testing.assert_array_equal(path.q[[0, -1]], result.trajectory.q[[0, -1]])
    assert np.abs(path.qd[[0, -1]]).max() == 0.0  # rest to rest
    report = validate_trajectory(arm, world, path)
    assert report.ok and report.max_acceleration_ratio <= 1.0, report
    after = rebuild.peaks(arm, path, segment)
    assert all(n <= 1 for n in after.values()), after
    assert rebuilt.stats["a2ml_path"]["peaks_before"] == before
    assert rebuilt.stats["a2ml_path"]["peaks"] == after
    assert rebuilt.backend == "qp" and rebuilt.status is SegmentStatus.REACHED
    assert path.duration <= rrt_solver.CORRIDOR_SLOWDOWN * result.trajectory.duration


def test_a_motion_not_reached_or_without_the_rrt_is_left_as_it_is(arm):
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging_result(arm)
    followed = replace(result, status=SegmentStatus.FOLLOWED)
    assert rebuild.qp_as_corridor(arm, world, followed, segment, RrtSolver(), 20.0) is followed
    by_rrt = replace(result, backend="rrt")
    assert rebuild.qp_as_corridor(arm, world, by_rrt, segment, RrtSolver(), 20.0) is by_rrt
    from a2ml_tamp.backends.registry import get_solver

    qp = get_solver("qp")
    assert rebuild.qp_as_corridor(arm, world, result, segment, qp, 20.0) is result


def test_one_bell_already_is_left_as_it_is(arm):
    """A goal segment along the A²ML path itself (the rebuilt one) is not rebuilt again."""
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging_result(arm)
    once = rebuild.qp_as_corridor(arm, world, result, segment, RrtSolver(), 20.0)
    assert once is not result
    again = replace(once, stats={})
    assert rebuild.qp_as_corridor(arm, world, again, segment, RrtSolver(), 20.0) is again


def test_a_rebuilt_path_slower_than_allowed_is_refused(arm, monkeypatch):
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging_result(arm)
    monkeypatch.setattr(rrt_solver, "CORRIDOR_SLOWDOWN", 0.1)  # any rebuilt path is too slow
    kept = rebuild.qp_as_corridor(arm, world, result, segment, RrtSolver(), 20.0)
    assert kept.trajectory is result.trajectory and kept.message == result.message
    assert "against the other solver's" in kept.stats["a2ml_path"]["refused"]


def test_a_rebuilt_path_whose_joints_travel_too_far_is_refused(arm, monkeypatch):
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging_result(arm)
    monkeypatch.setattr(rrt_solver, "VIA_DETOUR", 0.1)  # any rebuilt path travels too far
    kept = rebuild.qp_as_corridor(arm, world, result, segment, RrtSolver(), 20.0)
    assert kept.trajectory is result.trajectory
    assert "by the other solver" in kept.stats["a2ml_path"]["refused"]


@pytest.mark.slow
def test_centauro_raising_its_hand_is_rebuilt_with_one_bell_each():
    """wave_and_point/one_visitor on Centauro: raise-hand's QP motion (the wrist speeds up
    twice) is rebuilt with one bell per variable, the plan still verifies, and the result
    JSON carries the rebuild."""
    from a2ml_tamp.facade import solve

    result = solve("wave_and_point", "wave_and_point/one_visitor", robot="centauro_right_arm")
    assert result.status == "solved", result.message
    rebuilt = [
        record.result
        for step in result.steps
        if step.result is not None
        for record in step.result.segments
        if "peaks" in record.result.stats.get("a2ml_path", {})
    ]
    assert rebuilt, "no QP segment was rebuilt: revisit this test"
    for segment in rebuilt:
        tried = segment.stats["a2ml_path"]
        before, after = tried["peaks_before"], tried["peaks"]
        assert rebuild.excess_peaks(before) > 0 == rebuild.excess_peaks(after)
        assert "rebuilt as the A²ML path" in segment.message
    assert result.verification["ok"] is True
    from a2ml_tamp.outputs.result import result_to_json, validate

    data = result_to_json(result)
    validate(data)
    exported = [
        segment["a2ml_path"]
        for action in data["plan"]
        for segment in action["segments"]
        if segment["a2ml_path"] is not None and "peaks" in segment["a2ml_path"]
    ]
    assert len(exported) == len(rebuilt)
    assert all(e["peaks_before"] and e["peaks"] for e in exported)
