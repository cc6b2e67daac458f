"""The A²ML path through a sampled corridor in several movements, rest to rest through via
states, where no one A²ML path over the whole corridor gives every goal variable one bell.

The whole corridor's A²ML path (`corridor_path`) can fail for a reason of the corridor
itself: it changes IK branch, a joint limit binds, or the obstacle makes a variable swing
out and back. Then the corridor is split at one of its own configurations: where the IK
walk failed, the knot nearest the s it names ("no IK … at s = …", "the IK branch jumps at
s = …"); otherwise, where the part's wrist crosses the singularity (its q6 passes the
arm's `Arm.wrist_singular_q6`, mod π, where axes 5 and 7 lie in line: q5 and q7 flip by π
between the IK branches on either side, and a straight orientation path, which misses the
singular configurations, stays on one branch, so its walk ends "… rad from the corridor's
end configuration" or its wrist swings round) the knot nearest it, so that each part
keeps to one branch (Centauro's at q6 = 0; the Panda's at q6 = π, inside its limits);
otherwise (a state check or a peak count
failed: the straight path left the corridor's detour) the knot farthest in joint space
from the chord between the part's ends, Douglas–Peucker's split (the turning point of a
swing out and back), else the middle. Then the A²ML
path of each part is built alone (a `Corridor` of that part's configurations: every part
starts and ends at configurations of the found path, so on its IK branch and
collision-free), recursively, into at most `MAX_MOVEMENTS` parts of at least
`MIN_PART_POINTS` configurations each. Within a part the goal variables move straight (or
by the try's options) in step with the wrist, so one bell each.

Each part is one movement (Flash & Hogan's via-point movements): timed rest to rest by
eq. 9's bell at its shortest duration within the velocity and acceleration limits
(`path_timing.progress_timed`, nominal 0). eq. 9's σ(τ) = τ − sin(2πτ)/2π has zero first
and second derivative at both ends, so q̇ and q̈ are zero at each via state: the movements
join C² there, and are concatenated into one trajectory.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.backends.rrt.corridor_path import Corridor, CorridorPath
from a2ml_tamp.motion.kinematic_series import kinematic_series
from a2ml_tamp.motion.movements import movement_peaks
from a2ml_tamp.motion.path_timing import progress_timed
from a2ml_tamp.trajectory import JointTrajectory

MAX_MOVEMENTS = 8
"""The most movements (parts of the corridor) a via path has: 7 via states. Over the 21
shipped (problem, robot) pairs (benchmarks/motion_quality.py, 66 RRT segments), at most 4
left 16 segments with a multi-peaked goal variable (35 via stops), 6 left 6 (97), 8 left 2
(127), against 33 without via states."""
MIN_PART_POINTS = 12
"""The fewest corridor configurations of one part (a split leaves at least this many on
either side)."""

MIN_PART_KNOTS = 12
"""The fewest states a part's A²ML path is built at before refinement (otherwise as many
as its share of the found corridor's configurations of the whole's: as dense in s). (24
until the goal peaks were also counted between the knots, `corridor_path.BETWEEN_KNOTS`:
most of a via path's parts were built at the floor, twice as dense as the whole.)"""

WRIST_JOINT = 5
"""The index of q6, the wrist's middle joint: at the arm's `wrist_singular_q6` (mod π) the
wrist is singular, and q5, q7 flip by π between the IK branches on either side."""
WRIST_FLIP = 0.05
"""[rad] how far the corridor's q6 must reach on either side of the singular q6 to cross
the wrist singularity."""

OTHER_BRANCH = ("rad from the corridor's end configuration", "peaks")
"""The reasons of a part whose walk ended on the other wrist branch, or whose goal variables
have more than one peak (as where the wrist swings round near the singularity): split where
its wrist crosses the singularity, if it does."""
AT_CROSSINGS = "split where the wrist crosses the singularity"
"""A reason that names no s and splits the corridor, and every part of it, where its wrist
crosses the singularity (where it does; else at its turn)."""

BETWEEN = "peaks between the knots"
"""`corridor_path`'s reason where the spline between its knots has more peaks than the
knots: a part too short to split is built once more at twice the knots."""

_FAILING_S = re.compile(r"s = (-?[0-9.]+)")
IK_FAILURES = ("no IK within the limits", "the IK branch jumps")
"""The IK walk's failures, which name the s where the corridor leaves the walk's reach."""

Build = Callable[[Corridor], "CorridorPath | str"]


@dataclass(frozen=True)
class ViaPath:
    """The movements of a via path: each part's A²ML path and the indices (first, last) of
    its configurations in the found corridor."""

    parts: tuple[tuple[int, int, CorridorPath], ...]

    @property
    def movements(self) -> int:
        return len(self.parts)


def split_index(part: Corridor, first: int, reason: str, crossings: bool = False) -> int | None:
    """The index (in the found corridor, `part` its configurations from `first` on) of the
    configuration to split `part` at (module docstring; where its wrist crosses the
    singularity only for `OTHER_BRANCH`, `AT_CROSSINGS` or with `crossings`), at least
    `MIN_PART_POINTS` from either end; None if the part is too short."""
    count = len(part.s)
    if count < 2 * MIN_PART_POINTS:
        return None
    named = _FAILING_S.search(reason)
    at_crossing = crossings or AT_CROSSINGS in reason or any(t in reason for t in OTHER_BRANCH)
    crossing = _wrist_crossing(part.q, part.wrist_singular_q6) if at_crossing else None
    if named is not None and any(text in reason for text in IK_FAILURES):
        j = int(np.argmin(np.abs(part.s - float(named.group(1)))))
    elif crossing is not None:
        j = crossing
    else:
        j = _farthest_from_chord(part.q)
    j = min(max(j, MIN_PART_POINTS - 1), count - MIN_PART_POINTS)
    return first + j


def _wrist_crossing(q: np.ndarray, singular: float | None) -> int | None:
    """The index of the configuration nearest the wrist singularity (q6 = `singular` mod π)
    where the corridor's q6 passes it by more than `WRIST_FLIP` on either side, else None
    (always for a wrist without one: `singular` None)."""
    if singular is None:
        return None
    side = np.sin(q[:, WRIST_JOINT] - singular)  # its sign: the side of the singular q6
    flip = math.sin(WRIST_FLIP)
    if float(np.max(side)) < flip or float(np.min(side)) > -flip:
        return None
    return int(np.argmin(np.abs(side)))


def _farthest_from_chord(q: np.ndarray) -> int:
    """The index of the configuration farthest from the line through the first and the
    last (the middle one if all lie on it)."""
    chord = q[-1] - q[0]
    offsets = q - q[0]
    length = float(np.linalg.norm(chord))
    if length > 1e-12:
        direction = chord / length
        offsets = offsets - np.outer(offsets @ direction, direction)
    distances = np.linalg.norm(offsets, axis=1)
    if float(np.max(distances)) < 1e-9:
        return len(q) // 2
    return int(np.argmax(distances))


def via_path(
    arm: Arm, found: Corridor, build: Build, reason: str, max_movements: int | None = None
) -> ViaPath | str:
    """The via path through `found` (module docstring), whose whole-corridor A²ML path
    failed for `reason`: `build` gives a part's A²ML path or why none; or why no split into
    at most `max_movements` (`MAX_MOVEMENTS`) parts gives every part one."""
    allowed = MAX_MOVEMENTS if max_movements is None else max_movements
    crossings = AT_CROSSINGS in reason
    parts = _split(arm, found, found, 0, len(found.s) - 1, build, reason, (allowed, crossings))
    if isinstance(parts, str):
        return parts
    return ViaPath(tuple(parts))


def _split(
    arm: Arm,
    found: Corridor,
    part: Corridor,
    first: int,
    last: int,
    build: Build,
    reason: str,
    bound: tuple[int, bool],
) -> list[tuple[int, int, CorridorPath]] | str:
    """The parts of `part`, the configurations first..last of `found`, whose own A²ML path
    failed for `reason`, split in two (each part split again while `bound`'s allowed parts
    remain; with its `crossings`, each where its wrist crosses the singularity if it
    does: `split_index`)."""
    allowed, crossings = bound
    if allowed < 2:
        return f"no more than {allowed} movement there ({reason})"
    middle = split_index(part, first, reason, crossings)
    if middle is not None and len(part.s) != last - first + 1:  # the part dropped a point
        middle = (first + last) // 2
    if middle is None:
        return f"too few configurations to split ({reason})"
    left = _piece(arm, found, first, middle, build, (allowed - 1, crossings))
    if isinstance(left, str):
        return left
    right = _piece(arm, found, middle, last, build, (allowed - len(left), crossings))
    if isinstance(right, str):
        return right
    return left + right


def _piece(
    arm: Arm, found: Corridor, first: int, last: int, build: Build, bound: tuple[int, bool]
) -> list[tuple[int, int, CorridorPath]] | str:
    """The configurations first..last of `found` as one part if its A²ML path passes,
    else split (`_split`)."""
    share = (last - first) / (len(found.s) - 1)  # of the found corridor's configurations
    knots = max(MIN_PART_KNOTS, math.ceil(share * found.knots))
    part = Corridor(arm, found.q[first : last + 1], knots, found.values[first : last + 1])
    built = build(part)
    if isinstance(built, str) and BETWEEN in built and len(part.s) < 2 * MIN_PART_POINTS:
        # too short to split: its A²ML path built at twice the knots, the spline between
        # them closer to the states
        values = found.values[first : last + 1]
        built = build(Corridor(arm, found.q[first : last + 1], 2 * knots, values))
    if not isinstance(built, str):
        return [(first, last, built)]
    return _split(arm, found, part, first, last, build, built, bound)


def timed_peaks(
    arm: Arm,
    part: Corridor,
    path: CorridorPath,
    symbols: Sequence[str],
    dt: float,
    velocity_fraction: float,
) -> dict[str, int]:
    """The speed peaks of each of `symbols` (ascii names) when `part`'s A²ML path is timed
    as its movement is in `via_trajectory` (eq. 9's bell, rest to rest), sampled every `dt`
    and counted by the likeness rule (`movements.movement_peaks`: the measure the motion
    report takes). `corridor_path` counts them along s on a coarser grid, where a shallow
    dip near the top of a long movement's profile can fall between its samples."""
    ends = (part.q[0], part.q[-1])
    timing = progress_timed(arm, path.spline, 0.0, dt, velocity_fraction, ends)
    series = kinematic_series(arm, timing.trajectory)
    whole = [(0, len(series.t) - 1)]
    return {symbol: max(movement_peaks(series.speed(symbol), whole)) for symbol in symbols}


def via_trajectory(
    arm: Arm, found: Corridor, path: ViaPath, dt: float, velocity_fraction: float
) -> tuple[JointTrajectory, list[float]]:
    """The via path's movements, each timed rest to rest by eq. 9's bell at its shortest
    duration within `velocity_fraction` of the limits, concatenated (the via samples once);
    and the times [s] of the via states."""
    times: list[np.ndarray] = []
    positions: list[np.ndarray] = []
    velocities: list[np.ndarray] = []
    vias: list[float] = []
    offset = 0.0
    for k, (first, last, part) in enumerate(path.parts):
        ends = (found.q[first], found.q[last])
        timing = progress_timed(arm, part.spline, 0.0, dt, velocity_fraction, ends)
        piece = timing.trajectory
        skip = 0 if k == 0 else 1  # the via sample ends the movement before
        times.append(offset + np.asarray(piece.t)[skip:])
        positions.append(np.asarray(piece.q)[skip:])
        velocities.append(np.asarray(piece.qd)[skip:])
        offset += timing.duration
        if k < path.movements - 1:
            vias.append(offset)
    trajectory = JointTrajectory(
        np.concatenate(times), np.concatenate(positions), np.concatenate(velocities)
    )
    return trajectory, vias
