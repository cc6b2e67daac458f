"""State variables, spaces and the velocity layout of eq. 7."""

import pytest

from a2ml_tamp.errors import InputError
from a2ml_tamp.language import Space, StateVariable, ValueKind, complete_variables, velocity_rows
from a2ml_tamp.language.variables import variables_from_text
from tests.language.names import Os, Ow, Pw, th_e, th_sw


def test_complete_primitives_follow_eq4_lines_12_13() -> None:
    assert complete_variables(Space.CPSA) == (Ow, Pw, th_sw)
    assert complete_variables(Space.HAT) == (Os, th_e, Ow)
    assert Space.HAT.variables == complete_variables(Space.HAT)


def test_only_the_wrist_orientation_is_in_both_spaces() -> None:
    both = [v for v in StateVariable if v.spaces == frozenset(Space)]
    assert both == [Ow]
    assert Pw.spaces == {Space.CPSA} and Os.spaces == {Space.HAT}


def test_value_kinds() -> None:
    assert [v.value_kind for v in (Os, th_e, Ow, Pw, th_sw)] == [
        ValueKind.ROTATION,
        ValueKind.ANGLE,
        ValueKind.ROTATION,
        ValueKind.VECTOR3,
        ValueKind.ANGLE,
    ]


def test_velocity_rows_tile_the_7_vector_as_eq_7_orders_it() -> None:
    # V_cs = [P_w', O_w', θ_sw'], V_tr = [O_s', θ_e', O_w']
    for space, order in ((Space.CPSA, (Pw, Ow, th_sw)), (Space.HAT, (Os, th_e, Ow))):
        rows = [velocity_rows(space, v) for v in order]
        covered = [i for r in rows for i in range(r.start, r.stop)]
        assert covered == list(range(7))
    assert velocity_rows(Space.CPSA, Ow) == slice(3, 6)
    assert velocity_rows(Space.HAT, Ow) == slice(4, 7)
    assert velocity_rows(Space.CPSA, th_sw) == slice(6, 7)
    with pytest.raises(InputError, match="not a variable of HAT"):
        velocity_rows(Space.HAT, Pw)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("PwOw", (Pw, Ow)),
        ("O_wP_wθ_sw", (Ow, Pw, th_sw)),
        ("Os theta_e Ow", (Os, th_e, Ow)),
        ("Oₛθₑ", (Os, th_e)),
        ("θe", (th_e,)),
        ("thetasw", (th_sw,)),
        ("Px", None),
        ("", None),
    ],
)
def test_symbols_in_ascii_and_the_papers_spelling(text: str, expected: object) -> None:
    assert variables_from_text(text) == expected
