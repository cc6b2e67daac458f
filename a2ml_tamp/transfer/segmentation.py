"""Movement segments of a recording: split at the speed minima of the arm's CPSA/HAT variables.

Every segment the planner executes follows eq. 9's bell-shaped speed (a human reach does
too, Rule 5): the arm's normalised speed s(t) (`StateSeries.normalised_speed`) rises and
falls once per segment. So the recording is cut

1. where the arm rests: s below `REST_FRACTION` of the recording's peak speed;
2. at the deep minima of s in between (scipy's `find_peaks` on −s): a minimum whose depth
   (prominence) is at least `MIN_RELATIVE_DEPTH` of the lower of the maxima around it,
   and at least `MIN_SEGMENT_DURATION` from the next cut. Such a minimum is a stop too
   (+Se) when s drops below `STOP_FRACTION` of the lower of its two segments' maxima: the
   arm (nearly) stops; otherwise the segments connect transitionally (+Tr): eq. A.1's
   blend of two bells over a 20 % overlap leaves 7–20 % of the peak at the minimum.

Segments shorter than `MIN_SEGMENT_DURATION` or travelling less than `MIN_TRAVEL` (the
integral of s) are noise and are dropped. The thresholds are relative to the recording's
peak speed, so they do not depend on how fast it was made; the smoothing of the series
(`a2ml_tamp.transfer.series`) keeps sampling noise from making minima.

Each segment's duration T and the +Tr overlaps come from eq. 9: a cosine bell of peak
speed v travelling D lasts T = 2D/v. The bell is centred on the centroid of the speed; the
overlap of two neighbours is how far the first bell reaches past the start of the second;
an overlap under `MIN_OVERLAP_FRACTION` of the shorter T counts as a stop (+Se): sampling
noise can lift a stop's minimum above `STOP_FRACTION`, never its bells apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import trapezoid
from scipy.signal import find_peaks

from a2ml_tamp.transfer.series import StateSeries

REST_FRACTION = 0.02  # s below this fraction of the recording's peak speed: at rest
MIN_RELATIVE_DEPTH = 0.5  # a cut's minimum is this fraction of the lower neighbour max deep
STOP_FRACTION = 0.05  # a minimum below this fraction of the lower neighbour max: a stop (+Se)
MIN_SEGMENT_DURATION = 0.3  # [s]
MIN_TRAVEL = 0.02  # integral of the normalised speed [1 ≈ 0.3 m or 1 rad]
MAX_OVERLAP_FRACTION = 0.45  # an overlap stays below this fraction of either neighbour's T
MIN_OVERLAP_FRACTION = 0.1  # a transition overlapping less than this of the shorter T: a stop


@dataclass(frozen=True)
class Window:
    """One movement segment of a recording: samples start..stop (inclusive) of the series;
    `duration` T [s] and `centre` [s] (time) of its eq. 9 bell; `after`: how it connects to the
    next window ("rest": +Se, "transition": +Tr), None for the last; `overlap` [s] with the
    next (0 after a rest)."""

    start: int
    stop: int
    duration: float
    centre: float
    after: str | None = None
    overlap: float = 0.0


def segment_series(series: StateSeries) -> tuple[Window, ...]:
    """The movement segments of `series` in time order (module docstring)."""
    speed = series.normalised_speed()
    t = series.t
    dt = float(t[1] - t[0])
    peak = float(speed.max()) if len(speed) else 0.0
    if peak <= 0.0:
        return ()
    moving = speed >= REST_FRACTION * peak
    runs = _runs(moving)
    minimum_samples = max(1, round(MIN_SEGMENT_DURATION / dt))
    pieces: list[tuple[int, int, str | None]] = []  # start, stop, connection to the next
    for run_start, run_stop in runs:
        cuts = _minima(speed, run_start, run_stop, minimum_samples)
        bounds = [run_start, *(c for c, _ in cuts), run_stop]
        kinds = [kind for _, kind in cuts] + ["rest"]
        for a, b, kind in zip(bounds, bounds[1:], kinds, strict=False):
            pieces.append((a, b, kind))
    kept = [
        piece
        for piece in pieces
        if (piece[1] - piece[0]) * dt >= MIN_SEGMENT_DURATION
        and float(trapezoid(speed[piece[0] : piece[1] + 1], dx=dt)) >= MIN_TRAVEL
    ]
    if not kept:
        return ()
    kept = _extend_to_rest(kept, runs, len(speed))
    windows = [_bell(series.t, speed, a, b, after) for a, b, after in kept]
    return _with_overlaps(windows)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, stop) inclusive of each run of True in `mask`."""
    edges = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    starts = np.flatnonzero(edges == 1)
    stops = np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), stops.tolist(), strict=True))


