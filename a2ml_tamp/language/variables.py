"""The five local state variables of an anthropomorphic arm and the two spaces they span.

Sec. 4.2 of Fang et al. (RAS 2019), eq. 1: O_s (shoulder frame [r, l, r×l]), θ_e (elbow
angle α), O_w (wrist frame [f, p, f×p]), P_w (wrist centre from the shoulder centre) and
θ_sw (swivel angle). CPSA is spanned by O_w, P_w, θ_sw and HAT by O_s, θ_e, O_w (eq. 4
lines 6-7 and 12-13); O_w belongs to both.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from enum import Enum

from a2ml_tamp.errors import InputError


class Space(Enum):
    """A representation space of the arm configuration (sec. 4.2, fig. 2)."""

    CPSA = "CPSA"  # Cartesian posture + swivel angle
    HAT = "HAT"  # human arm triangle

    @property
    def variables(self) -> tuple[StateVariable, ...]:
        """The complete primitive's variables in the order of eq. 4, lines 12-13."""
        return complete_variables(self)


class Kind(Enum):
    """Goal-directed MPB^g(t, G, T) or path-constrained MPB^p(t, P, S, T) (eq. 3)."""

    GOAL = "g"
    PATH = "p"


class ValueKind(Enum):
    """What a variable's values are: a rotation matrix, a 3-vector [m] or an angle [rad]."""

    ROTATION = "rotation"
    VECTOR3 = "vector3"
    ANGLE = "angle"


class StateVariable(Enum):
    """A local state variable (eq. 1); the value is its ASCII symbol in the notation."""

    O_S = "Os"
    THETA_E = "theta_e"
    O_W = "Ow"
    P_W = "Pw"
    THETA_SW = "theta_sw"

    @property
    def symbol(self) -> str:
        """The ASCII symbol used by the printer ('Os', 'theta_e', 'Ow', 'Pw', 'theta_sw')."""
        return self.value

    @property
    def paper_symbol(self) -> str:
        """The paper's symbol (O_s, θ_e, O_w, P_w, θ_sw)."""
        return _PAPER_SYMBOLS[self]

    @property
    def spaces(self) -> frozenset[Space]:
        """The spaces this variable belongs to (O_w: both)."""
        return frozenset(space for space in Space if self in _COMPLETE[space])

    @property
    def value_kind(self) -> ValueKind:
        return _VALUE_KINDS[self]


_PAPER_SYMBOLS = {
    StateVariable.O_S: "O_s",
    StateVariable.THETA_E: "θ_e",
    StateVariable.O_W: "O_w",
    StateVariable.P_W: "P_w",
    StateVariable.THETA_SW: "θ_sw",
}

_VALUE_KINDS = {
    StateVariable.O_S: ValueKind.ROTATION,
    StateVariable.THETA_E: ValueKind.ANGLE,
    StateVariable.O_W: ValueKind.ROTATION,
    StateVariable.P_W: ValueKind.VECTOR3,
    StateVariable.THETA_SW: ValueKind.ANGLE,
}

# eq. 4, line 12: O_wP_wθ_sw := O_w '+Pa' P_w '+Pa' θ_sw;  line 13: O_sθ_eO_w := O_s, θ_e, O_w
_COMPLETE = {
    Space.CPSA: (StateVariable.O_W, StateVariable.P_W, StateVariable.THETA_SW),
    Space.HAT: (StateVariable.O_S, StateVariable.THETA_E, StateVariable.O_W),
}

# eq. 7: V_cs = [P_w', O_w', θ_sw'],  V_tr = [O_s', θ_e', O_w']  (the rows of J_cs, J_tr)
_VELOCITY_ROWS = {
    Space.CPSA: {
        StateVariable.P_W: slice(0, 3),
        StateVariable.O_W: slice(3, 6),
        StateVariable.THETA_SW: slice(6, 7),
    },
    Space.HAT: {
        StateVariable.O_S: slice(0, 3),
        StateVariable.THETA_E: slice(3, 4),
        StateVariable.O_W: slice(4, 7),
    },
}

VELOCITY_SIZE = 7
"""Length of V_cs and V_tr (eq. 7): both spaces describe the whole 7-DoF arm."""


def complete_variables(space: Space) -> tuple[StateVariable, ...]:
    """The variables of the complete primitive of `space` (eq. 4, lines 12-13), in its order."""
    return _COMPLETE[space]


def velocity_rows(space: Space, variable: StateVariable) -> slice:
    """The rows of `variable`'s rate in the velocity vector of `space` (eq. 7).

    CPSA: P_w' 0:3, O_w' 3:6, θ_sw' 6:7;  HAT: O_s' 0:3, θ_e' 3:4, O_w' 4:7.
    """
    try:
        return _VELOCITY_ROWS[space][variable]
    except KeyError:
        raise InputError(f"{variable.symbol} is not a variable of {space.value}") from None


def common_spaces(variables: Iterable[StateVariable]) -> frozenset[Space]:
    """The spaces that hold every one of `variables` (both for none, or for O_w alone)."""
    spaces = frozenset(Space)
    for variable in variables:
        spaces &= variable.spaces
    return spaces


def in_space_order(variables: Iterable[StateVariable]) -> tuple[StateVariable, ...]:
    """`variables` in the order of their space's complete primitive (eq. 4, lines 12-13)."""
    chosen = set(variables)
    for space in (Space.CPSA, Space.HAT):
        if chosen <= set(_COMPLETE[space]):
            return tuple(v for v in _COMPLETE[space] if v in chosen)
    return tuple(v for v in StateVariable if v in chosen)


# The spellings the parser accepts: ASCII, the paper's subscripts, Greek and Unicode subscripts.
_ALIASES = {
    StateVariable.O_S: ("Os", "O_s", "Oₛ"),
    StateVariable.THETA_E: ("theta_e", "thetae", "θ_e", "θe", "θₑ"),
    StateVariable.O_W: ("Ow", "O_w"),
    StateVariable.P_W: ("Pw", "P_w"),
    StateVariable.THETA_SW: ("theta_sw", "thetasw", "θ_sw", "θsw"),
}
_BY_SPELLING = {spelling: v for v, spellings in _ALIASES.items() for spelling in spellings}
_ONE = "|".join(sorted((re.escape(s) for s in _BY_SPELLING), key=len, reverse=True))
_SEQUENCE = re.compile(rf"\s*({_ONE})")


def variable_from_symbol(text: str) -> StateVariable | None:
    """The variable spelled `text` ('Pw', 'P_w', 'θ_sw', ...), or None."""
    return _BY_SPELLING.get(text)


def variables_from_text(text: str) -> tuple[StateVariable, ...] | None:
    """The variables of a run of symbols such as 'PwOw', 'O_wP_wθ_sw' or 'Os theta_e', or None
    if `text` is not such a run."""
    found: list[StateVariable] = []
    position = 0
    while position < len(text):
        match = _SEQUENCE.match(text, position)
        if match is None:
            return None if text[position:].strip() else tuple(found)
        found.append(_BY_SPELLING[match.group(1)])
        position = match.end()
    return tuple(found) if found else None
