"""The shoulder, elbow and wrist centres S, E, W as points fixed in the arm's links.

At q = 0 the 7 joint axes are lines in the base frame. On an ideal anthropomorphic arm axes
1–3 meet in S and axes 5–7 in W. Real arms miss by millimetres to centimetres (Unitree G1,
TALOS, Franka Panda), so the centres are defined for any shoulder–elbow–wrist layout:

- S is the point of the shoulder's LAST axis (3) nearest to axes 1 and 2 (least squares
  along axis 3). A point of axis 3 is fixed in links 2 and 3, so S moves only with q1, q2,
  and only when the shoulder axes miss (then it turns about axis 1 and 2 with its offsets).
- W is the point of the wrist's FIRST axis (5) nearest to axes 6 and 7: fixed in links 4
  and 5, so it depends on q1..q4 only and the wrist joints never move it.
- E is the foot of S on the elbow axis (4): fixed in links 3 and 4, with E − S ⟂ z_4.

Then l_u = |E − S| and l_f = |W − E| are constant, r = (E − S)/l_u is fixed in link 3, and the
arm triangle S, E, W changes shape with q4 alone: the states of eq. 10–11 computed from these
points by forward kinematics are exact for the real arm, whatever the offsets. When W does
not lie in the plane through E ⟂ z_4 (G1: 1.9 mm) the triangle is tilted by the constant
height `tilt` of W along z_4; `a2ml_tamp.arm.elbow` gives α and l for that case.

On an ideal arm all of these coincide with the old definitions (S and W the common points, E
the foot of the common perpendicular of axes 3 and 4) and every offset is 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from a2ml_tamp.errors import NotAnthropomorphicError

_PARALLEL_SINE = 1e-3


@dataclass(frozen=True, eq=False)
class AxisLine:
    """A joint axis as a line: a point on it and a unit direction (base frame, q = 0)."""

    origin: np.ndarray
    direction: np.ndarray

    def distance_to_point(self, point: np.ndarray) -> float:
        offset = point - self.origin
        return float(np.linalg.norm(offset - self.direction * float(offset @ self.direction)))


def line_distance(a: AxisLine, b: AxisLine) -> float:
    """Shortest distance between two infinite lines."""
    normal = np.cross(a.direction, b.direction)
    size = float(np.linalg.norm(normal))
    offset = b.origin - a.origin
    if size < 1e-9:
        return float(np.linalg.norm(np.cross(offset, a.direction)))
    return abs(float(offset @ normal)) / size


def nearest_point_on(line: AxisLine, others: list[AxisLine]) -> np.ndarray | None:
    """The point of `line` with the least sum of squared distances to `others`, or None when
    every other line is parallel to it (the point is then not defined)."""
    d = line.direction
    curvature = 0.0
    slope = 0.0
    for other in others:
        projector = np.eye(3) - np.outer(other.direction, other.direction)
        curvature += float(d @ projector @ d)
        slope += float(d @ projector @ (line.origin - other.origin))
    if curvature < _PARALLEL_SINE**2:
        return None
    return line.origin - (slope / curvature) * d


@dataclass(frozen=True, eq=False)
class Centres:
    """S, E, W at q = 0 (base frame) and how far the real axes miss them [m].

    shoulder_misses: distances of S from axes 1, 2 (S lies on axis 3); wrist_misses: of W
    from axes 6, 7 (W lies on axis 5); tilt: the height of W above the plane through E ⟂ z_4
    (0 when the arm triangle is perpendicular to the elbow axis); elbow_offsets: distances
    between axes 3–4 and 4–5 (informative: they do not change the model).
    """

    shoulder: np.ndarray
    elbow: np.ndarray
    wrist: np.ndarray
    shoulder_misses: tuple[float, float]
    wrist_misses: tuple[float, float]
    tilt: float
    elbow_offsets: tuple[float, float]
    axis_distances: dict[str, float]

    @property
    def largest_miss(self) -> float:
        return max(*self.shoulder_misses, *self.wrist_misses, abs(self.tilt))


def _independent(lines: list[AxisLine], first: int, what: str) -> None:
    group = lines[first - 1 : first + 2]
    for i in range(2):  # consecutive axes must differ; the outer two may align (a singularity)
        sine = float(np.linalg.norm(np.cross(group[i].direction, group[i + 1].direction)))
        if sine < _PARALLEL_SINE:
            angle = np.degrees(np.arcsin(min(1.0, sine)))
            raise NotAnthropomorphicError(
                f"{what} axes {first + i} and {first + i + 1} are parallel ({angle:.3f}°); a "
                f"{what} needs three independent axes"
            )


def find_centres(lines: list[AxisLine]) -> Centres:
    """S, E, W of seven joint axes (q = 0), or NotAnthropomorphicError naming what is missing."""
    _independent(lines, 1, "shoulder")
    _independent(lines, 5, "wrist")
    shoulder = nearest_point_on(lines[2], lines[0:2])
    wrist = nearest_point_on(lines[4], lines[5:7])
    if shoulder is None or wrist is None:
        raise NotAnthropomorphicError("the shoulder or wrist axes are all parallel")
    elbow_axis = lines[3]
    z4 = elbow_axis.direction
    if float(np.linalg.norm(np.cross(lines[2].direction, z4))) < _PARALLEL_SINE:
        raise NotAnthropomorphicError("the elbow axis (4) is parallel to the upper-arm axis (3)")
    elbow = elbow_axis.origin + float((shoulder - elbow_axis.origin) @ z4) * z4
    distances = {
        f"{i + 1}-{j + 1}": line_distance(lines[i], lines[j])
        for i, j in ((0, 1), (1, 2), (0, 2), (4, 5), (5, 6), (4, 6), (2, 3), (3, 4))
    }
    return Centres(
        shoulder=shoulder,
        elbow=elbow,
        wrist=wrist,
        shoulder_misses=(
            lines[0].distance_to_point(shoulder),
            lines[1].distance_to_point(shoulder),
        ),
        wrist_misses=(lines[5].distance_to_point(wrist), lines[6].distance_to_point(wrist)),
        tilt=float((wrist - elbow) @ z4),
        elbow_offsets=(distances["3-4"], distances["4-5"]),
        axis_distances=distances,
    )
