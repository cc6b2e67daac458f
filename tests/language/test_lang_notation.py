"""The notation: the forms the parser reads, eq. 12 verbatim, the normal form, located errors."""

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from a2ml_tamp.errors import A2mlError, A2mlSyntaxError, InputError
from a2ml_tamp.language import (
    Action,
    Axis,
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
    Strength,
    Task,
    Void,
    parse,
    parse_file,
    to_text,
)
from a2ml_tamp.language.expressions import Call, Field, Name, Parameter
from tests.language.names import Os, Ow, Pw, th_e, th_sw

# eq. 12 with the symbols of the paper (its parameters unknown), ASCII transliteration
EQ12_SYMBOLS = """
MS1 = Os^p(t1, P3, S3, T1), '+Pa', Os^-g(t1, G5, T1)
MS2 = PwOw^g(t2, G1, T2), '+Pa', PwOw^-p(t2, void, 0, T2)
MS3 = PwOw^p(t3, void, 0, T3), '+Pa', PwOw^-g(t3, G4, T3)
A_VII = MS1, '+Tr', MS2, '+Tr', MS3
"""

# eq. 12 with the numbers of sec. 6.3, action (a): G1 = wrist at [0.27, -0.10, 0.05] m, f
# forward, p leftward; Opt1 gives G4 = θ_sw 63.2°; Opt2 gives S3 = 24.7° about r and G5 =
# θ_e 158.5° with O_w at roll -15.5°, pitch -11.5°, yaw -104.6°. T1..T3 are our choice.
EQ12_NUMBERS = """
# eq. 12, sec. 6.3 (a)
MS1 = Os^p(t1, {rotation, r}, 24.7deg, 2.0), '+Pa',
      Os^-g(t1, (theta_e=158.5deg, Ow=(rpy=[-15.5deg, -11.5deg, -104.6deg])), 2.0)
MS2 = PwOw^g(t2, (Pw=[0.27, -0.10, 0.05], Ow=(f=[1, 0, 0], p=[0, 1, 0])), 1.5), '+Pa',
      PwOw^-p(t2, void, 0, 1.5)
MS3 = PwOw^p(t3, void, 0, 1.0), '+Pa', PwOw^-g(t3, 63.2deg, 1.0)
A_VII = MS1, '+Tr', MS2, '+Tr', MS3
"""


def test_the_suggested_basic_forms() -> None:
    linear = parse("Pw^p(linear, d=[0,0,1], S=0.2, T=2.0)")
    assert linear == Primitive.of(
        Primitive.of().basics[0]
        if False
        else parse("Pw^p(t, {linear, [0, 0, 1]}, 0.2, 2)").basics[0]
    )
    basic = linear.basics[0]
    assert (basic.feature, basic.size, basic.duration) == (Linear((0, 0, 1)), 0.2, 2.0)
    assert parse("theta_sw^g(G=1.1, T=2)").basics[0].goal == 1.1
    ow = parse("Ow^g(f=[1,0,0], p=[0,1,0], T=2)").basics[0]
    assert ow.goal == Orientation((1, 0, 0), (0, 1, 0))
    os_ = parse("Os^p(rotation, axis=r, S=0.43, T=2)").basics[0]
    assert os_.feature == Rotation(Axis.R) and os_.size == 0.43
    void = parse("theta_e^p(void)").basics[0]
    assert (void.feature, void.size, void.duration) == (Void(), 0.0, None)


def test_a_combined_goal_and_a_mix_of_kinds() -> None:
    both = parse("Pw Ow^g(Pw=[0.27,-0.1,0.05], Ow=(f=[1,0,0], p=[0,1,0]), T=2)")
    assert both.variables == (Ow, Pw) and both.kind is Kind.GOAL and both.duration == 2.0
    assert both.basic(Pw).goal == Position((0.27, -0.1, 0.05))
    mixed = parse("Pw^p(linear, d=[1, 0, 0], S=0.1) +Pa theta_sw^g(G=1)")
    assert isinstance(mixed, Primitive) and mixed.kind is None
    assert to_text(mixed) == "(theta_sw^g(G=1) +Pa Pw^p(linear, d=[1, 0, 0], S=0.1))"


def test_one_path_per_variable() -> None:
    # A5 of sec. 6.4: shoulder still, elbow and wrist turning about l
    text = "Os theta_e Ow^p(Os=void, theta_e=(monotonic, S=0.5), Ow=(rotation, axis=l, S=0.5), T=2)"
    mp = parse(text)
    assert mp.basic(Os).feature == Void()
    assert (mp.basic(th_e).feature, mp.basic(th_e).size) == (Monotonic(), 0.5)
    assert mp.basic(Ow).feature == Rotation(Axis.L)
    assert to_text(mp) == text


