"""Segments, actions and tasks (eq. 4, lines 16-18) and the action constraints."""

import pytest

from a2ml_tamp.errors import A2mlError, LanguageRuleError
from a2ml_tamp.language import (
    DEFAULT_OVERLAP_FRACTION,
    Action,
    BasicPrimitive,
    GoalConstraint,
    Kind,
    PathConstraint,
    Primitive,
    Segment,
    Space,
    StateVariable,
    Strength,
    Task,
    Void,
)
from tests.language.names import Os, Ow, Pw, th_e, th_sw


def goal(*variables: StateVariable, duration: float | None = None) -> Primitive:
    return Primitive(tuple(BasicPrimitive.goal_directed(v, duration=duration) for v in variables))


def held(*variables: StateVariable, duration: float | None = None) -> Primitive:
    return Primitive(tuple(BasicPrimitive.held(v, duration) for v in variables))


def segment(duration: float) -> Segment:
    return Segment(goal(Pw, Ow, duration=duration), held(th_sw, duration=duration))


def test_a_segment_is_a_primitive_and_its_complement() -> None:
    ms = Segment(goal(Os), held(th_e, Ow))
    assert ms.space is Space.HAT
    assert [b.variable for b in ms.basics] == [Os, th_e, Ow]
    assert ms.basic(th_e).feature == Void()


def test_a_complete_primitive_is_a_segment_on_its_own() -> None:
    assert Segment(goal(Ow, Pw, th_sw)).space is Space.CPSA


def test_a_segment_must_cover_one_space() -> None:
    with pytest.raises(LanguageRuleError, match="not a complete primitive") as caught:
        Segment(goal(Os), held(th_e))
    assert "eq. 4" in caught.value.rule and "16" in caught.value.rule
    with pytest.raises(LanguageRuleError, match="both give"):
        Segment(goal(Pw, Ow), held(Ow, th_sw))
    with pytest.raises(LanguageRuleError):
        Segment(goal(Os), held(Pw, th_sw))


def test_the_parts_of_a_segment_last_the_same_time() -> None:
    with pytest.raises(LanguageRuleError, match="same T"):
        Segment(goal(Os, duration=1.0), held(th_e, Ow, duration=2.0))
    timed = Segment(goal(Os), held(th_e, Ow)).with_duration(2.0)
    assert {b.duration for b in timed.basics} == {2.0}


def test_holding_the_rest_gives_types_I_to_III_their_segments() -> None:
    ms = Segment.holding_rest(goal(Ow, duration=2.0), Space.HAT)
    assert ms.complement == held(Os, th_e, duration=2.0)
    assert Segment.holding_rest(goal(Ow, Pw, th_sw)).complement is None


def test_default_overlap_is_a_fifth_of_the_shorter_neighbour() -> None:
    action = Action.of(segment(2.0), segment(1.0), segment(3.0))
    assert action.overlap(0) == pytest.approx(DEFAULT_OVERLAP_FRACTION * 1.0)
    assert action.overlap(1) == pytest.approx(0.2)
    # starts: 0; 2 − 0.2 = 1.8; 1.8 + 1 − 0.2 = 2.6; ends 2, 2.8, 5.6
    times = [t for pair in action.segment_times() for t in pair]
    assert times == pytest.approx([0.0, 2.0, 1.8, 2.8, 2.6, 5.6])
    assert action.duration == pytest.approx(5.6)


def test_explicit_overlaps_must_fit_inside_the_neighbours() -> None:
    Action.of(segment(2.0), segment(1.0), overlaps=[1.0])
    with pytest.raises(LanguageRuleError, match="longer than segment 2"):
        Action.of(segment(2.0), segment(1.0), overlaps=[1.5])
    # the middle segment cannot be overlapped by both neighbours for more than its own T
    with pytest.raises(LanguageRuleError, match="both neighbours"):
        Action.of(segment(2.0), segment(1.0), segment(2.0), overlaps=[0.6, 0.6])
    with pytest.raises(A2mlError, match="transitions"):
        Action.of(segment(1.0), segment(1.0), overlaps=[0.1, 0.1])


def test_an_action_with_unknown_durations_has_no_times_yet() -> None:
    action = Action.of(Segment(goal(Os), held(th_e, Ow)), Segment(goal(Os), held(th_e, Ow)))
    with pytest.raises(A2mlError, match="T"):
        action.segment_times()


def test_actions_of_a_task_follow_each_other() -> None:
    task = Task.of(Action.of(segment(2.0)), Action.of(segment(1.0), segment(1.0), overlaps=[0.5]))
    times = [t for pair in task.action_times() for t in pair]
    assert times == pytest.approx([0.0, 2.0, 2.0, 3.5])


def test_goal_constraints_are_goals_in_different_spaces() -> None:
    g1, g2 = goal(Pw, Ow), goal(Os)
    gc = GoalConstraint(g1, g2)
    assert gc.goals == (g1, g2) and not gc.is_void and not gc.is_complete()
    assert GoalConstraint().is_void
    with pytest.raises(LanguageRuleError, match="different spaces"):
        GoalConstraint(goal(Pw), goal(Ow))
    with pytest.raises(LanguageRuleError, match="goal-directed"):
        GoalConstraint(held(Pw))
    with pytest.raises(LanguageRuleError, match="G1"):
        GoalConstraint(None, g2)


def test_path_constraints() -> None:
    path = Primitive.of(BasicPrimitive(Os, Kind.PATH, feature=Void()))
    assert PathConstraint(path, Strength.HARD).is_complete()
    assert PathConstraint().is_void
    with pytest.raises(LanguageRuleError, match="path-constrained"):
        PathConstraint(goal(Os))
    with pytest.raises(LanguageRuleError, match="neither hard nor soft"):
        PathConstraint(None, Strength.SOFT)
