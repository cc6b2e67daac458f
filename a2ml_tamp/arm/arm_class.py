"""The arm's class: anthropomorphic, near-anthropomorphic (with its offsets), or refused.

The centres of `a2ml_tamp.arm.centres` make the states exact for any offsets; what the
offsets change is what the paper's variables MEAN. They are refused past these bounds:

- the elbow must lie between shoulder and wrist: each of l_u, l_f at least
  `ELBOW_SHARE` (20 %) of l_u + l_f (otherwise "the arm triangle" is a needle and α, θ_sw
  say nothing about the posture);
- the shoulder and wrist axes may miss their centres by at most `OFFSET_BOUND` (60 %) of the
  shorter link: S then turns about axes 1–2 on a circle smaller than the upper arm (TALOS:
  137 mm, 52 % of its 265 mm forearm);
- the triangle's tilt (W's height along the elbow axis) at most `TILT_BOUND` (25 %) of l_f:
  the elbow angle α then still spans all but the first and last 14.5° of [0, π].

An arm whose misses are all within the descriptor's `axis_tolerance` is anthropomorphic;
one within the bounds is "near" and reports them.
"""

from __future__ import annotations

from dataclasses import dataclass

from a2ml_tamp.arm.centres import Centres
from a2ml_tamp.errors import NotAnthropomorphicError

ELBOW_SHARE = 0.2
OFFSET_BOUND = 0.6
TILT_BOUND = 0.25


@dataclass(frozen=True)
class ArmClass:
    """kind: "anthropomorphic" or "near"; offsets [m] by name; largest: the largest of the
    shoulder / wrist misses and the tilt [m]."""

    kind: str
    offsets: dict[str, float]
    largest: float

    def as_dict(self) -> dict[str, object]:
        return {"kind": self.kind, "largest_offset": self.largest, "offsets": dict(self.offsets)}

    def describe(self) -> str:
        if self.kind == "anthropomorphic":
            return "anthropomorphic (axes meet)"
        shown = ", ".join(f"{k} {1000 * v:.2f} mm" for k, v in self.offsets.items() if v > 1e-6)
        return f"near-anthropomorphic: {shown}"


def classify(centres: Centres, l_u: float, l_f: float, tolerance: float) -> ArmClass:
    """The class of an arm with these centres and link lengths; NotAnthropomorphicError past
    the bounds of the module docstring, with the numbers."""
    total = l_u + l_f
    if l_u < 10 * tolerance or l_f < 10 * tolerance or min(l_u, l_f) < ELBOW_SHARE * total:
        raise NotAnthropomorphicError(
            f"the elbow is not between shoulder and wrist: upper arm l_u = {l_u:.6f} m, "
            f"forearm l_f = {l_f:.6f} m (each must be at least {ELBOW_SHARE:.0%} of "
            f"l_u + l_f = {total:.6f} m)"
        )
    offsets = {
        "S to axis 1": centres.shoulder_misses[0],
        "S to axis 2": centres.shoulder_misses[1],
        "W to axis 6": centres.wrist_misses[0],
        "W to axis 7": centres.wrist_misses[1],
        "triangle tilt": abs(centres.tilt),
        "elbow 3-4": centres.elbow_offsets[0],
        "elbow 4-5": centres.elbow_offsets[1],
    }
    shorter = min(l_u, l_f)
    for name in ("S to axis 1", "S to axis 2", "W to axis 6", "W to axis 7"):
        if offsets[name] > OFFSET_BOUND * shorter:
            which = "shoulder" if name.startswith("S") else "wrist"
            raise NotAnthropomorphicError(
                f"the {which} axes miss their centre by too much: {name} "
                f"{offsets[name]:.6f} m, more than {OFFSET_BOUND:.0%} of the shorter link "
                f"({shorter:.6f} m); axis distances "
                + ", ".join(f"{k}: {v:.6f} m" for k, v in centres.axis_distances.items())
            )
    if abs(centres.tilt) > TILT_BOUND * l_f:
        raise NotAnthropomorphicError(
            "the arm triangle S, E, W is too far from perpendicular to the elbow axis: along "
            f"axis 4 the wrist centre lies {centres.tilt:+.6f} m from the elbow centre, more "
            f"than {TILT_BOUND:.0%} of the forearm ({l_f:.6f} m)"
        )
    largest = centres.largest_miss
    kind = "anthropomorphic" if largest <= tolerance else "near"
    return ArmClass(kind, offsets, largest)
