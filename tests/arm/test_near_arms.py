"""Near-anthropomorphic and perturbed arms: centres, class, exact IK and Jacobians.

Arms: the hand-written shipped arms perturbed as real URDFs are (issue: IK exact on rounded
numbers) and every shipped robot of the robots extra as a user has it (example-robot-data's
URDFs and meshes; G1, TALOS, Panda: axes that miss by millimetres to centimetres; iCub,
Romeo, the human model, simple_humanoid: anthropomorphic with rounded numbers).
"""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.errors import OutOfLimitsError, UnreachableError
from tests.arm.arm_variants import hand_written_arms, perturbed_copy, real_robots
from tests.arm.test_jacobians import finite_difference_jacobians
from tests.conftest import random_configurations

REAL = real_robots()
VARIANTS = tuple(f"perturbed:{n}" for n in hand_written_arms()) + REAL


def test_the_robots_extra_ships_the_near_arms():
    assert {"g1_right_arm", "talos_right_arm", "panda_arm", "icub_right_arm"} <= set(REAL)
    assert {"romeo_right_arm", "human_model_right_arm", "simple_humanoid_right_arm"} <= set(REAL)


@pytest.fixture(scope="module")
def variant_arms(tmp_path_factory):
    folder = tmp_path_factory.mktemp("arms")
    arms = {f"perturbed:{n}": load_arm(perturbed_copy(n, folder)) for n in hand_written_arms()}
    arms.update({name: load_arm(name) for name in REAL})
    return arms


@pytest.fixture(params=VARIANTS)
def variant(request, variant_arms):
    return variant_arms[request.param]


def test_offsets_and_class_of_the_real_arms(variant_arms):
    """The survey's numbers: G1 shoulder axes 1-2 13.8 mm, 2-3 6.2 mm, wrist 6-7 46 mm;
    TALOS shoulder 1-2 136.5 mm; Panda wrist 88 mm and elbow offsets 82.5 mm."""
    g1 = variant_arms["g1_right_arm"].geometry.centres.axis_distances
    assert g1["1-2"] == pytest.approx(0.01383, abs=1e-5)
    assert g1["2-3"] == pytest.approx(0.00624, abs=1e-5)
    assert g1["5-6"] < 1e-9 and g1["6-7"] == pytest.approx(0.046, abs=1e-6)
    talos = variant_arms["talos_right_arm"].geometry.centres
    assert talos.axis_distances["1-2"] == pytest.approx(0.1365, abs=1e-4)
    assert talos.wrist_misses == pytest.approx((0.0, 0.0), abs=1e-9)
    panda = variant_arms["panda_arm"].geometry.centres
    assert panda.shoulder_misses == pytest.approx((0.0, 0.0), abs=1e-9)
    assert panda.wrist_misses[1] == pytest.approx(0.088, abs=1e-9)
    assert panda.elbow_offsets == pytest.approx((0.0825, 0.0825), abs=1e-9)
    for name in ("g1_right_arm", "talos_right_arm", "panda_arm"):
        assert variant_arms[name].arm_class.kind == "near"
    assert variant_arms["g1_right_arm"].geometry.tilt == pytest.approx(-0.00189, abs=1e-5)
    for name in ("icub_right_arm", "romeo_right_arm"):
        assert variant_arms[name].arm_class.kind == "anthropomorphic"
    for name in hand_written_arms():
        assert variant_arms[f"perturbed:{name}"].arm_class.largest < 1e-4


def test_centres_are_fixed_in_their_links(variant):
    """S lies on axis 3 and E on axis 4 at every q; l_u, l_f are constant; W does not move
    with the wrist joints."""
    for q in random_configurations(variant, 20, seed=3):
        pose = variant.pose(q)
        assert np.linalg.norm(pose.elbow - pose.shoulder) == pytest.approx(variant.l_u, abs=1e-12)
        assert np.linalg.norm(pose.wrist - pose.elbow) == pytest.approx(variant.l_f, abs=1e-12)
        moved = q.copy()
        moved[4:7] += 0.3
        np.testing.assert_allclose(variant.pose(moved).wrist, pose.wrist, atol=1e-12)
        moved = q.copy()
        moved[2:7] -= 0.2
        np.testing.assert_allclose(variant.pose(moved).shoulder, pose.shoulder, atol=1e-12)


