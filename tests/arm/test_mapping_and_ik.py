"""The CPSA ↔ HAT map (eqs. 10–11) against forward kinematics, and IK against FK."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import CpsaState, HatState, load_arm
from a2ml_tamp.arm.swivel import swivel_angle
from a2ml_tamp.errors import OutOfLimitsError, UnreachableError
from tests.conftest import random_configurations


def _same_cpsa(a: CpsaState, b: CpsaState, tol: float = 1e-9) -> None:
    np.testing.assert_allclose(a.P_w, b.P_w, atol=tol)
    np.testing.assert_allclose(a.O_w, b.O_w, atol=tol)
    assert math.remainder(a.theta_sw - b.theta_sw, 2 * math.pi) == pytest.approx(0.0, abs=tol)


def _same_hat(a: HatState, b: HatState, tol: float = 1e-9) -> None:
    for name in ("r", "l", "f", "p"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), atol=tol)
    assert a.alpha == pytest.approx(b.alpha, abs=tol)


def test_map_agrees_with_forward_kinematics(arm):
    for q in random_configurations(arm, 100, seed=21):
        cpsa, hat = arm.states(q)
        _same_hat(arm.cpsa_to_hat(cpsa), hat)
        _same_cpsa(arm.hat_to_cpsa(hat), cpsa)


def test_ik_round_trips(arm):
    for q in random_configurations(arm, 100, seed=22):
        cpsa, hat = arm.states(q)
        np.testing.assert_allclose(arm.ik_cpsa(cpsa, q), q, atol=1e-9)
        np.testing.assert_allclose(arm.ik_hat(hat, q), q, atol=1e-9)


def test_every_ik_solution_realises_the_state(arm):
    counts = []
    for q in random_configurations(arm, 60, seed=23):
        cpsa, hat = arm.states(q)
        solutions = arm.ik_cpsa_all(cpsa, arm.home)
        assert solutions, "the configuration the state came from is a solution"
        assert any(np.allclose(s, q, atol=1e-9) for s in solutions)
        for s in solutions:
            assert arm.within_limits(s)
            _same_cpsa(arm.cpsa(s), cpsa)
        hat_solutions = arm.ik_hat_all(hat, arm.home)
        assert len(hat_solutions) == len(solutions)
        counts.append(len(solutions))
    assert max(counts) >= 1


def test_ik_prefers_the_seed(arm):
    q = random_configurations(arm, 1, seed=24)[0]
    cpsa = arm.cpsa(q)
    for seed in (arm.home, q):
        solutions = arm.ik_cpsa_all(cpsa, seed)
        best = arm.ik_cpsa(cpsa, seed)
        distances = [float(np.sum((s - seed) ** 2)) for s in solutions]
        assert float(np.sum((best - seed) ** 2)) == pytest.approx(min(distances))


def test_nearest_solution_is_the_nearest_of_all_solutions(arm):
    """ik_cpsa / ik_hat take the branch-and-bound path (AnalyticIk.nearest); it must pick the
    solution that enumerating every branch and sorting them picks, from seeds near and far."""
    rng = np.random.default_rng(25)
    configurations = random_configurations(arm, 200, seed=25)
    for q, seed in zip(configurations, configurations[::-1], strict=True):
        near = np.clip(q + rng.normal(0.0, 0.3, 7), arm.lower, arm.upper)
        for start in (seed, near, arm.home):
            cpsa, hat = arm.states(q)
            for best, solutions in (
                (arm.ik_cpsa(cpsa, start), arm.ik_cpsa_all(cpsa, start)),
                (arm.ik_hat(hat, start), arm.ik_hat_all(hat, start)),
            ):
                np.testing.assert_array_equal(best, solutions[0])


def test_nearest_with_a_margin_is_the_first_solution_inside_the_narrowed_limits(arm):
    margin = 0.2  # [rad]: wide enough that it often rules the nearest solution out
    lower, upper = arm.lower + margin, arm.upper - margin
    found = []
    for q in random_configurations(arm, 200, seed=26):
        cpsa = arm.cpsa(q)
        solutions = arm.ik_cpsa_all(cpsa, arm.home)
        inside = [x for x in solutions if np.all(x >= lower) and np.all(x <= upper)]
        nearest = arm.ik_nearest(cpsa, arm.home, margin)
        if not inside:
            assert nearest is None
        else:
            np.testing.assert_array_equal(nearest, inside[0])
        found.append(nearest is not None)
    assert any(found) and not all(found)  # the margin both kept and ruled out solutions


def test_unreachable_wrist_is_refused(arm):
    state = arm.cpsa(arm.home)
    far = CpsaState(
        state.P_w / np.linalg.norm(state.P_w) * (arm.l_u + arm.l_f + 0.01), state.O_w, 0.0
    )
    with pytest.raises(UnreachableError, match="spans"):
        arm.ik_cpsa(far)


def test_out_of_limits_names_the_joint():
    arm = load_arm("coman_right_arm")
    # RWrj1 is limited to ±0.524 rad: ask for a hand bent 1.0 rad at that joint
    q = arm.home.copy()
    q[5] = 1.0
    state = arm.cpsa(q)
    assert arm.ik_cpsa_all(state) == []  # no branch realises it within the limits
    with pytest.raises(OutOfLimitsError) as info:
        arm.ik_cpsa(state)
    assert any(v[0] == "RWrj1" for v in info.value.violations)
    assert "RWrj1" in str(info.value)


def test_singular_wrist_keeps_the_seeds_split():
    """Centauro's wrist is roll–pitch–roll: at q6 = 0 axes 5 and 7 align and only q5 + q7
    is determined; IK keeps q5 from the seed and realises the same state."""
    arm = load_arm("centauro_right_arm")
    q = arm.home.copy()
    q[5] = 0.0
    q[4], q[6] = 0.3, -0.2
    cpsa = arm.cpsa(q)
    seed = q.copy()
    seed[4] = 0.5
    solution = arm.ik_cpsa(cpsa, seed)
    _same_cpsa(arm.cpsa(solution), cpsa, tol=1e-8)
    assert solution[4] == pytest.approx(0.5)
    assert solution[4] + solution[6] == pytest.approx(q[4] + q[6])


def test_vertical_wrist_convention(arm):
    """With the wrist straight below the shoulder, n is its limit from the front (y_b):
    the state is defined and IK returns to it. The configuration: 0.3 rad of abduction, upper arm
    back by 0.4 rad, elbow flexed 0.9 rad, so the wrist hangs a little in front of the
    shoulder in its sagittal plane (where n → y_b); then it is put exactly below it."""
    q0 = arm.home.copy()
    q0[0], q0[1], q0[3] = 0.4, -0.3, -0.9
    near, near_hat = arm.states(q0)
    horizontal_l = near_hat.l * [1.0, 1.0, 0.0]
    horizontal_l /= np.linalg.norm(horizontal_l)  # keep the arm's plane, made vertical
    P_down = np.array([0.0, 0.0, -np.linalg.norm(near.P_w)])
    down = CpsaState(P_down, near.O_w, swivel_angle(P_down, horizontal_l))
    q = arm.ik_cpsa(down, q0)
    _same_cpsa(arm.cpsa(q), down, tol=1e-8)
