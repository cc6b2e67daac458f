"""Movement segments, actions and tasks (eq. 4, lines 16-18).

- Segment MS = MP +Pa MP^- (line 16): a primitive and its complement; together they give every
  variable of one space, so the whole arm's motion is specified. MP^- is empty when MP is
  complete (lines 12-13). Both parts start together and last the same T (parallel connection).
- Action A = MS {+Tr MS} (line 17): segments connected transitionally; each +Tr has an overlap
  [s] during which the next segment starts before the previous one ends (App. A, eq. A.1).
- Task T = A {+Se A} (line 18): actions one after the other (sequential connection).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from a2ml_tamp.errors import A2mlError, InputError, LanguageRuleError
from a2ml_tamp.language.expressions import Expr
from a2ml_tamp.language.primitives import PARALLEL_RULE, BasicPrimitive, Primitive, complement
from a2ml_tamp.language.variables import (
    Kind,
    Space,
    StateVariable,
    complete_variables,
    in_space_order,
)

SEGMENT_RULE = "eq. 4, lines 14-16: MS = MP +Pa MP^- gives every variable of one space once"
TRANSITION_RULE = "eq. 4 line 17 and App. A: a transition overlaps the ends of both neighbours"
DEFAULT_OVERLAP_FRACTION = 0.2
"""A +Tr without an overlap overlaps its two segments by this fraction of the shorter one."""


@dataclass(frozen=True)
class Segment:
    """MS = MP +Pa MP^- (eq. 4, line 16). `complement` is None when MP is complete."""

    primitive: Primitive
    complement: Primitive | None = None

    def __post_init__(self) -> None:
        mp, rest = self.primitive, self.complement
        if not isinstance(mp, Primitive) or not isinstance(rest, (Primitive, type(None))):
            raise InputError("a segment is made of a Primitive and a Primitive or None")
        rest_variables = rest.variables if rest is not None else ()
        shared = set(mp.variables) & set(rest_variables)
        if shared:
            names = ", ".join(sorted(v.symbol for v in shared))
            raise LanguageRuleError(f"MP and MP^- both give {names}", SEGMENT_RULE)
        if self._space_of(mp.variables + rest_variables) is None:
            given = " ".join(v.symbol for v in in_space_order(mp.variables + rest_variables))
            raise LanguageRuleError(
                f"{given} is not a complete primitive (Ow Pw theta_sw or Os theta_e Ow)",
                SEGMENT_RULE,
            )
        if rest is not None and (rest.duration is None) != (mp.duration is None):
            # parallel parts last the same T (sec. 4.3): a part written without T takes the other's
            if rest.duration is None:
                rest = rest.with_duration(mp.duration)
                object.__setattr__(self, "complement", rest)
            else:
                mp = mp.with_duration(rest.duration)
                object.__setattr__(self, "primitive", mp)
        if rest is not None and rest.duration != mp.duration:
            raise LanguageRuleError(
                f"MP lasts T={mp.duration!r} but MP^- lasts T={rest.duration!r}", PARALLEL_RULE
            )

    @staticmethod
    def _space_of(variables: tuple[StateVariable, ...]) -> Space | None:
        for space in Space:
            if len(variables) == 3 and set(variables) == set(complete_variables(space)):
                return space
        return None

    @classmethod
    def holding_rest(cls, primitive: Primitive, space: Space | None = None) -> Segment:
        """MP +Pa MP^-^p(void, 0, T): the rest of the space is held (types I-III, fig. 3)."""
        rest = complement(primitive, space)
        if not rest:
            return cls(primitive)
        held = tuple(BasicPrimitive.held(v, primitive.duration) for v in rest)
        return cls(primitive, Primitive(held))

    @property
    def space(self) -> Space:
        space = self._space_of(self.primitive.variables + self._rest_variables)
        assert space is not None  # checked on construction
        return space

    @property
    def _rest_variables(self) -> tuple[StateVariable, ...]:
        return self.complement.variables if self.complement is not None else ()

    @property
    def duration(self) -> float | Expr | None:
        return self.primitive.duration

    @property
    def basics(self) -> tuple[BasicPrimitive, ...]:
        """Every basic primitive of the segment, in the space's order (eq. 4, lines 12-13)."""
        parts = self.primitive.basics + (self.complement.basics if self.complement else ())
        order = complete_variables(self.space)
        return tuple(sorted(parts, key=lambda b: order.index(b.variable)))

    def basic(self, variable: StateVariable) -> BasicPrimitive:
        for b in self.basics:
            if b.variable is variable:
                return b
        raise InputError(f"a {self.space.value} segment has no {variable.symbol}")

    def is_complete(self) -> bool:
        return all(b.is_complete() for b in self.basics)

    @property
    def all_goal(self) -> bool:
        """Pattern 2 of sec. 5.3: MS = MP^g +Pa MP⁻^g, no path-constrained primitive at all
        (a free motion to a goal)."""
        return all(b.kind is Kind.GOAL for b in self.basics)

    def with_duration(self, duration: float | Expr | None) -> Segment:
        rest = self.complement.with_duration(duration) if self.complement else None
        return Segment(self.primitive.with_duration(duration), rest)


