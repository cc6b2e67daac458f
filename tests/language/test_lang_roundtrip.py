"""parse(to_text(x)) == x for random primitives, segments, actions, tasks and constraints.

The generated values cover every kind of parameter: unknown (None), numbers (negative, tiny,
huge, -0.0), orientations from random quaternions, and value expressions.
"""

import re

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.language import (
    Action,
    Axis,
    BasicPrimitive,
    GoalConstraint,
    Kind,
    Linear,
    Monotonic,
    Orientation,
    PathConstraint,
    Position,
    Primitive,
    Rotation,
    Segment,
    Space,
    StateVariable,
    Strength,
    Task,
    ValueKind,
    Void,
    complete_variables,
    parse,
    to_text,
)
from a2ml_tamp.language.expressions import (
    Binary,
    Call,
    Field,
    Name,
    Negate,
    Number,
    OrientationExpr,
    Parameter,
    Vector,
)

RESERVED = {
    "sin", "cos", "tan", "asin", "acos", "atan2", "sqrt", "norm", "unit", "cross", "dot",
    "r", "l", "z_b", "void", "linear", "rotation", "monotonic", "hard", "soft",
}  # fmt: skip


def _free(name: str) -> bool:
    return name not in RESERVED and not re.fullmatch(r"[GPSTt]\d*|theta.*", name)


finite = st.floats(allow_nan=False, allow_infinity=False)
positive = st.floats(min_value=0.0, exclude_min=True, allow_infinity=False)
names = st.from_regex(r"[a-z][a-z0-9_]{0,5}(-[a-z][a-z0-9]{0,3})?", fullmatch=True).filter(_free)
numbers = finite.map(Number)

# expressions that are not constant (constant ones are folded to their value by the parser)
scalar_exprs = st.recursive(
    st.one_of(names.map(Name), names.map(Parameter)),
    lambda inner: st.one_of(
        st.builds(Field, inner, names),
        st.builds(Call, names, st.lists(st.one_of(inner, numbers), max_size=3).map(tuple)),
        st.builds(Negate, inner),
        st.builds(Binary, st.sampled_from("+-*/"), inner, st.one_of(inner, numbers)),
        st.builds(Binary, st.sampled_from("+-*"), numbers, inner),
    ),
    max_leaves=5,
)


@st.composite
def vectors(draw: st.DrawFn, size: int = 3) -> Vector:
    """A vector written with at least one expression in it."""
    items = draw(st.lists(numbers, min_size=size, max_size=size))
    items[draw(st.integers(0, size - 1))] = draw(scalar_exprs)
    return Vector(tuple(items))


# names, fields and calls: only evaluation can tell a number from a vector (`0 + a` is a number)
opaque_exprs = st.recursive(
    st.one_of(names.map(Name), names.map(Parameter)),
    lambda inner: st.one_of(
        st.builds(Field, inner, names),
        st.builds(Call, names, st.lists(st.one_of(inner, numbers), max_size=3).map(tuple)),
    ),
    max_leaves=4,
)
vector_exprs = st.one_of(opaque_exprs, vectors())
nonzero3 = st.tuples(finite, finite, finite).filter(any)
orientations = (
    st.tuples(finite, finite, finite, finite)
    .filter(lambda q: 1e-6 < sum(c * c for c in q) < 1e300)
    .map(Orientation.from_quaternion)
)


@st.composite
def orientation_exprs(draw: st.DrawFn, variable: StateVariable) -> OrientationExpr:
    way = draw(st.sampled_from(["axes", "rpy", "quat_xyzw"]))
    if way == "axes":
        first, second = ("f", "p") if variable is StateVariable.O_W else ("r", "l")
        return OrientationExpr(((first, draw(vectors())), (second, draw(vector_exprs))))
    return OrientationExpr(((way, draw(vectors(3 if way == "rpy" else 4))),))


@st.composite
def goals(draw: st.DrawFn, variable: StateVariable) -> object:
    kind = variable.value_kind
    if kind is ValueKind.VECTOR3:
        known = st.tuples(finite, finite, finite).map(Position)
        return draw(st.one_of(st.none(), known, vector_exprs))
    if kind is ValueKind.ROTATION:
        return draw(st.one_of(st.none(), orientations, orientation_exprs(variable), opaque_exprs))
    return draw(st.one_of(st.none(), finite, scalar_exprs))


@st.composite
def features(draw: st.DrawFn, variable: StateVariable) -> object:
    options = [st.none(), st.just(Void())]
    if variable is StateVariable.P_W:
        options.append(st.one_of(nonzero3, vector_exprs).map(Linear))
    if variable in (StateVariable.O_S, StateVariable.O_W):
        axes = st.one_of(st.sampled_from(list(Axis)), nonzero3, vector_exprs)
        options.append(axes.map(Rotation))
    if variable in (StateVariable.THETA_SW, StateVariable.THETA_E):
        options.append(st.just(Monotonic()))
    return draw(st.one_of(options))