def _minima(
    speed: np.ndarray, start: int, stop: int, minimum_samples: int
) -> list[tuple[int, str]]:
    """(index, "rest" | "transition") of the deep speed minima strictly inside [start, stop].

    A minimum is deep by its prominence (scipy: how far it lies below the lower of the
    highest maxima on either side, up to a deeper minimum); whether the arm stops there is
    judged against the maxima of its own two neighbouring segments."""
    inside = speed[start : stop + 1]
    if len(inside) < 3:
        return []
    found, properties = find_peaks(-inside, prominence=0.0, distance=minimum_samples)
    cuts = []
    for index, depth in zip(found, properties["prominences"], strict=True):
        valley = float(inside[index])
        neighbour = valley + float(depth)
        if neighbour <= 0.0 or depth < MIN_RELATIVE_DEPTH * neighbour:
            continue
        cut = start + int(index)
        if cut - start >= minimum_samples and stop - cut >= minimum_samples:
            cuts.append(cut)
    bounds = [start, *cuts, stop]
    kinds = []
    for before, cut, after in zip(bounds, bounds[1:], bounds[2:], strict=False):
        lower = min(float(speed[before : cut + 1].max()), float(speed[cut : after + 1].max()))
        kinds.append("rest" if float(speed[cut]) < STOP_FRACTION * lower else "transition")
    return list(zip(cuts, kinds, strict=True))


def _extend_to_rest(
    pieces: list[tuple[int, int, str | None]], runs: list[tuple[int, int]], count: int
) -> list[tuple[int, int, str | None]]:
    """Pieces that start or end at rest reach into the rest on that side, half way to the
    next motion (or to the recording's end): their start and end values are those at rest."""
    out = []
    for i, (a, b, after) in enumerate(pieces):
        before_rest = i == 0 or pieces[i - 1][2] == "rest"
        if before_rest:
            previous_end = pieces[i - 1][1] if i > 0 else 0
            a = (previous_end + a + 1) // 2 if i > 0 else 0
        if after == "rest":
            following = pieces[i + 1][0] if i + 1 < len(pieces) else count - 1
            b = (b + following) // 2 if i + 1 < len(pieces) else count - 1
        out.append((a, b, after))
    return out


def _bell(t: np.ndarray, speed: np.ndarray, a: int, b: int, after: str | None) -> Window:
    """Eq. 9's bell of a window: T = 2D/v (D the travel, v the peak speed), centred on the
    speed's centroid (a bell is symmetric; the centroid, unlike the peak, is not moved by
    noise on the bell's flat top)."""
    part = speed[a : b + 1]
    times = t[a : b + 1]
    travel = float(trapezoid(part, times))
    top = float(part.max())
    duration = 2.0 * travel / top if top > 0 else float(t[b] - t[a])
    centre = float(trapezoid(part * times, times) / travel) if travel > 0 else float(t[a])
    return Window(a, b, duration, centre, after)


def _with_overlaps(windows: list[Window]) -> tuple[Window, ...]:
    """Each window with the overlap of its bell and the next one's (0 after a rest); the
    last window connects to nothing."""
    out = []
    for i, window in enumerate(windows):
        if i == len(windows) - 1:
            out.append(Window(window.start, window.stop, window.duration, window.centre))
            continue
        following = windows[i + 1]
        overlap, after = 0.0, window.after
        if after == "transition":
            end = window.centre + window.duration / 2.0
            begin = following.centre - following.duration / 2.0
            shorter = min(window.duration, following.duration)
            overlap = float(np.clip(end - begin, 0.0, MAX_OVERLAP_FRACTION * shorter))
            if overlap < MIN_OVERLAP_FRACTION * shorter:
                overlap, after = 0.0, "rest"
        out.append(
            Window(window.start, window.stop, window.duration, window.centre, after, overlap)
        )
    return tuple(out)
