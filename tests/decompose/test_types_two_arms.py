"""Every action type I–VII decomposes and executes — a validated trajectory, `plan_action(...).ok`
— on COMAN and on Centauro, and on the near-anthropomorphic arms of Unitree G1, TALOS and the
Franka Panda (the shipped descriptors of the robots extra: example-robot-data's URDFs, their
collision meshes as convex hulls),
each from its home configuration; and what is no action type is refused. The goals are made
from each arm's own home state, so the expected numbers follow from the geometry:

- I: the wrist 5 cm straight up, O_w and θ_sw held;
- II: the wrist 5 cm forward and 5 cm up, O_w held;
- III: G1 and G2 both taken from one configuration q3 (home with the shoulder turned and the
  elbow bent further): Opt1 recovers q3's θ_sw with no residual;
- IV: the wrist pose the arm has when turned 20° about the vertical through the shoulder with
  the elbow still; the path is exactly that turn, so Opt2 finds S = 20° with no residual;
- V: the wrist 8 cm up and θ_sw 20° higher, the shoulder turning about l as far as it helps
  (soft): MS2 finishes where MS1 cannot;
- VI: G1 and G2 from the configuration qr with the forearm swung 30° about the upper arm
  (r): the hard path about r gets there exactly, S = 30°;
- VII: G1 from qr but G2 the home's O_s (the arm plane back where it was): G2 is only
  approached, MS1 turns about r, MS2 and MS3 reach G1 and G4.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.arm import Arm, HatState
from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.execution import plan_action
from a2ml_tamp.language import Kind, StateVariable
from a2ml_tamp.motion.action_types import ActionType
from a2ml_tamp.scene import CollisionWorld, validate_trajectory

ROBOTS = ["coman_right_arm", "centauro_right_arm", "g1_right_arm", "talos_right_arm", "panda_arm"]


def _v(x) -> str:  # type: ignore[no-untyped-def]
    return "[" + ", ".join(repr(float(a)) for a in np.asarray(x).ravel()) + "]"


def _o(frame: np.ndarray) -> str:
    return f"(f={_v(frame[:, 0])}, p={_v(frame[:, 1])})"


def _turn(axis: np.ndarray, degrees: float) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return Rotation.from_rotvec(axis * math.radians(degrees)).as_matrix()


class Goals:
    """The per-type goals of one arm (module docstring)."""

    def __init__(self, arm: Arm) -> None:
        self.arm = arm
        q0 = arm.home
        self.c, self.h = arm.cpsa(q0), arm.hat(q0)
        self.about_vertical = _turn([0, 0, -1], 20.0)  # 20° about −z_b
        about_r = _turn(self.h.r, 30.0)
        self.q_r = arm.ik_hat(
            HatState.from_frames(about_r @ self.h.O_s, self.h.alpha, about_r @ self.h.O_w), q0
        )
        offset = np.array([-0.25, -0.15, 0.2, -0.3, 0.2, 0.1, 0.0])
        self.q_3 = np.clip(q0 + offset, arm.lower + 0.05, arm.upper - 0.05)

    def wrist(self, q: np.ndarray) -> str:
        c = self.arm.cpsa(q)
        return f"Pw Ow^g(Pw={_v(c.P_w)}, Ow={_o(c.O_w)})"

    def shoulder(self, q: np.ndarray) -> str:
        h = self.arm.hat(q)
        return f"Os^g(Os=(r={_v(h.r)}, l={_v(h.l)}))"

    def text(self, kind: str) -> str:
        c, q0 = self.c, self.arm.home
        if kind == "I":
            return "GC(A) = void; PC(A) = {Pw^p(linear, d=[0, 0, 1]) +Pa Ow theta_sw^p(void), 0.05}"
        if kind == "II":
            return (
                f"GC(A) = {{Pw Ow^g(Pw={_v(c.P_w + np.array([0.05, 0, 0.05]))}, Ow={_o(c.O_w)})}}"
            )
        if kind == "III":
            return f"GC(A) = {{{self.wrist(self.q_3)} // {self.shoulder(self.q_3)}}}"
        if kind == "IV":
            turn = self.about_vertical
            return (
                f"GC(A) = {{Pw Ow^g(Pw={_v(turn @ c.P_w)}, Ow={_o(turn @ c.O_w)})}}; "
                "PC(A) = {Os theta_e^p(Os=(rotation, axis=-z_b), theta_e=void), hard}"
            )
        if kind == "V":
            return (
                f"GC(A) = {{Pw theta_sw^g(Pw={_v(c.P_w + np.array([0, 0, 0.08]))}, "
                f"theta_sw={c.theta_sw + math.radians(20.0)!r})}}; "
                "PC(A) = {Os^p(rotation, axis=l), soft}"
            )
        if kind == "VI":
            return (
                f"GC(A) = {{{self.wrist(self.q_r)} // {self.shoulder(self.q_r)}}}; "
                "PC(A) = {Os^p(rotation, axis=r), hard}"
            )
        assert kind == "VII"
        return (
            f"GC(A) = {{{self.wrist(self.q_r)} // {self.shoulder(q0)}}}; "
            "PC(A) = {Os^p(rotation, axis=r), soft}"
        )


@pytest.fixture(scope="module", params=ROBOTS)
def setting(request):  # type: ignore[no-untyped-def]
    arm = load_arm(request.param)
    return arm, CollisionWorld(arm), Goals(arm)


def _planned(setting, kind: str):  # type: ignore[no-untyped-def]
    arm, world, goals = setting
    result = plan_action(arm, world, arm.home, goals.text(kind), timeout_s=60.0)
    assert result.decomposition.type is ActionType[kind]
    assert result.ok, (arm.name, kind, result.message)
    assert validate_trajectory(arm, world, result.trajectory).ok
    return result


def _wrapped(angle: float) -> float:
    """An angle difference in (−π, π] (θ_sw is full-circle: near ±π a goal may wrap)."""
    return math.remainder(angle, 2 * math.pi)


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    return math.acos(min(1.0, max(-1.0, (float(np.trace(a @ b.T)) - 1.0) / 2.0)))


def _same_cpsa(arm: Arm, q: np.ndarray, target: np.ndarray, angle_tolerance: float = 1e-2) -> None:
    a, b = arm.cpsa(q), arm.cpsa(target)
    assert np.linalg.norm(a.P_w - b.P_w) < 1e-3
    assert _angle(a.O_w, b.O_w) < angle_tolerance
    assert abs(math.remainder(a.theta_sw - b.theta_sw, 2 * math.pi)) < angle_tolerance


def _backends(result) -> list[str]:  # type: ignore[no-untyped-def]
    return [record.backend for record in result.segments]


def test_type_I_lifts_the_wrist_holding_the_rest(setting):
    arm = setting[0]
    result = _planned(setting, "I")
    assert _backends(result) == ["qp"]  # a path segment: the QP (sec. 5.3)
    start, end = arm.cpsa(arm.home), arm.cpsa(result.q_final)
    np.testing.assert_allclose(end.P_w - start.P_w, [0, 0, 0.05], atol=1e-3)
    assert _angle(end.O_w, start.O_w) < 1e-2
    assert abs(end.theta_sw - start.theta_sw) < 1e-2


def test_type_II_reaches_its_goal(setting):
    arm = setting[0]
    result = _planned(setting, "II")
    segment = result.decomposition.segments[0]
    # MS1 = G^g +Pa G⁻^p(void): θ_sw is the held complement of P_w O_w
    assert [b.variable for b in segment.complement.basics] == [StateVariable.THETA_SW]
    start, end = arm.cpsa(arm.home), arm.cpsa(result.q_final)
    np.testing.assert_allclose(end.P_w - start.P_w, [0.05, 0, 0.05], atol=1e-3)
    assert _angle(end.O_w, start.O_w) < 1e-2


def test_type_III_opt1_recovers_the_configuration_both_goals_came_from(setting):
    arm, _, goals = setting
    result = _planned(setting, "III")
    opt1 = result.decomposition.optimisations[0]
    assert opt1.error < 1e-3 and not result.decomposition.approached_only
    theta = float(opt1.values[StateVariable.THETA_SW])
    assert _wrapped(theta - arm.cpsa(goals.q_3).theta_sw) == pytest.approx(0.0, abs=1e-3)
    assert len(result.segments) == 2  # MS1 to G1, MS2 to G3 (θ_sw) holding G1
    _same_cpsa(arm, result.q_final, goals.q_3)


def test_type_IV_opt2_finds_the_turn_the_goal_was_made_with(setting):
    arm, _, goals = setting
    result = _planned(setting, "IV")
    opt2 = result.decomposition.optimisations[0]
    assert opt2.size == pytest.approx(math.radians(20.0), abs=1e-3)
    assert opt2.error < 1e-3 and not result.decomposition.approached_only
    segment = result.decomposition.segments[0]
    assert segment.primitive.kind is Kind.PATH and segment.complement.kind is Kind.GOAL
    end = arm.cpsa(result.q_final)
    np.testing.assert_allclose(end.P_w, goals.about_vertical @ goals.c.P_w, atol=1e-3)
    # the hard path: the elbow still, the upper arm's elevation unchanged, all the way
    alphas = np.array([arm.hat(q).alpha for q in result.trajectory.q])
    elevations = np.array([arm.hat(q).r[2] for q in result.trajectory.q])
    assert np.max(np.abs(alphas - goals.h.alpha)) < 1e-2
    assert np.max(np.abs(elevations - goals.h.r[2])) < 1e-2


def test_type_V_the_soft_path_then_the_goal(setting):
    arm, _, goals = setting
    result = _planned(setting, "V")
    assert len(result.segments) == 2
    # MS2 = G1^g +Pa G1⁻^g(G4) is all-goal: the RRT's by default (sec. 5.3)
    assert result.segments[1].backend == "rrt"
    end = arm.cpsa(result.q_final)
    np.testing.assert_allclose(end.P_w, goals.c.P_w + np.array([0, 0, 0.08]), atol=1e-3)
    assert _wrapped(end.theta_sw - goals.c.theta_sw - math.radians(20.0)) == pytest.approx(
        0.0, abs=1e-2
    )


def test_type_VI_the_hard_path_about_r_reaches_both_goals(setting):
    arm, _, goals = setting
    result = _planned(setting, "VI")
    assert len(result.segments) == 1  # III + IV: the hard path ends the action
    opt1, opt2 = result.decomposition.optimisations
    # exactly reachable, so not reported as approached (Opt2's polishing restart finds it)
    assert opt1.error < 1e-3 and opt2.error < 1e-3 and not result.decomposition.approached_only
    assert opt2.size == pytest.approx(math.radians(30.0), abs=1e-3)
    _same_cpsa(arm, result.q_final, goals.q_r)
    # about r: the upper arm's direction stays put all the way
    directions = np.array([arm.hat(q).r for q in result.trajectory.q])
    assert np.max(np.abs(directions - goals.h.r)) < 1e-2


def test_type_VII_eq12_three_segments(setting):
    arm, _, goals = setting
    result = _planned(setting, "VII")
    decomposition = result.decomposition
    assert decomposition.approached_only  # G2 (the home's arm plane) conflicts with G1
    assert [len(r.segment.basics) for r in result.segments] == [3, 3, 3]
    assert _backends(result) == ["qp", "qp", "qp"]
    g4 = float(decomposition.optimisations[0].values[StateVariable.THETA_SW])
    end = arm.cpsa(result.q_final)
    np.testing.assert_allclose(end.P_w, arm.cpsa(goals.q_r).P_w, atol=1e-3)
    assert _angle(end.O_w, arm.cpsa(goals.q_r).O_w) < 1e-2
    assert abs(math.remainder(end.theta_sw - g4, 2 * math.pi)) < 1e-2
    ms1 = result.segments[0].result.trajectory
    directions = np.array([arm.hat(q).r for q in ms1.q])
    assert np.max(np.abs(directions - goals.h.r)) < 1e-2  # MS1 turned about r


def test_footnote_3_a_goal_and_a_path_of_one_space_make_one_segment(setting):
    arm, world, goals = setting
    text = (
        f"GC(A) = {{Pw^g(G={_v(goals.c.P_w + np.array([0.04, 0, 0.04]))})}}; "
        "PC(A) = {theta_sw^p(monotonic, S=0.2), hard}"
    )
    result = plan_action(arm, world, arm.home, text, timeout_s=30.0)
    assert result.decomposition.type is ActionType.II
    assert result.ok, result.message
    end = arm.cpsa(result.q_final)
    np.testing.assert_allclose(end.P_w, goals.c.P_w + np.array([0.04, 0, 0.04]), atol=1e-3)
    assert _wrapped(end.theta_sw - goals.c.theta_sw - 0.2) == pytest.approx(0.0, abs=1e-2)


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("GC(A) = void; PC(A) = void", "both void"),
        (
            "GC(A) = {Pw^g(G=[0.2, 0, -0.1])}; PC(A) = {Pw^p(linear, d=[1, 0, 0]), hard}",
            "both constrain",
        ),
        (
            "GC(A) = {Pw Ow^g(Pw=[0.27, -0.1, 0.05], Ow=(f=[1, 0, 0], p=[0, 1, 0])) // "
            "Os^g(Os=(r=[1, 0, 0], l=[0, 0, -1]))}; PC(A) = {theta_sw^p(monotonic), soft}",
            "other space",
        ),
        ("GC(A) = void; PC(A) = {Pw^p(linear, d=[0, 0, 1])}", "every size S"),
    ],
)
def test_what_is_no_action_type_is_refused_before_planning(text, reason):
    arm = load_arm("coman_right_arm")
    with pytest.raises(LanguageRuleError, match=reason):
        plan_action(arm, CollisionWorld(arm), arm.home, text)
