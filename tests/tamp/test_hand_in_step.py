"""The hand's orientation put back on eq. 9's reference along a realised path, in step with
the wrist (execution/hand_in_step.py), and a braked segment re-timed with it."""

from __future__ import annotations

import math

import numpy as np

from a2ml_tamp.arm import load_arm
from a2ml_tamp.backends.base import SegmentResult, SegmentStatus
from a2ml_tamp.execution.hand_in_step import hand_in_step, wrist_progress
from a2ml_tamp.execution.soft_paths import first_dip, reached_in_one_bell
from a2ml_tamp.language import parse
from a2ml_tamp.motion.kinematic_series import kinematic_series
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.trajectory import JointTrajectory

ARM_MOVE = np.array([0.15, -0.1, 0.0, 0.2, 0.0, 0.0, 0.0])  # the shoulder and elbow only
WOBBLE = np.array([0.0, 0.0, 0.0, 0.0, 0.05, 0.12, -0.08])  # the wrist joints, out and back


def _path(arm, s: np.ndarray) -> np.ndarray:
    return arm.home + s[:, None] * ARM_MOVE + np.sin(math.pi * s)[:, None] * WOBBLE


def _held_hand_segment(arm, q_end: np.ndarray, duration: float = 2.0):
    """P_w to where the path ends, O_w to where it starts (the hand does not move), θ_sw held."""
    start, end = arm.cpsa(arm.home), arm.cpsa(q_end)
    f, p, w = (np.round(v, 12).tolist() for v in (start.f, start.p, end.P_w))
    return parse(
        f"Ow Pw^g(Ow=(f={f}, p={p}), Pw={w}, T={duration}) +Pa Ow Pw^-p(void, T={duration})"
    )


def _angle(R1: np.ndarray, R2: np.ndarray) -> float:
    return math.acos(max(-1.0, min(1.0, (np.trace(R1 @ R2.T) - 1.0) / 2.0)))


def test_the_hand_is_put_back_on_its_reference_and_nothing_else_moves():
    arm = load_arm("human_right_arm")
    q = _path(arm, np.linspace(0.0, 1.0, 81))
    segment = _held_hand_segment(arm, q[-1])
    held = arm.cpsa(arm.home).O_w
    assert max(_angle(arm.cpsa(qi).O_w, held) for qi in q) > 0.05  # it wobbles
    stepped = hand_in_step(arm, segment, q)
    assert stepped is not None
    np.testing.assert_array_equal(stepped[:, :4], q[:, :4])
    assert max(_angle(arm.cpsa(qi).O_w, held) for qi in stepped) < 1e-6
    for before, after in zip(q, stepped, strict=True):
        np.testing.assert_allclose(arm.cpsa(after).P_w, arm.cpsa(before).P_w, atol=1e-12)
    u = wrist_progress(arm, q)
    assert u is not None and u[0] == 0.0 and u[-1] == 1.0 and np.all(np.diff(u) >= 0.0)


def test_a_wrist_that_does_not_move_gives_no_projection():
    arm = load_arm("human_right_arm")
    q = np.repeat(arm.home[None, :], 10, axis=0)
    assert hand_in_step(arm, _held_hand_segment(arm, arm.home), q) is None


def test_a_braked_segment_whose_hand_wobbles_is_re_timed_with_the_hand_held():
    """Two surges along the path (a damper's brake and the catch-up), the hand wobbling out
    and back: re-timed in one bell with the hand on its (constant) reference."""
    arm = load_arm("human_right_arm")
    world = CollisionWorld(arm)
    t = np.linspace(0.0, 2.0, 201)
    rate = sum(np.exp(-(((t - c) / 0.15) ** 2)) for c in (0.6, 1.4))
    s = np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))])
    s, rate = s / s[-1], rate / s[-1]
    q = _path(arm, s)
    qd = rate[:, None] * (ARM_MOVE + math.pi * np.cos(math.pi * s)[:, None] * WOBBLE)
    braked = SegmentResult(
        status=SegmentStatus.REACHED,
        backend="qp",
        trajectory=JointTrajectory(t, q, qd),
        message="reached",
        residuals={"Pw": 0.0, "Ow": 0.0, "theta_sw": 0.0},
        stats={},
    )
    segment = _held_hand_segment(arm, q[-1])
    timed = reached_in_one_bell(arm, world, braked, segment)
    assert timed.stats["wrist_bell"]["hand"] is True, timed.message
    series = kinematic_series(arm, timed.trajectory)
    assert first_dip(series.wrist_speed) is None
    assert series.speed("Ow").max() < 1e-4  # held, where it wobbled at ~0.3 rad/s
    assert validate_trajectory(arm, world, timed.trajectory).ok
    assert timed.residuals["Ow"] < 1e-6 and timed.residuals["Pw"] < 1e-9


def test_in_the_hat_space_too():
    """A HAT segment holding O_w (its rows and state slots differ from CPSA's)."""
    arm = load_arm("human_right_arm")
    q = _path(arm, np.linspace(0.0, 1.0, 41))
    segment = parse(
        "Os theta_e^p(Os=(rotation, axis=l, S=0.2), theta_e=void, T=2) +Pa Os theta_e^-p(void, T=2)"
    )
    stepped = hand_in_step(arm, segment, q)
    assert stepped is not None
    held = arm.hat(arm.home).O_w
    assert max(_angle(arm.hat(qi).O_w, held) for qi in stepped) < 1e-6
    np.testing.assert_array_equal(stepped[:, :4], q[:, :4])
