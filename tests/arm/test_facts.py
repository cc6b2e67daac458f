"""The shipped URDFs reproduce the kinematic facts of the paper's two arms (the COMAN and
CENTAURO right arms' link offsets and zero poses, as their URDFs give them)."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm, robot_names


def test_three_arms_and_the_robots_extra_are_shipped():
    # the robots extra (example-robot-data, in the dev extra) adds seven real robots' arms
    assert robot_names() == [
        "centauro_right_arm",
        "coman_right_arm",
        "g1_right_arm",
        "human_model_right_arm",
        "human_right_arm",
        "icub_right_arm",
        "panda_arm",
        "romeo_right_arm",
        "simple_humanoid_right_arm",
        "talos_right_arm",
    ]


@pytest.mark.parametrize(
    ("name", "l_u", "l_f", "shoulder", "hanging"),
    [
        # COMAN: l_u = √(0.015² + 0.18²), l_f = √(0.015² + 0.19468²), |S − W| at q = 0
        ("coman_right_arm", 0.180624, 0.195257, (-0.014976504, -0.1558, 0.15770847), 0.37468),
        # CENTAURO: l_u = √(0.045² + 0.29215²), l_f = √(0.015² + 0.251²)
        ("centauro_right_arm", 0.295595, 0.251448, (0.076277, -0.222015, 0.127392), 0.543978),
    ],
)
def test_link_lengths_and_shoulder_centre(name, l_u, l_f, shoulder, hanging):
    arm = load_arm(name)
    assert arm.l_u == pytest.approx(l_u, abs=1e-6)
    assert arm.l_f == pytest.approx(l_f, abs=1e-6)
    np.testing.assert_allclose(arm.shoulder_centre, shoulder, atol=1e-6)
    assert np.linalg.norm(arm.cpsa(np.zeros(7)).P_w) == pytest.approx(hanging, abs=1e-6)


def test_coman_hangs_straight_down_at_zero():
    # at q = 0 the COMAN arm hangs straight down, |S − W| = 0.37468 m.
    state = load_arm("coman_right_arm").cpsa(np.zeros(7))
    np.testing.assert_allclose(state.P_w, [0.0, 0.0, -0.37468], atol=1e-6)


def test_centauro_tilt_and_zero_pose():
    arm = load_arm("centauro_right_arm")
    pose = arm.pose(np.zeros(7))
    # CENTAURO at q = 0: S→E direction (0.1318, 0.0761, −0.9883), E→W (−0.0517, −0.0298, −0.9982)
    upper = (pose.elbow - pose.shoulder) / arm.l_u
    fore = (pose.wrist - pose.elbow) / arm.l_f
    np.testing.assert_allclose(upper, [0.1318, 0.0761, -0.9883], atol=1e-4)
    np.testing.assert_allclose(fore, [-0.0517, -0.0298, -0.9982], atol=1e-4)
    # the first axis, outward: lateral −y turned 30° forward and tilted 10° upward
    axis1 = arm.geometry.shoulder_axes_zero[:, 0]
    c30, s30, c10, s10 = (
        np.cos(np.pi / 6),
        np.sin(np.pi / 6),
        np.cos(np.pi / 18),
        np.sin(np.pi / 18),
    )
    np.testing.assert_allclose(-axis1, [s30 * c10, -c30 * c10, s10], atol=1e-6)


def test_centauro_forearm_points_forward_at_elbow_minus_90():
    # at j_arm2_4 = −π/2 (others 0) the forearm axis points (0.866, 0.5, 0)
    arm = load_arm("centauro_right_arm")
    q = np.zeros(7)
    q[3] = -np.pi / 2
    pose = arm.pose(q)
    # the forearm axis (joint 5) passes through W; E→W is off it by the 0.015 m offset only
    axis5 = pose.hand_rotation[:, 2] * -1.0
    np.testing.assert_allclose(axis5, [0.866025, 0.5, 0.0], atol=1e-6)
