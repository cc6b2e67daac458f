"""Value expressions: evaluation with a resolver, and grounding a parsed structure."""

import math

import numpy as np
import pytest

from a2ml_tamp.errors import InputError
from a2ml_tamp.language import (
    MappingResolver,
    Orientation,
    StateVariable,
    evaluate,
    ground,
    parse,
)
from a2ml_tamp.language.expressions import Binary, Name, Number, Parameter, fold


class Box:
    """A scene object with a position, as the TAMP loop's grounding might pass one."""

    def __init__(self, position: list[float]) -> None:
        self.position = np.array(position)


SCENE = MappingResolver(
    parameters={"box": Box([0.4, -0.1, 0.02]), "t": 2.5, "turn": 30.0},
    names={"home": {"Ow": np.eye(3), "Pw": [0.2, -0.3, -0.1]}, "box_a": Box([0.3, 0.2, 0.0])},
    functions={"offset": lambda box, delta: box.position + delta, "deg": math.radians},
)


def test_arithmetic_names_fields_and_functions() -> None:
    expr = parse("Pw^g(G=offset(?box, [0, 0, 0.1]) - box_a.position * 2)").basics[0].goal
    np.testing.assert_allclose(evaluate(expr, SCENE), [0.4 - 0.6, -0.1 - 0.4, 0.12])
    assert evaluate(Binary("/", Parameter("t"), Number(2.0)), SCENE) == 1.25
    field = parse("theta_sw^g(G=home.Pw.z + deg(?turn))").basics[0].goal
    assert evaluate(field, SCENE) == pytest.approx(-0.1 + math.pi / 6)


def test_constant_expressions_are_folded() -> None:
    assert fold(Binary("*", Number(2.0), Number(3.0))) == Number(6.0)
    assert fold(Binary("*", Name("x"), Number(3.0))) == Binary("*", Name("x"), Number(3.0))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("Pw^g(G=?nothing)", "unknown parameter ?nothing"),
        ("Pw^g(G=nowhere)", "unknown name nowhere"),
        ("Pw^g(G=spin(?box))", "unknown function spin"),
        ("Pw^g(G=?box.mass)", "has no field 'mass'"),
        ("Pw^g(G=?t + box_a.position)", "cannot apply '+' to a number and a vector of 3"),
        ("theta_sw^g(G=?t / (?t - ?t))", "division by zero"),
    ],
)
def test_evaluation_errors_are_located(text: str, message: str) -> None:
    expr = parse(text, source="annotation").basics[0].goal
    with pytest.raises(InputError) as caught:
        evaluate(expr, SCENE)
    assert message in caught.value.message
    where = caught.value.location
    assert (where.source, where.column) == ("annotation", text.index("G=") + 3)  # at the value


def test_ground_evaluates_every_expression_and_keeps_the_unknowns() -> None:
    segment = parse(
        "Pw Ow^g(Pw=offset(?box, [0, 0, 0.1]), Ow=home.Ow, T=?t) +Pa Pw Ow^-p(void, T=?t)"
        " +Tr Ow Pw theta_sw^g(T=1)"
    )
    grounded = ground(segment, SCENE)
    first = grounded.segments[0]
    assert first.basic(StateVariable.P_W).goal.xyz == pytest.approx((0.4, -0.1, 0.12))
    assert first.basic(StateVariable.O_W).goal == Orientation((1, 0, 0), (0, 1, 0))
    assert first.duration == 2.5 and first.is_complete()
    assert grounded.segments[1].basic(StateVariable.P_W).goal is None  # unknown stays unknown


def test_ground_validates_the_values_where_they_were_written() -> None:
    with pytest.raises(InputError, match="3 numbers") as caught:
        ground(parse("Pw^g(G=?t)"), SCENE)
    assert caught.value.location.column == 8
    with pytest.raises(InputError, match="positive"):
        ground(parse("Pw^g(T=?t - 3)"), SCENE)
    with pytest.raises(InputError, match="unit"):
        ground(parse("Ow^g(f=[?t, 0, 0], p=[0, 1, 0])"), SCENE)


def test_ground_features_and_constraints() -> None:
    path = parse("{Pw^p(linear, d=box_a.position - ?box.position, S=0.2), soft}")
    grounded = ground(path, SCENE)
    assert grounded.is_complete()
    np.testing.assert_allclose(grounded.primitive.basics[0].feature.direction, [-0.1, 0.3, -0.02])
    goal = ground(parse("{Pw^g(G=home.Pw) // Os^g(r=[1, 0, 0], l=[0, 0, -1])}"), SCENE)
    assert goal.primary.basics[0].goal.xyz == (0.2, -0.3, -0.1)
