"""A soft path followed as far as it goes keeps one bell per variable (execution.soft_paths)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.arm import load_arm
from a2ml_tamp.execution.soft_paths import PEAK_RATIO, bell_timed, first_dip
from a2ml_tamp.language import Kind
from a2ml_tamp.trajectory import hermite_accelerations


def _bells(t: np.ndarray, centres: list[float]) -> np.ndarray:
    return sum(np.exp(-(((t - c) / 0.08) ** 2)) for c in centres)


def test_one_bell_has_no_dip_and_two_bells_dip_between_them() -> None:
    t = np.linspace(0.0, 1.0, 501)
    assert first_dip(_bells(t, [0.5])) is None
    two = _bells(t, [0.3, 0.7])
    dip = first_dip(two)
    assert dip is not None and abs(t[dip] - 0.5) < 0.01
    wiggle = _bells(t, [0.5]) + 0.01 * np.sin(40 * t)  # 1 % ripples: not prominent
    assert first_dip(wiggle) is None
    assert first_dip(np.zeros(10)) is None


def test_the_bell_timed_path_is_rest_to_rest_within_the_limits() -> None:
    arm = load_arm("coman_right_arm")
    s = np.linspace(0.0, 1.0, 60)[:, None]
    q = arm.home + s * np.array([0.8, -0.3, 0.5, 0.6, 0.0, 0.2, -0.4])  # a straight joint path
    q = q + 0.05 * np.sin(math.pi * s)  # bent a little
    short = bell_timed(arm, q, at_least=0.01, dt=0.01)
    np.testing.assert_allclose(short.q[0], q[0], atol=1e-12)
    np.testing.assert_allclose(short.q[-1], q[-1], atol=1e-12)
    assert np.abs(short.qd[[0, -1]]).max() < 1e-9
    velocity = np.abs(short.qd) / np.asarray(arm.velocity_limit)
    acceleration = np.abs(hermite_accelerations(short.t, short.q, short.qd))
    acceleration = acceleration.reshape(-1, 7) / np.asarray(arm.acceleration_limit)
    assert velocity.max() <= 1.0 and acceleration.max() <= 1.0
    # the shortest duration: one limit is nearly met (PEAK_RATIO of it, sampled)
    assert max(velocity.max(), acceleration.max()) > 0.8 * PEAK_RATIO
    assert bell_timed(arm, q, at_least=5.0, dt=0.01).duration == pytest.approx(5.0)


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["coman_right_arm", "centauro_right_arm"])
def test_the_flagship_raise_hand_soft_path_is_one_bell(robot: str) -> None:
    """raise-hand (type V, {Os^p(rotation, axis=l), soft}): the QP stops short on the soft
    path (wrist limits, the table); the part it keeps is one bell in every goal variable."""
    from a2ml_tamp.facade import solve
    from a2ml_tamp.outputs.likeness import segment_likeness

    result = solve("push_box", "push_box/paper_task", robot=robot)
    assert result.status == "solved", result.message
    followed = [
        record
        for step in result.steps
        if step.result is not None and "raise-hand" in str(step.action)
        for record in step.result.segments
        if record.result.status.value == "followed"
    ]
    assert followed, "raise-hand's soft path no longer stops short: revisit this test"
    for record in followed:
        own = record.result.trajectory
        goals = sorted({b.variable.symbol for b in record.segment.basics if b.kind is Kind.GOAL})
        peaks = segment_likeness(result.arm, own, goals)["variables"]
        assert all(peaks[g]["peaks"] == 1 for g in goals), (robot, peaks)
        assert "one_bell" in record.result.stats and "first speed dip" in record.result.message
    assert result.verification["ok"] is True  # the whole plan, in its scene


def _two_surges(arm, rest: bool):
    """A QP-like REACHED result along a bent joint path whose speed has two bells (a brake
    half-way, as when a collision damper takes hold, and the catch-up), or one."""
    from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
    from a2ml_tamp.trajectory import JointTrajectory

    t = np.linspace(0.0, 2.0, 201)
    rate = _bells(t, [0.6, 1.4]) if rest else _bells(t, [1.0])
    s = np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))])
    s, rate = s / s[-1], rate / s[-1]
    direction = np.array([0.5, -0.3, 0.4, 0.5, 0.0, 0.2, -0.3])
    bend = np.array([0.0, 0.1, 0.0, 0.0, 0.1, 0.0, 0.0])
    q = arm.home + s[:, None] * direction + np.sin(math.pi * s)[:, None] * bend
    qd = rate[:, None] * (direction + math.pi * np.cos(math.pi * s)[:, None] * bend)
    return SegmentResult(
        status=SegmentStatus.REACHED,
        backend="qp",
        trajectory=JointTrajectory(t, q, qd),
        message="reached",
        residuals={"Pw": 0.0},
        stats={},
    )


def test_a_reached_segment_braked_mid_way_is_re_timed_in_one_bell() -> None:
    """The wrist's two bells become one along the same path, from the same start to the same
    end, no faster than it was, validated; one bell already is left as it is."""
    from a2ml_tamp.execution.soft_paths import reached_in_one_bell
    from a2ml_tamp.language import parse
    from a2ml_tamp.motion.kinematic_series import kinematic_series
    from a2ml_tamp.scene import CollisionWorld, validate_trajectory

    arm = load_arm("human_right_arm")
    world = CollisionWorld(arm)
    segment = parse("Pw^g([0.2, -0.2, -0.3], T=2) +Pa Pw^-p(void, T=2)")
    braked = _two_surges(arm, rest=True)
    assert first_dip(kinematic_series(arm, braked.trajectory).wrist_speed) is not None
    timed = reached_in_one_bell(arm, world, braked, segment)
    assert timed is not braked and "one bell" in timed.message
    assert first_dip(kinematic_series(arm, timed.trajectory).wrist_speed) is None
    np.testing.assert_allclose(timed.trajectory.q[[0, -1]], braked.trajectory.q[[0, -1]], atol=1e-9)
    assert timed.trajectory.duration >= braked.trajectory.duration - 1e-9
    assert validate_trajectory(arm, world, timed.trajectory).ok
    smooth = _two_surges(arm, rest=False)
    assert reached_in_one_bell(arm, world, smooth, segment) is smooth
