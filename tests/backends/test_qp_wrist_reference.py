"""Eq. 9's reference kept within the wrist joints' limits (backends/qp/wrist_reference.py):
the blend factor β of the wrist joints, and two segments of the shipped problems whose
straight reference takes COMAN's q6 beyond its upper limit mid-way, which the QP braked
against (a held wrist drifting with four speed peaks; a goal O_w with two)."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.qp.kinematics import reference_on_grid
from a2ml_tamp.backends.qp.solver import QpSolver
from a2ml_tamp.backends.qp.wrist_reference import (
    LIMIT_MARGIN,
    blend_factors,
    reference_configurations,
)
from a2ml_tamp.language import Kind, SegmentReference, SpaceState, parse, progress
from a2ml_tamp.outputs.likeness import motion_likeness, segment_likeness
from a2ml_tamp.scene import CollisionWorld, validate_trajectory

# shelf_pick_place/cup_to_shelf @ coman, (retreat shelf-low): θ_sw turned, the hand held; the
# self-motion at fixed P_w and O_w takes q6 to 0.632 rad (limit 0.524) half-way
SWIVEL_START = [0.402155, -0.601058, 0.434462, -1.070785, -0.744104, 0.519, -0.038617]
SWIVEL = (
    "Ow Pw^p(void, T=2.5356040229796983) +Pa Ow Pw^-g(G=0.5745321149604153, T=2.5356040229796983)"
)
# wave_and_point/one_visitor @ coman, (lower-hand): O_s turned, O_w to a goal; q6 beyond its
# upper limit by 0.074 rad from 1.2 s to 2 s
TURN_START = [-0.720581, -0.419297, -0.425226, -1.448176, 1.565816, 0.004141, 0.691766]
TURN = (
    "Os theta_e^p(Os=(rotation, axis=l, S=1.032628375340496), theta_e=void, "
    "T=2.491789241136605) +Pa Os theta_e^-g(f=[0.35027165491995893, -0.652392644959846, "
    "-0.672081546065602], p=[0.6218588914653073, 0.6985554439216596, -0.35399408310443875], "
    "T=2.491789241136605)"
)


def test_the_blend_keeps_a_bulging_joint_inside_and_leaves_the_others():
    """q̄ + β (q − q̄): a joint bulging 0.1 beyond its upper limit 1 between ends at 0.9 gets
    the β that puts its top at 1 − margin; a joint inside its limits keeps β = 1."""
    sigma = np.linspace(0.0, 1.0, 101)
    bulge = 0.9 + 0.2 * np.sin(np.pi * sigma)  # top 1.1
    inside = 0.2 * sigma
    beta = blend_factors(np.stack([bulge, inside], axis=1), sigma, np.zeros(2), np.ones(2))
    assert beta[1] == 1.0
    assert beta[0] == pytest.approx((0.1 - LIMIT_MARGIN) / 0.2, rel=1e-3)
    top = 0.9 + beta[0] * (bulge - 0.9)
    assert top.max() == pytest.approx(1.0 - LIMIT_MARGIN, abs=1e-4)


def test_a_start_at_the_limit_is_not_asked_to_keep_the_margin():
    """Ends within the margin of a limit: the line between them is kept (β = 0 at worst)."""
    sigma = np.linspace(0.0, 1.0, 51)
    q = (0.999 + 0.05 * np.sin(np.pi * sigma))[:, None]
    beta = blend_factors(q, sigma, np.zeros(1), np.ones(1))
    assert beta[0] == 0.0


def test_the_configurations_follow_the_reference_beyond_the_limits():
    """One Newton step per sample follows the reference exactly (limits ignored): q6 passes
    its upper limit, as eq. 9's straight reference asks."""
    arm = load_arm("coman_right_arm")
    segment = parse(SWIVEL)
    q0 = np.array(SWIVEL_START)
    times = 0.01 * np.arange(255)
    reference = SegmentReference(segment, SpaceState.from_states(*arm.states(q0)))
    states, _ = reference_on_grid(reference, times)
    q = reference_configurations(arm, segment.space, states, q0)
    assert q is not None
    assert q[:, 5].max() > arm.upper[5] + 0.1
    assert arm.cpsa(q[-1]).theta_sw == pytest.approx(0.5745321149604153, abs=1e-6)
    assert progress(times, float(segment.duration))[0][-1] == 1.0


def _peaks(arm, segment, trajectory):
    goals = sorted({b.variable.symbol for b in segment.basics if b.kind is Kind.GOAL})
    variables = segment_likeness(arm, trajectory, goals)["variables"]
    return motion_likeness(arm, trajectory).wrist.peaks, {
        k: v["peaks"] for k, v in variables.items()
    }


@pytest.mark.parametrize(
    ("start", "text", "blended"),
    [(SWIVEL_START, SWIVEL, 5), (TURN_START, TURN, 5)],
    ids=["swivel-with-the-hand-held", "hand-turned-with-the-upper-arm"],
)
def test_a_segment_whose_wrist_limit_binds_mid_way_gives_one_bell(start, text, blended):
    """The reference's wrist joints are blended inside their limits before the QP runs: the
    segment is reached in its own T, within the limits, the held wrist held (no peak) and
    every goal variable in one bell (before: 4 wrist peaks; O_w 2 peaks)."""
    arm = load_arm("coman_right_arm")
    segment = parse(text)
    world = CollisionWorld(arm)
    result = QpSolver().solve(arm, world, segment, np.array(start), time_budget=30)
    assert result.status is SegmentStatus.REACHED, result.message
    assert arm.joint_names[blended] in result.stats["wrist_reference_blend"]  # q6
    assert "stretched_by" not in result.stats
    wrist, variables = _peaks(arm, segment, result.trajectory)
    assert wrist <= 1
    assert all(count == 1 for count in variables.values()), variables
    assert validate_trajectory(arm, world, result.trajectory).ok