def test_eq_12_verbatim_with_the_papers_symbols() -> None:
    action = parse(EQ12_SYMBOLS)
    assert isinstance(action, Action) and len(action.segments) == 3
    ms1, ms2, ms3 = action.segments
    assert ms1.space is Space.HAT and ms1.primitive.variables == (Os,)
    assert ms1.complement.variables == (th_e, Ow) and ms1.complement.kind is Kind.GOAL
    assert ms2.primitive.variables == (Ow, Pw) and ms2.complement.basics[0].feature == Void()
    assert ms3.complement.variables == (th_sw,)
    assert not action.is_complete()  # P3, S3, G1, G4, G5, T1-T3 are unknown
    assert to_text(action) == (
        "Os^p +Pa Os^-g\n  +Tr Ow Pw^g +Pa Ow Pw^-p(void)\n  +Tr Ow Pw^p(void) +Pa Ow Pw^-g"
    )


def test_eq_12_with_the_numbers_of_section_6_3() -> None:
    action = parse(EQ12_NUMBERS)
    assert isinstance(action, Action) and action.is_complete()
    ms1, ms2, ms3 = action.segments
    shoulder = ms1.basic(Os)
    assert shoulder.feature == Rotation(Axis.R)
    assert shoulder.size == pytest.approx(math.radians(24.7))
    assert ms1.basic(th_e).goal == pytest.approx(math.radians(158.5))
    rpy = [math.radians(a) for a in (-15.5, -11.5, -104.6)]
    assert ms1.basic(Ow).goal == Orientation.from_rpy(*rpy)
    assert ms2.basic(Pw).goal == Position((0.27, -0.10, 0.05))
    assert ms2.basic(th_sw).feature == Void()
    assert ms3.basic(th_sw).goal == pytest.approx(math.radians(63.2))
    # default overlaps: 20 % of the shorter neighbour (0.3 s, then 0.2 s)
    times = [t for pair in action.segment_times() for t in pair]
    assert times == pytest.approx([0.0, 2.0, 1.7, 3.2, 3.0, 4.0])
    assert parse(to_text(action), start="action") == action


def test_the_papers_own_spelling() -> None:
    paper = "O_s^p(t_1, P_3, S_3, T_1), '+Pa', O_s^{-g}(t_1, G_5, T_1)"
    unicode = "Oₛ^p(t₁, P₃, S₃, T₁) +Pa Oₛ⁻ᵍ(t₁, G₅, T₁)"
    ascii_ = "Os^p +Pa theta_e Ow^g"
    assert parse(paper) == parse(unicode) == parse(ascii_)
    assert parse("P_wO_wθ_sw^g") == parse("Ow Pw theta_sw^g") == parse("θ_sw O_w P_w ^g")


def test_the_explicit_complement_of_eq_4_line_14() -> None:
    assert parse("(Ow Pw theta_sw -Pa Pw)^p(void, T=1)") == parse("Ow theta_sw^p(void, T=1)")
    segment = parse("Pw^g(G=[0.3, 0, 0], T=1) +Pa (O_wP_wθ_sw -Pa P_w)^p(void, T=1)")
    assert segment == parse("Pw^g(G=[0.3, 0, 0], T=1) +Pa Pw^-p(void, T=1)")
    with pytest.raises(InputError, match="complete primitive"):
        parse("(Ow Pw -Pa Pw)^p")


def test_a_complement_of_the_wrist_orientation_names_its_space() -> None:
    cpsa = parse("Ow^g(G=home.Ow) +Pa Ow^-p[CPSA](void)")
    hat = parse("Ow^g(G=home.Ow) +Pa Ow^-p[HAT](void)")
    assert cpsa.space is Space.CPSA and hat.space is Space.HAT
    assert to_text(hat) == "Ow^g(G=home.Ow) +Pa Os theta_e^p(void)"
    with pytest.raises(InputError, match="both spaces"):
        parse("Ow^-g")


def test_a_complete_primitive_is_a_segment_when_asked() -> None:
    text = "Ow Pw theta_sw^g(T=2)"
    assert isinstance(parse(text), Primitive)
    assert parse(text, start="segment") == Segment(parse(text))
    assert isinstance(parse(text, start="task"), Task)
    with pytest.raises(InputError, match="not a complete primitive"):
        parse("Ow Pw^g", start="segment")


def test_connections_and_their_overlaps() -> None:
    task = parse(
        "Os^g(T=2) +Pa Os^-p(void, T=2) +Tr(0.5) Ow Pw theta_sw^g(T=1)"
        " +Se Ow Pw theta_sw^p(void, T=3)"
    )
    assert isinstance(task, Task) and len(task.actions) == 2
    assert task.actions[0].overlaps == (0.5,)
    assert task.action_times()[1] == pytest.approx((2.5, 5.5))


