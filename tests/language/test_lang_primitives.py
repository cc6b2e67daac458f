"""Basic primitives (eq. 3), combined primitives (eq. 2), the library and complements."""

from collections import Counter

import pytest

from a2ml_tamp.errors import InputError, LanguageRuleError
from a2ml_tamp.language import (
    Axis,
    BasicPrimitive,
    Feature,
    Kind,
    Linear,
    Monotonic,
    Orientation,
    Position,
    Primitive,
    Rotation,
    Space,
    StateVariable,
    Void,
    all_primitives,
    complement,
)
from a2ml_tamp.language.expressions import Name
from tests.language.names import Os, Ow, Pw, th_e, th_sw


def test_the_library_has_the_50_primitives_of_footnote_1() -> None:
    library = all_primitives()
    assert len(library) == 50
    assert len(set(library)) == 50
    # 5 × 2 + 6 × 2 × 2 + 2 × 2 × 2 × 2: by number of variables
    by_size = Counter(len(p.basics) for p in library)
    assert by_size == {1: 5 * 2, 2: 6 * 2 * 2, 3: 2 * 2 * 2 * 2}
    # 13 variable sets: the 5 basic ones of eq. 1 and the 8 combinations of eq. 2
    assert len({p.variables for p in library}) == 13
    assert all(p.space is not None or p.variables == (Ow,) for p in library)
    assert not any(p.is_complete() for p in library)
    assert len({p.signature for p in library}) == 50
    assert {s for p in library for s in p.signature} == {
        (v, k) for v in StateVariable for k in Kind
    }


def test_a_primitive_stays_in_one_space() -> None:
    with pytest.raises(LanguageRuleError, match="only primitives of one space") as caught:
        Primitive.of(BasicPrimitive(Pw, Kind.GOAL), BasicPrimitive(Os, Kind.GOAL))
    assert "eq. 4, lines 9-11" in caught.value.rule


def test_a_primitive_has_distinct_variables_and_one_duration() -> None:
    with pytest.raises(LanguageRuleError, match="twice"):
        Primitive.of(BasicPrimitive(Pw, Kind.GOAL), BasicPrimitive(Pw, Kind.PATH))
    with pytest.raises(LanguageRuleError, match="same T"):
        Primitive.of(
            BasicPrimitive.goal_directed(Pw, duration=2.0),
            BasicPrimitive.held(Ow, duration=3.0),
        )


def test_basics_are_kept_in_the_spaces_order_so_equal_primitives_compare_equal() -> None:
    a = Primitive.of(BasicPrimitive(th_sw, Kind.GOAL), BasicPrimitive(Ow, Kind.PATH))
    b = Primitive.of(BasicPrimitive(Ow, Kind.PATH), BasicPrimitive(th_sw, Kind.GOAL))
    assert a == b and hash(a) == hash(b)
    assert a.variables == (Ow, th_sw) and a.kind is None and a.space is Space.CPSA


@pytest.mark.parametrize(
    ("variable", "feature"),
    [
        (Pw, Linear((0, 0, 1))),
        (Os, Rotation(Axis.R)),
        (Ow, Rotation((0, 0, 1))),
        (th_e, Monotonic()),
    ],
)
def test_each_feature_fits_its_variables(variable: StateVariable, feature: Feature) -> None:
    BasicPrimitive.path_constrained(variable, feature, 0.1, 1.0)
    for other in StateVariable:
        if other not in feature.variables:
            with pytest.raises(LanguageRuleError, match="path of"):
                BasicPrimitive.path_constrained(other, feature, 0.1, 1.0)


def test_a_void_path_has_size_zero() -> None:
    assert BasicPrimitive.path_constrained(th_sw, Void()).size == 0.0
    assert BasicPrimitive.held(Os).is_complete() is False  # T unknown
    assert BasicPrimitive.held(Os, 1.0).is_complete()
    with pytest.raises(InputError, match="S = 0"):
        BasicPrimitive.path_constrained(Pw, Void(), 0.1)
    with pytest.raises(InputError, match="S = 0"):
        BasicPrimitive.path_constrained(Pw, Void(), Name("s"))


def test_goal_and_path_parameters_do_not_mix() -> None:
    with pytest.raises(InputError, match="goal G, not a path"):
        BasicPrimitive(Pw, Kind.GOAL, feature=Void())
    with pytest.raises(InputError, match="not a goal"):
        BasicPrimitive(Pw, Kind.PATH, goal=Position((0, 0, 0)))
    with pytest.raises(InputError, match="positive"):
        BasicPrimitive.goal_directed(Pw, (0, 0, 0), duration=0.0)


def test_the_decomposition_fills_a_duration_in_every_part() -> None:
    mp = Primitive.of(
        BasicPrimitive(Pw, Kind.GOAL, goal=Position((0, 0, 0))), BasicPrimitive.held(Ow)
    )
    timed = mp.with_duration(1.5)
    assert [b.duration for b in timed.basics] == [1.5, 1.5] and timed.is_complete()
    assert StateVariable.THETA_SW.paper_symbol == "θ_sw" and Pw.symbol == "Pw"


def test_goals_are_converted_to_their_value_type() -> None:
    basic = BasicPrimitive.goal_directed(Ow, [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 2.0)
    assert basic.goal == Orientation((1, 0, 0), (0, 1, 0))
    assert basic.is_complete()


def test_linear_direction_only_needs_to_be_non_zero() -> None:
    # sec. 6.2's wrist direction [0.356, 0, 0.935] has norm 1.0005: a direction, not a unit
    assert Linear((0.356, 0.0, 0.935)).direction == (0.356, 0.0, 0.935)
    with pytest.raises(InputError, match="zero"):
        Linear((0, 0, 0))


def test_complement_is_the_rest_of_the_space() -> None:
    assert complement([Os]) == (th_e, Ow)
    assert complement([Pw, Ow]) == (th_sw,)
    assert complement([Ow, Pw, th_sw]) == ()
    assert complement([Ow], Space.CPSA) == (Pw, th_sw)
    assert complement([Ow], Space.HAT) == (Os, th_e)
    with pytest.raises(LanguageRuleError, match="both spaces"):
        complement([Ow])
    with pytest.raises(LanguageRuleError, match="not in HAT"):
        complement([Pw], Space.HAT)
    primitive = Primitive.of(BasicPrimitive(th_e, Kind.GOAL))
    assert complement(primitive) == (Os, Ow)
