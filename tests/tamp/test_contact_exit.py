"""A reached QP motion that a collision damper deflected is made again as two QP movements
rest to rest through where the damper let go (a2ml_tamp.execution.contact_exit): one bell
per goal variable in each, validated, at most twice as slow; and left alone where no damper held it,
it is not reached, it is no QP's or its segment has a path constraint."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.backends.qp.solver import QpSolver
from a2ml_tamp.backends.rrt.solver import RrtSolver
from a2ml_tamp.execution import contact_exit as via
from a2ml_tamp.execution.qp_as_corridor import excess_peaks, peaks
from a2ml_tamp.execution.soft_paths import bell_timed
from a2ml_tamp.language import Segment, StateVariable, parse
from a2ml_tamp.motion.state_values import state_values
from a2ml_tamp.scene import CollisionWorld, Scene


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def _vector(values: np.ndarray) -> str:
    return "[" + ", ".join(f"{x:.12f}" for x in values) + "]"


def _swinging(arm) -> tuple[SegmentResult, Segment]:
    """A QP-like REACHED result swinging out and back (several peaks) and its goal segment."""
    q0 = np.array(arm.home)
    q1 = q0 + np.array([-0.5, -0.3, 0.2, -0.4, 0.2, 0.1, -0.2])
    bump = np.array([0.0, 0.0, 0.8, 0.0, 0.9, 0.0, 0.8])
    u = np.linspace(0.0, 1.0, 200)[:, None]
    q = q0 + u * (q1 - q0) + np.sin(np.pi * u) * bump
    values = state_values(arm, q1)
    frame = np.asarray(values[StateVariable.O_W])
    segment = Segment(
        parse(
            f"Pw Ow theta_sw^g(Pw={_vector(np.asarray(values[StateVariable.P_W]))}, "
            f"Ow=(f={_vector(frame[:, 0])}, p={_vector(frame[:, 1])}), "
            f"theta_sw={float(values[StateVariable.THETA_SW]):.12f}, T=2)"  # type: ignore[arg-type]
        )
    )
    result = SegmentResult(
        status=SegmentStatus.REACHED,
        backend="qp",
        trajectory=bell_timed(arm, q, at_least=3.0, dt=0.01),
        message="reached",
    )
    return result, segment


def test_no_damper_held_the_motion_then_it_is_left_as_it_is(arm):
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging(arm)
    assert excess_peaks(peaks(arm, result.trajectory, segment)) > 0
    assert via.contact_exit(np.asarray(result.trajectory.q), world, 0.005) is None
    assert via.through_contact_exit(arm, world, result, segment, QpSolver(), 20.0) is result


def test_a_motion_not_reached_not_the_qps_or_without_the_qp_is_left_as_it_is(arm):
    world = CollisionWorld(arm, Scene())
    result, segment = _swinging(arm)
    stalled = replace(result, status=SegmentStatus.STALLED)
    assert via.through_contact_exit(arm, world, stalled, segment, QpSolver(), 20.0) is stalled
    by_rrt = replace(result, backend="rrt")
    assert via.through_contact_exit(arm, world, by_rrt, segment, QpSolver(), 20.0) is by_rrt
    assert via.through_contact_exit(arm, world, result, segment, RrtSolver(), 20.0) is result
    held = parse(
        "Pw Ow^g(Pw=[0.1, -0.2, -0.3], Ow=(f=[0, 0, -1], p=[0, 1, 0]), T=2) +Pa Pw Ow^-p(void, T=2)"
    )
    assert not held.all_goal
    assert via.through_contact_exit(arm, world, result, held, QpSolver(), 20.0) is result


@pytest.mark.slow
def test_centauros_retreats_of_swap_become_one_bell_per_goal_variable():
    """shelf_pick_place/swap on Centauro: eq. 9's straight retreats from table-left and from
    shelf-low run the hand through the table and the shelf board; the QP's dampers slid the
    hand along them (O_w 5 and 3 peaks, P_w 4 and 3, T stretched 6.6 and 4.1 times). Made
    again through where the damper let go, each is two movements of one bell per goal
    variable, faster than the QP's, and the plan still verifies."""
    from a2ml_tamp.facade import solve

    result = solve("shelf_pick_place", "shelf_pick_place/swap", robot="centauro_right_arm")
    assert result.status == "solved", result.message
    made = {
        str(step.action): record
        for step in result.steps
        if step.result is not None
        for record in step.result.segments
        if "contact_exit" in record.result.stats
    }
    assert {"(retreat table-left)", "(retreat shelf-low)"} <= set(made), sorted(made)
    arm = load_arm("centauro_right_arm")
    for record in made.values():
        tried = record.result.stats["contact_exit"]
        assert excess_peaks(tried["peaks"]) < excess_peaks(tried["peaks_before"])
        assert record.result.trajectory.duration <= tried["duration_before"]
        goals = {b.variable.symbol for b in record.segment.basics if b.kind.value == "g"}
        own = peaks(arm, record.result.trajectory, record.segment)
        assert all(own[v] == 1 for v in goals), own
    assert result.verification["ok"] is True
