"""Results of distance queries: which two bodies a pair joins, and the distances of many pairs.

Conventions (every query of `CollisionWorld`): a pair joins an *arm-side* body A (moved by
the joints: an arm link or a held object) and an *other* body B (an obstacle, a free object,
or a second arm body for self pairs: the torso or a link nearer the shoulder). Distances are
signed [m] (negative: penetration depth). The witness points [m, base frame] realise the
distance, and the unit normal points from B to A, so that

    point_on_arm − point_on_other = distance · normal,

and moving A along +normal increases the distance. Each body moves with one arm joint:
`arm_joint` (1..7) for A, `other_joint` for B (0: fixed in the base frame).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

PAIR_KINDS = ("obstacle", "object", "self", "held")
"""obstacle: arm link × obstacle; object: arm link × free object; self: two arm bodies
(links, torso); held: a held object × a scene body or a (non-adjacent) arm body."""


@dataclass(frozen=True)
class BodyPair:
    """Two bodies whose distance is watched: `arm_body` (A) and `other_body` (B), by name."""

    arm_body: str
    other_body: str
    kind: str
    arm_joint: int
    other_joint: int

    @property
    def names(self) -> tuple[str, str]:
        return (self.arm_body, self.other_body)

    def __str__(self) -> str:
        return f"{self.arm_body}–{self.other_body}"


def _read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


@dataclass(frozen=True, eq=False)
class DistanceSet:
    """Distances of n pairs at one configuration q (arrays read-only).

    distance (n,) [m]; point_on_arm, point_on_other, normal (n, 3) in the base frame;
    pairs (n,) BodyPair. See the module docstring for the conventions.
    """

    q: np.ndarray
    distance: np.ndarray
    point_on_arm: np.ndarray
    point_on_other: np.ndarray
    normal: np.ndarray
    pairs: tuple[BodyPair, ...]

    @classmethod
    def from_rows(cls, q: np.ndarray, rows: np.ndarray, pairs: tuple[BodyPair, ...]) -> DistanceSet:
        """From rows [distance, normal (3), point on B (3), point on A (3)] (n, 10); owns rows."""
        _read_only(rows)
        return cls(
            _read_only(np.array(q)), rows[:, 0], rows[:, 7:10], rows[:, 4:7], rows[:, 1:4], pairs
        )

    def __len__(self) -> int:
        return len(self.pairs)

    @property
    def arm_joint(self) -> np.ndarray:
        """(n,) the joint (1..7) that moves each arm-side point."""
        return np.array([p.arm_joint for p in self.pairs], dtype=int)

    @property
    def other_joint(self) -> np.ndarray:
        """(n,) the joint that moves each other point (0: fixed)."""
        return np.array([p.other_joint for p in self.pairs], dtype=int)

    @property
    def kinds(self) -> tuple[str, ...]:
        return tuple(p.kind for p in self.pairs)

    @property
    def names(self) -> tuple[tuple[str, str], ...]:
        return tuple(p.names for p in self.pairs)

    @property
    def min_distance(self) -> float:
        """The smallest distance [m] (inf when there are no pairs)."""
        return float(self.distance.min()) if len(self.pairs) else float("inf")

    def closest(self) -> int:
        """Index of the closest pair (an IndexError when there are no pairs)."""
        if not self.pairs:
            raise IndexError("no pairs in this DistanceSet")
        return int(np.argmin(self.distance))

    def index(self, arm_body: str, other_body: str) -> int:
        """Index of the pair (arm_body, other_body); a KeyError if it is not in the set."""
        for i, pair in enumerate(self.pairs):
            if pair.arm_body == arm_body and pair.other_body == other_body:
                return i
        raise KeyError(f"no pair {arm_body}–{other_body} in this DistanceSet")


class DistanceRows(NamedTuple):
    """Linearised distances for a velocity-level controller: ḋ = jacobian · Q'.

    distance (k,) [m], jacobian (k, 7) [m/rad], pairs (k,) BodyPair: the pairs closer than
    the influence distance asked for.
    """

    distance: np.ndarray
    jacobian: np.ndarray
    pairs: tuple[BodyPair, ...]