@pytest.mark.parametrize("space", ["cpsa", "hat"])
def test_ik_recovers_1000_random_states_on_their_own_branch(variant, space):
    """≥ 99.5 % of 1000 random in-limit states solved, residual ≤ 1e-10, the solution nearest
    the sampled configuration being that configuration (same branch)."""
    solved = 0
    worst = 0.0
    for q in random_configurations(variant, 1000, seed=21, margin=0.0):
        state = variant.cpsa(q) if space == "cpsa" else variant.hat(q)
        try:
            found = variant.ik_cpsa(state, q) if space == "cpsa" else variant.ik_hat(state, q)
        except (UnreachableError, OutOfLimitsError):
            continue
        a, b = variant.pose(found), variant.pose(q)
        residual = max(
            float(np.max(np.abs(a.wrist - b.wrist))),
            float(np.max(np.abs(a.O_w - b.O_w))),
            float(np.max(np.abs(a.elbow - b.elbow))),
        )
        worst = max(worst, residual)
        solved += bool(np.max(np.abs(found - q)) < 1e-6)
    assert solved >= 995
    assert worst <= 1e-10


def test_perturbed_arm_keeps_the_branch_of_the_exact_arm(variant_arms):
    for name in hand_written_arms():
        exact, perturbed = load_arm(name), variant_arms[f"perturbed:{name}"]
        for q in random_configurations(exact, 50, seed=5):
            assert perturbed.branch_of(q) == exact.branch_of(q)


def test_jacobians_match_finite_differences_on_every_arm(variant):
    worst_cs = worst_tr = 0.0
    for q in random_configurations(variant, 25, seed=11):
        d = variant.differential(q)
        fd_cs, fd_tr = finite_difference_jacobians(variant, q)
        scale = max(1.0, float(np.max(np.abs(fd_cs[6]))))
        worst_cs = max(worst_cs, float(np.max(np.abs(d.J_cs - fd_cs))) / scale)
        worst_tr = max(worst_tr, float(np.max(np.abs(d.J_tr - fd_tr))))
    assert worst_cs < 1e-6
    assert worst_tr < 1e-6


def test_evaluator_equals_the_arm_layer_on_every_arm(variant):
    weights = [1.0, 2.0, 3.0, 0.5, 1.5, 2.5, 4.0]
    for space in ("cpsa", "hat"):
        evaluator = variant.evaluator(space)
        for q in random_configurations(variant, 10, seed=8):
            evaluator.update(q, weights)
            d = variant.differential(q)
            J = d.J_cs if space == "cpsa" else d.J_tr
            np.testing.assert_allclose(evaluator.jacobian, np.diag(weights) @ J, atol=1e-12)
            if space == "cpsa":
                c = d.cpsa
                flat = [*c.P_w, *c.O_w.reshape(-1), c.theta_sw]
            else:
                h = d.hat
                flat = [*h.O_s.reshape(-1), h.alpha, *h.O_w.reshape(-1)]
            np.testing.assert_allclose(evaluator.state, flat, atol=1e-12)


def test_tilted_elbow_says_out_of_reach(variant_arms):
    """G1's triangle is tilted 1.9 mm: a fully folded elbow (α = 0) cannot be realised."""
    g1 = variant_arms["g1_right_arm"]
    hat = g1.hat(g1.home)
    folded = type(hat)(hat.r, hat.l, 0.0, hat.f, hat.p)
    with pytest.raises(UnreachableError, match="out of reach: the elbow angle"):
        g1.ik_hat(folded)


def test_out_of_limits_on_a_near_arm_is_told_apart(variant_arms):
    panda = variant_arms["panda_arm"]
    q = panda.home.copy()
    q[3] = panda.upper[3] + 0.3  # the elbow past its limit: realisable only outside them
    with pytest.raises(OutOfLimitsError, match="reachable only outside the joint limits"):
        panda.ik_cpsa(panda.cpsa(q), panda.home)


def test_triangle_angle_and_normal_are_those_of_the_points(variant):
    """α is the angle at E of the triangle S, E, W and l ∝ (W − E) × (E − S), computed from
    the FK points (independent of `elbow`'s closed form, tilted triangles included)."""
    for q in random_configurations(variant, 30, seed=4):
        pose = variant.pose(q)
        a, b = pose.shoulder - pose.elbow, pose.wrist - pose.elbow
        cosine = float(a @ b) / (np.linalg.norm(a) * np.linalg.norm(b))
        assert pose.alpha == pytest.approx(np.arccos(np.clip(cosine, -1, 1)), abs=1e-9)
        normal = np.cross(b, -a)
        np.testing.assert_allclose(pose.l, normal / np.linalg.norm(normal), atol=1e-9)
        assert abs(float(pose.l @ pose.r)) < 1e-12


def test_every_branch_realises_the_state(variant):
    for q in random_configurations(variant, 40, seed=6):
        state = variant.cpsa(q)
        branches = variant.ik_branches(state, q)
        assert branches and len({c.branch for c in branches}) == len(branches)
        for candidate in branches:
            found = variant.cpsa(candidate.q)
            assert np.max(np.abs(found.P_w - state.P_w)) < 1e-10
            assert np.max(np.abs(found.O_w - state.O_w)) < 1e-10
            assert (
                abs(np.remainder(found.theta_sw - state.theta_sw + np.pi, 2 * np.pi) - np.pi) < 1e-9
            )
