"""The diagonal weighting matrix W of eq. 7 over a segment's motion (sec. 5.3.1).

The paper's schedule: a path-constrained primitive ('void' held variables included) keeps
one constant weight for the whole motion; a goal-directed primitive has the same weight at
the start and at the end but a lower one in between, "to permit deviation from the
reference path". Ours lowers it smoothly,

    w_goal(t) = w (1 − dip · sin²(π t / T)),   0 ≤ t ≤ T;   w after T,

equal to w at both ends with zero slope there, and w (1 − dip) at T/2. W weights velocity
errors of mixed units (m/s for P_w', rad/s for the angular rates): only ratios matter.

Note that with J square (7×7, both spaces describe the whole arm) and invertible, the
unconstrained optimum of eq. 7 tracks V^t exactly whatever W is: the weights decide only
what gives way when a hard constraint (a limit, a velocity bound, a collision damper)
binds. That is when the dip lets a goal-directed variable leave its reference path while
the path-constrained ones keep theirs.

Defaults: path 10, goal 1, dip 0.9 — the paper's sec. 6.2 weights (P_w 10 for the wrist
path, O_w 1 and θ_sw 1 for the goal) without any override.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from a2ml_tamp.errors import A2mlError, UnknownNameError
from a2ml_tamp.language import Kind, Segment, StateVariable, velocity_rows


def _positive(value: object, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise A2mlError(f"{what} must be a number, got {value!r}")
    number = float(value)
    if not (math.isfinite(number) and number > 0.0):
        raise A2mlError(f"{what} must be positive and finite, got {number!r}")
    return number


@dataclass(frozen=True)
class WeightSchedule:
    """W(t) of eq. 7: `path` for path-constrained primitives (constant), `goal` for
    goal-directed ones at t = 0 and t ≥ T, dipping to goal·(1 − dip) at T/2.

    `variables` overrides the base weight of a variable by its ASCII name ('Pw', 'Ow',
    'theta_sw', 'Os', 'theta_e'), whatever its kind; a goal-directed one still dips. Given
    as a mapping, kept as sorted (name, weight) pairs.
    """

    path: float = 10.0
    goal: float = 1.0
    dip: float = 0.9
    variables: tuple[tuple[str, float], ...] | Mapping[str, float] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "path", _positive(self.path, "the path weight"))
        object.__setattr__(self, "goal", _positive(self.goal, "the goal weight"))
        dip = self.dip
        if isinstance(dip, bool) or not isinstance(dip, (int, float)) or not 0.0 <= dip < 1.0:
            raise A2mlError(f"the goal-weight dip must lie in [0, 1), got {dip!r}")
        object.__setattr__(self, "dip", float(dip))
        items = self.variables.items() if isinstance(self.variables, Mapping) else self.variables
        names = [v.symbol for v in StateVariable]
        checked = []
        for name, weight in items:
            if name not in names:
                raise UnknownNameError("state variable", str(name), names)
            checked.append((name, _positive(weight, f"the weight of {name}")))
        object.__setattr__(self, "variables", tuple(sorted(checked)))

    def base_weight(self, variable: StateVariable, kind: Kind) -> float:
        """The weight of `variable` at the start and end of the motion."""
        assert not isinstance(self.variables, Mapping)  # __post_init__ made it sorted pairs
        for name, weight in self.variables:
            if name == variable.symbol:
                return weight
        return self.goal if kind is Kind.GOAL else self.path

    def weights(self, segment: Segment, times: np.ndarray) -> np.ndarray:
        """The diagonal of W (len(times), 7) at `times` [s] from the segment's start, in the
        velocity layout of the segment's space (eq. 7)."""
        duration = segment.duration
        if not isinstance(duration, float):
            raise A2mlError("the segment has no known duration T")
        times = np.asarray(times, dtype=float).reshape(-1)
        phase = np.sin((math.pi / duration) * np.clip(times, 0.0, duration))
        dip = 1.0 - self.dip * phase * phase
        result = np.empty((times.shape[0], 7))
        space = segment.space
        for basic in segment.basics:
            rows = velocity_rows(space, basic.variable)
            weight = self.base_weight(basic.variable, basic.kind)
            if basic.kind is Kind.GOAL:
                result[:, rows] = (weight * dip)[:, None]
            else:
                result[:, rows] = weight
        return result
