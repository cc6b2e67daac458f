"""Path features P of path-constrained primitives MPB^p(t, P, S, T) (eq. 3, sec. 4.2).

P is the constant set of features the path keeps; S is its signed size:

- `Void()`: the variable is held constant, S = 0 (any variable; eq. 12's MP^-p(t, void, 0, T)).
- `Linear(d)`: P_w moves along the straight line of direction d by S [m] (the paper's
  {'linear', d}). Only d's direction counts (the paper's own [0.356, 0, 0.935] has norm 1.0005).
- `Rotation(axis)`: O_s or O_w turns about a fixed axis by S [rad]: the upper arm r, the
  arm-plane normal l, the vertical z_b or −z_b (eq. 12, sec. 6.3), or any base-frame vector.
  r and l are those of the segment's initial HAT state, resolved when the reference is built.
- `Monotonic()`: θ_sw or θ_e changes monotonically by S [rad].

A negative S runs backwards: against d, or clockwise about the axis (right-hand rule).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import ClassVar

import numpy as np

from a2ml_tamp.errors import InputError, LanguageRuleError
from a2ml_tamp.language.expressions import Expr
from a2ml_tamp.language.values import Vector3, as_vector3, direction
from a2ml_tamp.language.variables import StateVariable

_FEATURE_RULE = "eq. 3 and sec. 4.2: the features P of a variable's path"


class Axis(Enum):
    """A rotation axis named by the arm or the base: r, l (initial HAT state), z_b, −z_b."""

    R = "r"
    L = "l"
    Z_B = "z_b"
    MINUS_Z_B = "-z_b"

    def vector(self, shoulder: np.ndarray | None = None) -> np.ndarray:
        """The axis in the base frame; r and l are columns 0 and 1 of `shoulder` (O_s)."""
        if self is Axis.Z_B:
            return np.array([0.0, 0.0, 1.0])
        if self is Axis.MINUS_Z_B:
            return np.array([0.0, 0.0, -1.0])
        if shoulder is None:
            raise InputError(f"a rotation about {self.value} needs the initial O_s = [r, l, r×l]")
        return np.array(shoulder, dtype=float)[:, 0 if self is Axis.R else 1]


class _Feature:
    """What every feature has: its name in the notation and the variables it fits."""

    name: ClassVar[str]
    variables: ClassVar[frozenset[StateVariable]]

    def fits(self, variable: StateVariable) -> bool:
        return variable in self.variables

    def check(self, variable: StateVariable) -> None:
        """Raise LanguageRuleError if this feature cannot describe a path of `variable`."""
        if not self.fits(variable):
            fitting = ", ".join(sorted(v.symbol for v in self.variables))
            raise LanguageRuleError(
                f"a '{self.name}' path is a path of {fitting}, not of {variable.symbol}",
                _FEATURE_RULE,
            )

    def is_complete(self) -> bool:
        return True


@dataclass(frozen=True)
class Void(_Feature):
    """Held constant: S = 0 (fits every variable)."""

    name: ClassVar[str] = "void"
    variables: ClassVar[frozenset[StateVariable]] = frozenset(StateVariable)


@dataclass(frozen=True)
class Linear(_Feature):
    """P_w along a straight line of direction d (base frame; only the direction counts)."""

    direction: Vector3 | Expr

    name: ClassVar[str] = "linear"
    variables: ClassVar[frozenset[StateVariable]] = frozenset({StateVariable.P_W})

    def __post_init__(self) -> None:
        if not isinstance(self.direction, Expr):
            vector = as_vector3(self.direction, "the direction d of a linear path")
            if not any(vector):
                raise InputError("the direction d of a linear path must not be zero")
            object.__setattr__(self, "direction", vector)

    def is_complete(self) -> bool:
        return not isinstance(self.direction, Expr)


@dataclass(frozen=True)
class Rotation(_Feature):
    """O_s or O_w turning about a fixed axis: an Axis (r, l, z_b, −z_b) or a base-frame vector."""

    axis: Axis | Vector3 | Expr

    name: ClassVar[str] = "rotation"
    variables: ClassVar[frozenset[StateVariable]] = frozenset(
        {StateVariable.O_S, StateVariable.O_W}
    )

    def __post_init__(self) -> None:
        if not isinstance(self.axis, (Axis, Expr)):
            vector = as_vector3(self.axis, "the axis of a rotation path")
            if not any(vector):
                raise InputError("the axis of a rotation path must not be zero")
            object.__setattr__(self, "axis", vector)

    def is_complete(self) -> bool:
        return not isinstance(self.axis, Expr)


@dataclass(frozen=True)
class Monotonic(_Feature):
    """θ_sw or θ_e changing monotonically (by S)."""

    name: ClassVar[str] = "monotonic"
    variables: ClassVar[frozenset[StateVariable]] = frozenset(
        {StateVariable.THETA_SW, StateVariable.THETA_E}
    )


Feature = Void | Linear | Rotation | Monotonic
"""A path feature P."""

FEATURES: dict[str, type[Feature]] = {f.name: f for f in (Void, Linear, Rotation, Monotonic)}
"""The features by their name in the notation."""


def path_unit(feature: Feature | None, shoulder: np.ndarray | None = None) -> np.ndarray | None:
    """Where a path feature moves its variable: the unit direction of a linear path (P_w moves
    by S along it), the unit axis of a rotation (O_s or O_w turns by S about it; r and l are
    columns of the initial O_s, `shoulder`); None for a monotonic angle or a void path."""
    if isinstance(feature, Linear):
        assert not isinstance(feature.direction, Expr), "ground the path first"
        return direction(feature.direction)
    if isinstance(feature, Rotation):
        axis = feature.axis
        assert not isinstance(axis, Expr), "ground the path first"
        return direction(axis.vector(shoulder) if isinstance(axis, Axis) else axis)
    return None