def test_definitions_splice_into_actions_and_tasks() -> None:
    text = """
    reach = Ow Pw theta_sw^g(T=1);
    hold := Ow Pw theta_sw^p(void, T=1);
    A1 = reach +Tr hold
    A1 +Tr reach +Se A1
    """
    task = parse(text)
    assert [len(a.segments) for a in task.actions] == [3, 2]
    with pytest.raises(InputError, match="not defined"):
        parse("reach +Tr hold")
    with pytest.raises(InputError, match="defined twice"):
        parse("a = Os^g; a = Ow^g")
    with pytest.raises(InputError, match="word of the notation"):
        parse("Pw = Os^g")


def test_goal_and_path_constraints() -> None:
    gc = parse("{Pw Ow^g(Pw=[0.27, -0.1, 0.05]) // Os^g(r=[0.6, -0.8, 0], l=[0, 0, -1])}")
    assert isinstance(gc, GoalConstraint) and gc.secondary.variables == (Os,)
    pc = parse("{Os theta_e^p(Os=(rotation, axis=-z_b), theta_e=void), 'hard'}")
    assert isinstance(pc, PathConstraint) and pc.strength is Strength.HARD
    assert pc.primitive.basic(Os).feature == Rotation(Axis.MINUS_Z_B)
    soft = parse("{Os^p(rotation, axis=l), soft}")
    assert soft.strength is Strength.SOFT and soft.primitive.basics[0].size is None
    # type I writes {P, S}: S is the size of P's moving part
    type_i = parse("{Pw^p(linear, d=[0, 1, 0]), 0.3}")
    assert type_i == PathConstraint(parse("Pw^p(linear, d=[0, 1, 0], S=0.3)"))
    assert parse("void", start="goal_constraint") == GoalConstraint()
    assert parse("{'void'}", start="path_constraint") == PathConstraint()
    with pytest.raises(InputError, match="'void' alone"):
        parse("void")
    with pytest.raises(InputError, match="expected a goal constraint"):
        parse("{Os^p(void)}", start="goal_constraint")


def test_degrees_comments_and_expressions() -> None:
    mp = parse("theta_sw^g(G=90deg, T=1)  # a quarter turn\n")
    assert mp.basics[0].goal == pytest.approx(math.pi / 2)
    assert parse("theta_sw^g(G=90°)") == parse("theta_sw^g(G=90deg)")
    # constant expressions are folded into their value
    r = parse("Os^g(r=[cos(45deg), -sin(45deg), 0], l=[0, 0, -1])").basics[0].goal
    assert r.x == pytest.approx((math.sqrt(0.5), -math.sqrt(0.5), 0.0))
    assert parse("Pw^g(G=[0.1, 0, 0] * 2 + [0, 0.1, 0])").basics[0].goal == Position((0.2, 0.1, 0))
    # the others stay expressions, printed back as written
    pw = parse("Pw^g(G=offset(?box, [0, 0, 0.1]) + 2 * box_a.position, T=?t)").basics[0]
    assert isinstance(pw.goal.left, Call) and pw.goal.left.args[0] == Parameter("box")
    assert pw.goal.right.right == Field(Name("box_a"), "position")
    assert to_text(pw) == "Pw^g(G=offset(?box, [0, 0, 0.1]) + 2 * box_a.position, T=?t)"
    assert not pw.is_complete()


def test_the_normal_form_drops_what_is_unknown_and_keeps_the_rest() -> None:
    assert to_text(parse("Os^p(t1, P3, S3, T1)")) == "Os^p"
    assert to_text(parse("Os^p(t1, {rotation, r}, S3, T1)")) == "Os^p(rotation, axis=r)"
    assert to_text(parse("Pw^g(G=[0.0, -0.0, 1e-300])")) == "Pw^g(G=[0, -0.0, 1e-300])"
    assert to_text(parse("Ow theta_sw^p(void, T=2)")) == "Ow theta_sw^p(void, T=2)"


def test_parse_file(tmp_path) -> None:
    path = tmp_path / "eq12.a2ml"
    path.write_text(EQ12_NUMBERS, encoding="utf-8")
    assert parse_file(path) == parse(EQ12_NUMBERS)
    path.write_text("Pw^g(\n  G=[1, 2])", encoding="utf-8")
    with pytest.raises(InputError) as caught:
        parse_file(path)
    assert str(caught.value).startswith(f"{path}:2:5: ")
    with pytest.raises(InputError, match="cannot read"):
        parse_file(tmp_path / "missing.a2ml")


