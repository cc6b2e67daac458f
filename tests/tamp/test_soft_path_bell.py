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
