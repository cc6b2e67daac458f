"""Action types I–VII (fig. 3): table lookup, refusals, segments per type, Opt1 / Opt2."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.decompose.decomposition import decompose
from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.language import GoalConstraint, Kind, PathConstraint, StateVariable, parse
from a2ml_tamp.language.features import Void
from a2ml_tamp.motion.action_types import ActionType, classify

G1 = "Pw Ow^g(Pw=[0.27,-0.10,0.05], Ow=(f=[1,0,0], p=[0,1,0]))"
G2 = "Os^g(Os=(r=[0.70710678,-0.70710678,0], l=[0,0,-1]))"
LINE = "{Pw^p(linear, d=[0,0,1]) +Pa Ow theta_sw^p(void), 0.05}"


def gc(text: str) -> GoalConstraint:
    return GoalConstraint() if text == "void" else parse(text, start="goal_constraint")


def pc(text: str) -> PathConstraint:
    return PathConstraint() if text == "void" else parse(text, start="path_constraint")


TABLE = [
    ("void", LINE, ActionType.I),
    ("{" + G1 + "}", "void", ActionType.II),
    ("{" + G1 + " // " + G2 + "}", "void", ActionType.III),
    ("{" + G1 + "}", "{Os theta_e^p(Os=(rotation, axis=-z_b), theta_e=void), hard}", ActionType.IV),
    ("{" + G1 + "}", "{Os^p(rotation, axis=l), soft}", ActionType.V),
    ("{" + G1 + " // " + G2 + "}", "{Os^p(rotation, axis=r), hard}", ActionType.VI),
    ("{" + G1 + " // " + G2 + "}", "{Os^p(rotation, axis=r), soft}", ActionType.VII),
]


@pytest.mark.parametrize(("goal", "path", "expected"), TABLE)
def test_table_lookup(goal, path, expected):
    assert classify(gc(goal), pc(path)).type is expected


def test_combinations_that_are_no_action_type():
    with pytest.raises(LanguageRuleError, match="both void"):
        classify(GoalConstraint(), PathConstraint())
    # a goal and a path sharing a variable of one space (footnote 3)
    with pytest.raises(LanguageRuleError, match="both constrain"):
        classify(gc("{Pw^g(G=[0.2,0,0])}"), pc("{Pw^p(linear, d=[1,0,0]), hard}"))
    # VI/VII with the path in G1's space
    with pytest.raises(LanguageRuleError, match="other space"):
        classify(gc("{" + G1 + " // " + G2 + "}"), pc("{theta_sw^p(monotonic), soft}"))
    # footnote 3: a goal and a path of one space, different variables: one segment, type II
    merged = classify(gc("{Pw^g(G=[0.2,0,-0.1])}"), pc("{theta_sw^p(monotonic, S=0.2), hard}"))
    assert merged.type is ActionType.II and merged.same_space_path


def _signature(segment):
    return [(b.variable.symbol, b.kind.value, isinstance(b.feature, Void)) for b in segment.basics]


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["coman_right_arm", "centauro_right_arm"])
def test_segments_of_every_type(robot):
    arm = load_arm(robot)
    shapes = {}
    for goal, path, expected in TABLE:
        d = decompose(arm, gc(goal), pc(path), arm.home)
        assert d.type is expected
        shapes[expected] = d
        assert d.feasible or expected in (ActionType.VII,), (expected, d.reasons)
    assert len(shapes[ActionType.I].segments) == 1
    assert len(shapes[ActionType.II].segments) == 1
    assert len(shapes[ActionType.III].segments) == 2
    assert len(shapes[ActionType.IV].segments) == 1
    assert len(shapes[ActionType.V].segments) == 2
    assert len(shapes[ActionType.VI].segments) == 1
    iii = shapes[ActionType.III].segments
    # MS1 = G1^g +Pa G1⁻^p(void); MS2 = G1^p(void) +Pa G1⁻^g(G3): θ_sw is the complement here
    assert iii[0].complement.basics[0].variable is StateVariable.THETA_SW
    assert isinstance(iii[0].complement.basics[0].feature, Void)
    assert all(isinstance(b.feature, Void) for b in iii[1].primitive.basics)
    assert iii[1].complement.basics[0].kind is Kind.GOAL
    iv = shapes[ActionType.IV].segments[0]
    assert iv.space.name == "HAT" and iv.complement.kind is Kind.GOAL  # MS1 = P2^p +Pa P2⁻^g(G3)


def test_eq12_structure_of_type_vii_on_centauro():
    arm = load_arm("centauro_right_arm")
    d = decompose(
        arm, gc("{" + G1 + " // " + G2 + "}"), pc("{Os^p(rotation, axis=r), soft}"), arm.home
    )
    assert d.type is ActionType.VII and d.feasible, d.reasons
    ms1, ms2, ms3 = d.segments
    assert [b.variable for b in ms1.primitive.basics] == [StateVariable.O_S]
    assert {b.variable for b in ms1.complement.basics} == {StateVariable.THETA_E, StateVariable.O_W}
    assert all(b.kind is Kind.GOAL for b in ms1.complement.basics)
    assert {b.variable for b in ms2.primitive.basics} == {StateVariable.P_W, StateVariable.O_W}
    assert all(isinstance(b.feature, Void) for b in ms2.complement.basics)
    assert all(isinstance(b.feature, Void) for b in ms3.primitive.basics)
    assert ms3.complement.basics[0].variable is StateVariable.THETA_SW
    opt1, opt2 = d.optimisations[:2]
    assert opt1.name == "Opt1" and opt2.name == "Opt2"
    # Opt2's configuration lies on the path: O_s is the start's O_s turned about r by S
    start = arm.hat(arm.home)
    end = arm.hat(opt2.q)
    r = start.r
    K = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    S = opt2.size
    turned = (np.eye(3) + math.sin(S) * K + (1 - math.cos(S)) * K @ K) @ start.O_s
    np.testing.assert_allclose(end.O_s, turned, atol=1e-6)


def test_opt1_realises_g1_and_reports_the_residual_of_g2():
    arm = load_arm("coman_right_arm")
    d = decompose(arm, gc("{" + G1 + " // " + G2 + "}"), pc("void"), arm.home)
    opt1 = d.optimisations[0]
    assert opt1.feasible and arm.within_limits(opt1.q)
    state = arm.cpsa(opt1.q)
    np.testing.assert_allclose(state.P_w, [0.27, -0.10, 0.05], atol=1e-9)
    np.testing.assert_allclose(state.O_w[:, 0], [1, 0, 0], atol=1e-9)
    # the unconstrained optimum of eq. 13 is θ_sw ≈ 89° (18.8° from G2); within COMAN's
    # joint limits the feasible θ_sw for G1 end near 81°: the optimum sits on that boundary
    theta = math.degrees(state.theta_sw)
    assert 55.0 < theta < 90.0
    assert d.approached_only and opt1.residuals["Os"] > math.radians(18.0)


def test_a_configuration_search_keeps_theta_e_in_its_domain() -> None:
    """θ_e beyond π is the reflected triangle to the IK, but a goal value outside (0, π] is
    refused by the executor: the searches treat it as infeasible (Centauro's transfer of
    shelf_pick_place/swap got θ_e 3.898 rad from Opt2 on every seed, and was refused)."""
    from a2ml_tamp.decompose.optimizers import ConfigurationSearch
    from a2ml_tamp.language import Space
    from a2ml_tamp.motion.state_values import state_values

    arm = load_arm("centauro_right_arm")
    q = np.array([0.2, -0.8, 0.3, -1.2, 0.1, 0.3, 0.2])
    values = state_values(arm, q)
    hat = {v: values[v] for v in (StateVariable.O_S, StateVariable.THETA_E, StateVariable.O_W)}
    search = ConfigurationSearch(arm, None, 0.0, q)
    found, infeasibility = search.configuration(Space.HAT, hat)
    assert found is not None and infeasibility == 0.0
    reflected = {**hat, StateVariable.THETA_E: 2 * math.pi - float(hat[StateVariable.THETA_E])}
    assert search.configuration(Space.HAT, reflected) == (None, 2.0)


def test_a_configuration_search_on_a_branch_takes_only_that_branch() -> None:
    """With `branch`, the search answers the solution on that IK branch, or none."""
    from a2ml_tamp.decompose.optimizers import ConfigurationSearch
    from a2ml_tamp.language import Space
    from a2ml_tamp.motion.state_values import state_values

    arm = load_arm("centauro_right_arm")
    q = np.array([0.544, -0.971, -1.973, -2.328, 0.626, 0.322, -0.399])  # branch (0, 1, 1)
    values = state_values(arm, q)
    cpsa = {v: values[v] for v in (StateVariable.P_W, StateVariable.O_W, StateVariable.THETA_SW)}
    others = [c for c in arm.ik_branches(arm.cpsa(q), q) if c.branch != arm.branch_of(q)]
    assert others  # the other shoulder branch realises the same state
    on_its_own = ConfigurationSearch(arm, None, 0.0, others[0].q)
    assert np.allclose(on_its_own.configuration(Space.CPSA, cpsa)[0], others[0].q)
    on_the_start = ConfigurationSearch(arm, None, 0.0, others[0].q, branch=arm.branch_of(q))
    found, _ = on_the_start.configuration(Space.CPSA, cpsa)
    assert found is not None and np.allclose(found, q, atol=1e-6)
    on_the_start.branch = (1, 1, 1)  # an elbow branch this state has not
    assert on_the_start.configuration(Space.CPSA, cpsa) == (None, 1.0)
