"""The likeness rule's count of speed peaks, per movement.

A motion is split at its internal rests, the samples at which every joint's speed is at
most `REST_SPEED` (a stop, as at a via state, where eq. 9's bell ends one movement and the
next begins), into movements rest to rest, as Flash & Hogan's via-point movements (1985).
In each movement a speed profile's peaks are the local maxima whose prominence is at least
`PEAK_PROMINENCE` of that movement's highest speed (zero speed assumed before and after);
a speed that never reaches `HELD_SPEED` there is held: no peak. The likeness report, the
benchmarks and the planner's own acceptance of a rebuilt motion count by these functions.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from a2ml_tamp.motion.kinematic_series import PEAK_PROMINENCE

HELD_SPEED = 0.005
"""[m/s or rad/s] a quantity whose highest speed stays below this is held, not moved: no peak
is counted (a path-held 'void' wrist drifts at a fraction of a mm/s by the QP's feedback
corrections; eq. 9 gives it no bell, and its wobble is not one)."""
REST_SPEED = 1e-3
"""[rad/s] a sample at which every joint's speed is at most this is at rest; the internal
rests split a motion into movements (module docstring). eq. 9's bell leaves rest like τ²,
so the few samples around a stop are at rest too; a moving arm's dip is far above this."""


def count_prominent_peaks(x: np.ndarray, prominence: float) -> int:
    """The number of local maxima of the 1-D signal x whose topographic prominence is at least
    `prominence` (the definitions of `scipy.signal.find_peaks`: a plateau is one maximum; a
    peak's prominence is its height above the higher of the two lowest points reached before
    the signal rises above it or ends, on either side). Equal neighbours are merged first, so
    the maxima are the strict ones of the merged signal."""
    x = np.asarray(x, dtype=float)
    merged = x[np.concatenate([[True], x[1:] != x[:-1]])]
    rises = merged[1:] > merged[:-1]
    maxima = np.flatnonzero(rises[:-1] & ~rises[1:]) + 1
    count = 0
    for p in maxima.tolist():
        height = merged[p]
        left = np.flatnonzero(merged[:p] > height)
        right = np.flatnonzero(merged[p + 1 :] > height)
        left_base = merged[(left[-1] + 1 if left.size else 0) : p].min()
        right_base = merged[p + 1 : (p + 1 + right[0] if right.size else merged.size)].min()
        count += int(height - max(left_base, right_base) >= prominence)
    return count


def movement_bounds(qd: np.ndarray) -> list[tuple[int, int]]:
    """The movements of a motion with joint velocities qd (n, k): (first, last) sample
    indices of each, from the rest sample before it to the rest sample after it (or the
    motion's ends); a rest is a sample at which every joint's speed is at most
    `REST_SPEED`. One movement, the whole motion, when no sample moves."""
    qd = np.asarray(qd, dtype=float)
    n = qd.shape[0]
    moving = np.flatnonzero(np.max(np.abs(qd), axis=1) > REST_SPEED) if n else np.array([])
    if moving.size == 0:
        return [(0, max(n - 1, 0))]
    runs = np.split(moving, np.flatnonzero(np.diff(moving) > 1) + 1)
    return [(max(int(run[0]) - 1, 0), min(int(run[-1]) + 1, n - 1)) for run in runs]


def movement_peaks(speed: np.ndarray, bounds: Sequence[tuple[int, int]]) -> tuple[int, ...]:
    """The likeness rule's peaks of `speed` within each movement (its own highest speed;
    none where it stays below `HELD_SPEED`)."""
    out = []
    for first, last in bounds:
        window = speed[first : last + 1]
        top = float(np.max(window))
        if top < HELD_SPEED:
            out.append(0)
            continue
        padded = np.concatenate([[0.0], window, [0.0]])
        out.append(count_prominent_peaks(padded, PEAK_PROMINENCE * top))
    return tuple(out)


def most_peaks(speed: np.ndarray, qd: np.ndarray) -> int:
    """The most peaks of `speed` (n,) in one movement of the motion with joint velocities
    qd (n, k) (`movement_bounds`, `movement_peaks`)."""
    return max(movement_peaks(np.asarray(speed, dtype=float), movement_bounds(qd)))