durations = st.one_of(st.none(), positive, scalar_exprs)


@st.composite
def basics(
    draw: st.DrawFn, variable: StateVariable, kind: Kind, duration: object
) -> BasicPrimitive:
    if kind is Kind.GOAL:
        return BasicPrimitive(variable, kind, goal=draw(goals(variable)), duration=duration)
    feature = draw(features(variable))
    size = 0.0 if isinstance(feature, Void) else draw(st.one_of(st.none(), finite, scalar_exprs))
    return BasicPrimitive(variable, kind, feature=feature, size=size, duration=duration)


@st.composite
def primitive_of(
    draw: st.DrawFn,
    variables: tuple[StateVariable, ...],
    duration: object,
    kind: Kind | None = None,
) -> Primitive:
    parts = []
    for variable in variables:
        chosen = kind if kind is not None else draw(st.sampled_from(list(Kind)))
        parts.append(draw(basics(variable, chosen, duration)))
    return Primitive(tuple(parts))


@st.composite
def subsets(draw: st.DrawFn, space: Space) -> tuple[StateVariable, ...]:
    chosen = draw(st.lists(st.sampled_from(complete_variables(space)), min_size=1, unique=True))
    return tuple(chosen)


@st.composite
def primitives(draw: st.DrawFn, kind: Kind | None = None) -> Primitive:
    variables = draw(subsets(draw(st.sampled_from(list(Space)))))
    return draw(primitive_of(variables, draw(durations), kind))


@st.composite
def segments(draw: st.DrawFn, duration: object = None) -> Segment:
    space = draw(st.sampled_from(list(Space)))
    mp_variables = draw(subsets(space))
    rest = tuple(v for v in complete_variables(space) if v not in mp_variables)
    duration = draw(durations) if duration is None else duration
    mp = draw(primitive_of(mp_variables, duration))
    uniform = draw(st.one_of(st.none(), st.sampled_from(list(Kind))))
    complement = draw(primitive_of(rest, duration, uniform)) if rest else None
    return Segment(mp, complement)


@st.composite
def actions(draw: st.DrawFn) -> Action:
    parts = draw(st.lists(segments(), min_size=1, max_size=3))
    overlaps = draw(
        st.lists(
            st.one_of(st.none(), st.floats(0.0, 1e3)),
            min_size=len(parts) - 1,
            max_size=len(parts) - 1,
        )
    )
    try:
        return Action(tuple(parts), tuple(overlaps))
    except LanguageRuleError:
        assume(False)
        raise


tasks = st.lists(actions(), min_size=1, max_size=3).map(lambda a: Task(tuple(a)))


@st.composite
def goal_constraints(draw: st.DrawFn) -> GoalConstraint:
    count = draw(st.integers(0, 2))
    goals_ = [draw(primitives(Kind.GOAL)) for _ in range(count)]
    try:
        return GoalConstraint(*goals_)
    except LanguageRuleError:
        assume(False)
        raise


path_constraints = st.one_of(
    st.just(PathConstraint()),
    st.builds(
        PathConstraint, primitives(Kind.PATH), st.one_of(st.none(), st.sampled_from(Strength))
    ),
)


def round_trip(value: object, start: str) -> None:
    text = to_text(value)
    again = parse(text, start=start)
    assert again == value, text
    assert to_text(again) == text  # bit-exact: -0.0, 5e-324 and 1e308 print the same again


@pytest.mark.slow
@settings(max_examples=200, deadline=None)
@given(primitives())
def test_primitives_round_trip(primitive: Primitive) -> None:
    round_trip(primitive, "primitive")
    round_trip(primitive, "auto")  # one term, or one group: always a primitive


@pytest.mark.slow
@settings(max_examples=200, deadline=None)
@given(segments())
def test_segments_round_trip(segment: Segment) -> None:
    round_trip(segment, "segment")


@pytest.mark.slow
@settings(max_examples=75, deadline=None)
@given(actions())
def test_actions_round_trip(action: Action) -> None:
    round_trip(action, "action")


@pytest.mark.slow
@settings(max_examples=40, deadline=None)
@given(tasks)
def test_tasks_round_trip(task: Task) -> None:
    round_trip(task, "task")


@pytest.mark.slow
@settings(max_examples=150, deadline=None)
@given(goal_constraints(), path_constraints)
def test_constraints_round_trip(goal: GoalConstraint, path: PathConstraint) -> None:
    round_trip(goal, "goal_constraint")
    round_trip(path, "path_constraint")