@pytest.mark.parametrize(
    ("text", "line", "column", "expected"),
    [
        ("Pw^g(G=[0, 0, 0], T=2", 1, 22, ("')'", "','")),
        ("Pw^g(G=[0, 0, 0]) +Pa", 1, 22, ("a primitive such as Pw^g",)),
        ("Pw^g(G=[0, 0, 0])\n  +Pa Ow^p(void) @", 2, 18, ("'+Pa'", "'+Tr'", "'+Se'")),
        ("Pw^g(G=[0, 0, 0]) Ow^g", 1, 19, ("the end of the text",)),
        ("Pw^g(G=)", 1, 8, ("a number", "a parameter such as ?box")),
    ],
)
def test_syntax_errors_say_where_and_what_was_expected(
    text: str, line: int, column: int, expected: tuple[str, ...]
) -> None:
    with pytest.raises(A2mlSyntaxError) as caught:
        parse(text, source="task.a2ml")
    error = caught.value
    assert (error.location.source, error.location.line, error.location.column) == (
        "task.a2ml",
        line,
        column,
    )
    for word in expected:
        assert word in error.expected
    assert not any(name.isupper() and "_" not in name for name in error.expected)


@pytest.mark.parametrize(
    ("text", "column", "message"),
    [
        ("Pw^p(rotation, axis=r)", 1, "a 'rotation' path is a path of Os, Ow, not of Pw"),
        ("Pw Os^g", 1, "only primitives of one space combine in parallel"),
        ("Pw^g(G=[1, 2], T=2)", 8, "vector of 3 numbers, got a vector of 2"),
        ("Pw^g(X=1)", 6, "no parameter 'X'"),
        ("Pw^g(T=-1)", 8, "must be positive"),
        ("Pw^p(void, S=0.3)", 14, "a void path has S = 0"),
        ("theta_sw^g(G=[1, 2, 3])", 14, "must be a number, got a vector of 3"),
        ("Os^p(rotation, axis=r) +Pa Pw^-g", 28, "MP^- must complement MP"),
        ("Pw^g(T=2) +Pa Ow theta_sw^g(T=3)", 1, "same T"),
        ("Os^p(rotation, axis=-r, S=1)", 21, "negative S"),
        ("Pw^g(G=[1, 1, 1] * [1, 1, 1])", 8, "cannot apply '*'"),
        ("Ow^g(r=[1, 0, 0], l=[0, 1, 0])", 5, "Ow is written (f=..., p=...)"),
        ("Pw^p(linear, S=1)", 6, "needs d="),
        ("Pw^p(bent, S=1)", 6, "unknown path feature bent"),
        ("Pw^g(G=1e999)", 8, "too large"),
    ],
)
def test_semantic_errors_are_located(text: str, column: int, message: str) -> None:
    with pytest.raises(InputError) as caught:
        parse(text)
    assert message in caught.value.message
    assert (caught.value.location.line, caught.value.location.column) == (1, column)


def test_statements_end_at_a_new_line_or_a_semicolon() -> None:
    # a line goes on after a connector or '=', and before a line that starts with one
    text = "a = Os^g(T=1) +Pa\n  Os^-p(void, T=1)\nb =\n  a\n  +Tr(0.5) a; b +Tr a"
    action = parse(text)
    assert isinstance(action, Action) and action.overlaps == (0.5, None)
    # two primitives with no connector between them are a mistake, not two statements
    with pytest.raises(A2mlSyntaxError, match="unexpected primitive 'Os\\^-g'"):
        parse("MS1 = Os^p(T=1) Os^-g(T=1)")
    with pytest.raises(InputError, match="only the last statement may be unnamed"):
        parse("Os^g\nPw^g")


def test_a_transition_into_a_group() -> None:
    text = "Os^g(T=1) +Pa Os^-p(void, T=1) +Tr (Os^g(T=1) +Pa theta_e^p(void, T=1)) +Pa Ow^p(T=1)"
    action = parse(text)
    assert action.overlaps == (None,)
    assert action.segments[1].primitive.kind is None


PIECES = [
    "Pw", "Ow", "Os", "theta_e", "^g", "^-p", "(", ")", "[", "]", "{", "}", ",", "=", ";", "\n",
    " ", "+Pa", "-Pa", "+Tr", "+Tr(0.3)", "+Se", "//", "'+Pa'", "void", "linear", "rotation",
    "axis", "r", "-z_b", "S", "T", "G5", "t1", "0", "1.5", "1e400", "90deg", "?x", "a.b", "f(",
    "hard", "*", "/", "-", "#c\n", "[CPSA]", "MS1", "MS1 =",
]  # fmt: skip


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.one_of(st.text(max_size=40), st.lists(st.sampled_from(PIECES), max_size=20).map("".join)),
    st.sampled_from(["auto", "segment", "action", "primitive", "path_constraint"]),
)
def test_no_text_gets_anything_but_an_a2ml_error(text: str, start: str) -> None:
    try:
        parse(text, start=start)
    except A2mlError as error:
        assert "Traceback" not in str(error)