def _known(value: float | Expr | None) -> float | None:
    return value if isinstance(value, float) else None


@dataclass(frozen=True)
class Action:
    """A = MS {+Tr MS} (eq. 4, line 17). overlaps[i] is the overlap [s] of segments i and i+1;
    None (or no overlaps at all) means DEFAULT_OVERLAP_FRACTION of the shorter of the two."""

    segments: tuple[Segment, ...]
    overlaps: tuple[float | None, ...] = ()

    def __post_init__(self) -> None:
        segments = tuple(self.segments)
        if not segments or not all(isinstance(s, Segment) for s in segments):
            raise InputError("an action needs one or more segments")
        overlaps = tuple(self.overlaps) or (None,) * (len(segments) - 1)
        if len(overlaps) != len(segments) - 1:
            raise InputError(
                f"{len(segments)} segments have {len(segments) - 1} transitions, "
                f"got {len(overlaps)} overlaps"
            )
        checked = tuple(_overlap(value) for value in overlaps)
        object.__setattr__(self, "segments", segments)
        object.__setattr__(self, "overlaps", checked)
        durations = [_known(s.duration) for s in segments]
        for i in range(len(segments) - 1):
            overlap, before, after = self._explicit(i), durations[i], durations[i + 1]
            if overlap is None or before is None or after is None:
                continue
            if overlap > min(before, after):
                raise LanguageRuleError(
                    f"+Tr {i + 1} overlaps {overlap!r} s, longer than segment "
                    f"{i + 1 if before < after else i + 2} ({min(before, after)!r} s)",
                    TRANSITION_RULE,
                )
        for i in range(1, len(segments) - 1):
            first, second, own = self._explicit(i - 1), self._explicit(i), durations[i]
            if (
                first is not None
                and second is not None
                and own is not None
                and first + second > own
            ):
                raise LanguageRuleError(
                    f"segment {i + 1} ({own!r} s) is overlapped by both neighbours for "
                    f"{first!r} + {second!r} s",
                    TRANSITION_RULE,
                )

    def _explicit(self, index: int) -> float | None:
        """The overlap of transition `index`, if it is given or follows from known T."""
        value = self.overlaps[index]
        if value is not None:
            return value
        before = _known(self.segments[index].duration)
        after = _known(self.segments[index + 1].duration)
        if before is None or after is None:
            return None
        return DEFAULT_OVERLAP_FRACTION * min(before, after)

    def overlap(self, index: int) -> float:
        """The overlap [s] of segments `index` and `index + 1`."""
        value = self._explicit(index)
        if value is None:
            raise A2mlError(f"the overlap of transition {index + 1} needs both segments' T")
        return value

    def segment_times(self) -> tuple[tuple[float, float], ...]:
        """(t_start, t_end) [s] of each segment from the action's start: segment i+1 starts
        the overlap before segment i ends (App. A: t_s^2 = t_e^1 − overlap)."""
        times = []
        start = 0.0
        for i, segment in enumerate(self.segments):
            duration = _known(segment.duration)
            if duration is None:
                raise A2mlError(f"segment {i + 1} has no known duration T")
            times.append((start, start + duration))
            if i < len(self.segments) - 1:
                start += duration - self.overlap(i)
        return tuple(times)

    @property
    def duration(self) -> float:
        return self.segment_times()[-1][1]

    def is_complete(self) -> bool:
        return all(s.is_complete() for s in self.segments)

    @classmethod
    def of(cls, *segments: Segment, overlaps: Iterable[float | None] = ()) -> Action:
        return cls(segments, tuple(overlaps))


def _overlap(value: float | None) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"an overlap must be a number of seconds, got {value!r}")
    number = float(value)
    if not (math.isfinite(number) and number >= 0.0):
        raise InputError(f"an overlap must be a finite number ≥ 0 s, got {number!r}")
    return number


@dataclass(frozen=True)
class Task:
    """T = A {+Se A} (eq. 4, line 18): each action starts when the previous one has ended."""

    actions: tuple[Action, ...]

    def __post_init__(self) -> None:
        actions = tuple(self.actions)
        if not actions or not all(isinstance(a, Action) for a in actions):
            raise InputError("a task needs one or more actions")
        object.__setattr__(self, "actions", actions)

    @classmethod
    def of(cls, *actions: Action) -> Task:
        return cls(actions)

    def action_times(self) -> tuple[tuple[float, float], ...]:
        """(t_start, t_end) [s] of each action from the task's start."""
        times = []
        start = 0.0
        for action in self.actions:
            times.append((start, start + action.duration))
            start += action.duration
        return tuple(times)

    @property
    def duration(self) -> float:
        return self.action_times()[-1][1]

    def is_complete(self) -> bool:
        return all(a.is_complete() for a in self.actions)
