"""Sec. 6.3, fig. 9: two type VII actions from one start reach one goal by different paths —
on COMAN, and with the same text on Centauro (experiments/fig9.py, fig9_two_arms.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from experiments import fig9, fig9_two_arms
from experiments.common import G1_O_W, G1_P_W

pytestmark = pytest.mark.slow  # the paper's experiments, each a planned motion


def _rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    return math.acos(min(1.0, max(-1.0, (float(np.trace(a @ b.T)) - 1.0) / 2.0)))


def _reaches_g1_and_g4(result: fig9.Fig9Result, action: fig9.Fig9Action) -> None:
    state = result.arm.cpsa(action.q_final)
    # the QP's REACHED tolerances: 1 mm, 0.01 rad
    assert np.linalg.norm(state.P_w - G1_P_W) < 1e-3
    assert _rotation_angle(state.O_w, G1_O_W) < 1e-2
    assert abs(math.remainder(state.theta_sw - action.g4, 2 * math.pi)) < 1e-2


def _check_two_actions(result: fig9.Fig9Result) -> None:
    arm = result.arm
    world = CollisionWorld(arm)
    start_hat = arm.hat(result.q_start)
    for action in result.actions:
        assert action.result.ok, action.result.message
        assert action.result.decomposition.type is ActionType.VII
        assert len(action.result.segments) == 3  # eq. 12: MS1 +Tr MS2 +Tr MS3
        assert validate_trajectory(arm, world, action.result.trajectory).ok
        _reaches_g1_and_g4(result, action)
        # MS1 turned the upper arm about its path's axis by S (so its end lies on P3)
        end = arm.hat(action.q_intermediate)
        if action.axis == "r":
            # about r the upper arm's direction itself does not move
            np.testing.assert_allclose(end.r, start_hat.r, atol=2e-3)
        else:
            # about −z_b the upper arm keeps its elevation: r's vertical part is unchanged,
            # and it turned by S about the vertical
            assert end.r[2] == pytest.approx(start_hat.r[2], abs=2e-3)
            turn = math.atan2(end.r[1], end.r[0]) - math.atan2(start_hat.r[1], start_hat.r[0])
            assert math.remainder(turn, 2 * math.pi) == pytest.approx(-action.size, abs=2e-3)
        assert abs(action.size) > math.radians(5.0)  # MS1 does move the shoulder
    # the same goal …
    assert result.final_gap < math.radians(1.0)
    # … by different paths: the two MS1 ends are different configurations
    assert result.intermediate_gap > math.radians(10.0)


def test_fig9_on_coman_two_paths_to_one_goal(fig9_coman):
    result = fig9_coman
    _check_two_actions(result)
    for action in result.actions:
        # as in the paper, every segment here is solved by the QP (sec. 6.3)
        assert [r.backend for r in action.result.segments] == ["qp", "qp", "qp"]
        # G1's reachability after MS1 is a hard constraint of Opt2 (MS2 holds θ_sw): G1 is
        # realisable within COMAN's limits (clear by 0.01 m) only for θ_sw in [55.5°, 81.0°]
        # (a 0.5° scan of its IK), so MS1 must end there
        assert math.radians(55.0) < action.theta_sw_intermediate < math.radians(82.0)
    # G4 (eq. 13): the unconstrained optimum is θ_sw ≈ 89° (18.8° from G2); COMAN's
    # RForearmPlate limit (−90°) bounds the θ_sw that realise G1 at ≈ 81°, so Opt1's optimum
    # sits on that bound and G2 is only approached
    g4 = math.degrees(result.actions[0].g4)
    assert 75.0 < g4 < 82.0
    assert result.actions[0].result.decomposition.approached_only
    q_final = result.actions[0].q_final
    assert q_final[4] == pytest.approx(result.arm.lower[4], abs=0.01)


def test_fig9_same_text_on_centauro_moves_other_joints(fig9_coman, fig9_centauro):
    _check_two_actions(fig9_centauro)
    coman, centauro = fig9_coman, fig9_centauro
    # the same start posture (HAT state), hence the same arm geometry at the start …
    a, b = coman.arm.hat(coman.q_start), centauro.arm.hat(centauro.q_start)
    np.testing.assert_allclose(a.O_s, b.O_s, atol=1e-6)
    np.testing.assert_allclose(a.O_w, b.O_w, atol=1e-6)
    # … the same segment structure …
    for x, y in zip(coman.actions, centauro.actions, strict=True):
        for s, t in zip(x.result.segments, y.result.segments, strict=True):
            assert [v.variable for v in s.segment.basics] == [v.variable for v in t.segment.basics]
    # … and different joints: the kinematic chains differ (Centauro's shoulder is tilted 30°
    # forward and 10° up, its wrist is z-y-z), so do the joint values realising G1
    gap = np.abs(coman.actions[0].q_final - centauro.actions[0].q_final)
    assert np.max(gap) > math.radians(30.0)
    text = fig9_two_arms.report({"coman_right_arm": coman, "centauro_right_arm": centauro})
    assert "G4 θ_sw" in text and "solvers" in text
