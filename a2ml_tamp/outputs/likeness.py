"""How human-like a joint motion is: the measures of the plan result's likeness report.

Rule 5 of the paper (sec. 4.1, after Flash & Hogan and Morasso): a human reaching motion
has a unimodal, bell-shaped speed profile; A²ML gives every primitive the cosine profile of
eq. 9. For a motion (a segment or an action) the report gives, for the wrist centre W
(x = P_w [m]) and for the joint vector (x = Q [rad]):

- **movements**: the motion is split at its internal rests, the samples at which every
  joint's speed is at most `REST_SPEED` (1 mrad/s: a stop, as at a via state, where eq. 9's
  bell ends one movement and the next begins; a slow dip of a moving arm is not one). A
  movement runs rest to rest, as in Flash & Hogan's via-point movements (1985), and the
  peaks are counted per movement;
- **unimodal**: in every movement, the speed |x'(t)| has at most one peak whose prominence
  is at least `PEAK_PROMINENCE` (5 %) of that movement's highest speed (zero speed is
  assumed before and after the movement's samples, so a profile that starts or ends at its
  maximum counts that maximum as a peak), and one in some movement; `peaks` is the most
  peaks of one movement, `movement_peaks` each movement's; a quantity whose speed never
  reaches `HELD_SPEED` (5 mm/s or 5 mrad/s) within a movement is held there: no peak;
- **peak speed** [m/s or rad/s] and when it occurs [s, from the motion's start];
- **normalised jerk** (dimensionless; Hogan & Sternad 2009, "Sensitivity of smoothness
  measures to movement duration, amplitude and arrests"):

      NJ = sqrt( ½ ∫ |x'''(t)|² dt · T⁵ / L² ),

  T the duration of the motion (from the last sample at rest before it moves to the first
  sample at rest after it; "at rest": speed below `REST_FRACTION` of its peak), L = ∫|x'| dt
  its path length. The jerk x''' is the second time derivative of the sampled velocity
  (central differences, `numpy.gradient`). Independent of amplitude and duration: eq. 9's
  cosine profile along a line scores 2π² ≈ 19.74 (`BELL_NORMALISED_JERK`), the minimum-jerk
  profile √360 ≈ 18.97; jerkier motions score higher.

Besides: the swivel angle θ_sw and elbow angle α ranges [rad], and the largest excess [rad]
of a joint beyond its position limits (zero for any validated plan; the GPM baseline's
figs. 10–12 failure shows here).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.motion.kinematic_series import (
    PEAK_PROMINENCE,
    KinematicSeries,
    kinematic_series,
)
from a2ml_tamp.motion.movements import (
    HELD_SPEED,
    REST_SPEED,
    movement_bounds,
    movement_peaks,
)
from a2ml_tamp.trajectory import JointTrajectory

REST_FRACTION = 1e-6
"""A sample whose speed is below this fraction of the peak speed is at rest."""
BELL_NORMALISED_JERK = 2.0 * math.pi**2
"""NJ of eq. 9's cosine profile along a straight line: sqrt(½ · 8π⁴) = 2π²."""
MINIMUM_JERK_NORMALISED_JERK = math.sqrt(360.0)
"""NJ of the minimum-jerk profile (Flash & Hogan 1985), the smoothest point-to-point motion."""

DEFINITIONS = {
    "movements": (
        "the motion's parts rest to rest: it is split at its internal rests, the samples at "
        f"which every joint's speed is at most {REST_SPEED:g} rad/s (via stops)"
    ),
    "unimodal": (
        f"in every movement the speed has at most one peak of prominence >= {PEAK_PROMINENCE:g}"
        " x that movement's maximum, and one in some movement (zero speed assumed before and "
        "after the movement); peaks is the most of one movement; a speed that never reaches "
        f"{HELD_SPEED:g} m/s (or rad/s) within a movement is held there: no peak"
    ),
    "normalised_jerk": (
        "sqrt(0.5 * integral(|x'''|^2 dt) * T^5 / L^2), dimensionless; x = P_w [m] (wrist) or "
        "Q [rad] (joints); T the moving duration (samples with speed above "
        f"{REST_FRACTION:g} x peak, widened by one sample each side), L the path length; "
        f"eq. 9's cosine profile on a line gives 2*pi^2 = {BELL_NORMALISED_JERK:.2f}, "
        f"minimum jerk {MINIMUM_JERK_NORMALISED_JERK:.2f}"
    ),
    "wrist": "the wrist centre W: speed |P_w'| [m/s], path length [m]",
    "joints": "the joint vector Q: speed |Q'| (Euclidean norm) [rad/s], path length [rad]",
    "swivel_range": (
        "[start, end] of the smallest arc that holds every swivel angle theta_sw of the motion "
        "[rad]: start in (-pi, pi], end - start its span (the swivel angle is circular and "
        "jumps where the wrist passes the swivel reference axis)"
    ),
    "elbow_range": "[min, max] of the elbow angle alpha = theta_e over the motion [rad]",
    "max_limit_excess": "largest distance of a joint beyond its position limits [rad]",
}


@dataclass(frozen=True)
class SpeedProfile:
    """The speed profile of one quantity over a motion (module docstring)."""

    peak_speed: float
    """[m/s] or [rad/s]."""
    peak_time: float
    """[s] from the start of the motion's samples."""
    peaks: int
    """The most peaks of one movement (prominence >= PEAK_PROMINENCE x that movement's
    highest speed)."""
    path_length: float
    """[m] or [rad]: ∫ speed dt."""
    normalised_jerk: float | None
    """Dimensionless; None when the quantity does not move (or too few samples)."""
    movement_peaks: tuple[int, ...] = ()
    """The peaks of each movement (rest to rest), in order."""

    @property
    def unimodal(self) -> bool:
        return self.peaks == 1

    @property
    def movements(self) -> int:
        return max(1, len(self.movement_peaks))

    def to_data(self) -> dict[str, Any]:
        return {
            "unimodal": self.unimodal,
            "peaks": self.peaks,
            "movements": self.movements,
            "movement_peaks": list(self.movement_peaks),
            "peak_speed": self.peak_speed,
            "peak_time": self.peak_time,
            "path_length": self.path_length,
            "normalised_jerk": self.normalised_jerk,
        }


@dataclass(frozen=True)
class MotionLikeness:
    """The human-likeness measures of one motion (module docstring)."""

    duration_s: float
    wrist: SpeedProfile
    joints: SpeedProfile
    swivel_range: tuple[float, float]
    """[rad] (start, end) of the smallest arc holding every θ_sw (`circular_range`)."""
    elbow_range: tuple[float, float]
    """[rad] (min, max) of α."""
    max_limit_excess: float
    """[rad] largest excess of a joint beyond its position limits (0 within them)."""

    @property
    def movements(self) -> int:
        """The motion's movements, rest to rest (`movement_bounds`)."""
        return self.joints.movements

    def to_data(self) -> dict[str, Any]:
        return {
            "duration_s": self.duration_s,
            "movements": self.movements,
            "wrist": self.wrist.to_data(),
            "joints": self.joints.to_data(),
            "swivel_range": list(self.swivel_range),
            "elbow_range": list(self.elbow_range),
            "max_limit_excess": self.max_limit_excess,
        }


def circular_range(angles: np.ndarray) -> tuple[float, float]:
    """(start, end) [rad] of the smallest arc that holds every angle: the circle less its
    largest gap between neighbouring angles; start in (−π, π], end − start in [0, 2π)."""
    ordered = np.sort(np.mod(np.asarray(angles, dtype=float), 2.0 * math.pi))
    if ordered.size == 0:
        return (0.0, 0.0)
    gaps = np.diff(ordered, append=ordered[0] + 2.0 * math.pi)
    widest = int(np.argmax(gaps))
    start = float(ordered[(widest + 1) % ordered.size])
    span = 2.0 * math.pi - float(gaps[widest])
    start = math.remainder(start, 2.0 * math.pi)
    return (start, start + span)


def speed_profile(
    t: np.ndarray, velocity: np.ndarray, bounds: Sequence[tuple[int, int]] | None = None
) -> SpeedProfile:
    """The profile of a sampled velocity (n,) or (n, k) at strictly increasing times t [s],
    its peaks counted in each movement of `bounds` (`movement_bounds`; None: the samples
    are one movement)."""
    t = np.asarray(t, dtype=float)
    v = np.asarray(velocity, dtype=float)
    v = v[:, None] if v.ndim == 1 else v
    if v.shape[0] != t.shape[0]:
        raise A2mlError(f"{t.shape[0]} times but {v.shape[0]} velocity samples")
    speed = np.linalg.norm(v, axis=1)
    if t.shape[0] < 2 or not np.any(speed > 0.0):
        return SpeedProfile(0.0, 0.0, 0, 0.0, None)
    top = int(np.argmax(speed))
    peak = float(speed[top])
    length = float(np.trapezoid(speed, t))
    movements = [(0, t.shape[0] - 1)] if bounds is None else list(bounds)
    if peak < HELD_SPEED:
        held = tuple(0 for _ in movements)
        return SpeedProfile(peak, float(t[top] - t[0]), 0, length, None, held)
    each = movement_peaks(speed, movements)
    jerk = _normalised_jerk(t, v, speed, peak)
    return SpeedProfile(peak, float(t[top] - t[0]), max(each), length, jerk, each)


def _normalised_jerk(t: np.ndarray, v: np.ndarray, speed: np.ndarray, peak: float) -> float | None:
    moving = np.nonzero(speed > REST_FRACTION * peak)[0]
    first, last = max(int(moving[0]) - 1, 0), min(int(moving[-1]) + 1, len(t) - 1)
    if last - first < 3:
        return None
    times, window = t[first : last + 1], v[first : last + 1]
    duration = float(times[-1] - times[0])
    length = float(np.trapezoid(speed[first : last + 1], times))
    if not (duration > 0.0 and length > 0.0):
        return None
    acceleration = np.gradient(window, times, axis=0, edge_order=2)
    jerk = np.gradient(acceleration, times, axis=0, edge_order=2)
    integral = float(np.trapezoid(np.sum(jerk * jerk, axis=1), times))
    return math.sqrt(0.5 * integral * duration**5 / length**2)


def likeness_of_series(arm: Arm, series: KinematicSeries) -> MotionLikeness:
    """The measures of a motion from its task-space series (see `kinematic_series`)."""
    excess = np.maximum(series.q - arm.upper, arm.lower - series.q)
    bounds = movement_bounds(series.qd)
    return MotionLikeness(
        duration_s=float(series.t[-1] - series.t[0]),
        wrist=speed_profile(series.t, series.P_w_rate, bounds),
        joints=speed_profile(series.t, series.qd, bounds),
        swivel_range=circular_range(series.theta_sw),
        elbow_range=(float(np.min(series.alpha)), float(np.max(series.alpha))),
        max_limit_excess=float(max(0.0, np.max(excess))),
    )


def motion_likeness(arm: Arm, trajectory: JointTrajectory) -> MotionLikeness:
    """The human-likeness measures of a joint trajectory on `arm` (module docstring)."""
    return likeness_of_series(arm, kinematic_series(arm, trajectory))


def segment_likeness(
    arm: Arm, trajectory: JointTrajectory, variables: Sequence[str]
) -> dict[str, Any]:
    """The likeness report of one segment's own trajectory: the motion's measures
    (`motion_likeness`), the speed profile of each of the segment's goal-directed variables
    (`variables`: ascii names; eq. 9 gives each one bell), the normalised jerks against the
    minimum-jerk profile's (Flash & Hogan 1985: 1.0 is the smoothest point-to-point motion),
    and the path lengths against the straight distances in joint space [rad] and in the
    wrist's [m]. Peaks are counted per movement (rest to rest, `movement_bounds`: a via
    path's movements each have their own bell)."""
    series = kinematic_series(arm, trajectory)
    data = likeness_of_series(arm, series).to_data()
    bounds = movement_bounds(series.qd)
    data["variables"] = {
        symbol: speed_profile(series.t, series.speed(symbol), bounds).to_data()
        for symbol in variables
    }
    for key in ("wrist", "joints"):
        jerk = data[key]["normalised_jerk"]
        data[key]["jerk_vs_minimum_jerk"] = (
            None if jerk is None else jerk / MINIMUM_JERK_NORMALISED_JERK
        )
    joint_straight = float(np.linalg.norm(series.q[-1] - series.q[0]))
    wrist_straight = float(np.linalg.norm(series.P_w[-1] - series.P_w[0]))
    data["path"] = {
        "joint_path": data["joints"]["path_length"],
        "joint_straight": joint_straight,
        "joint_ratio": _ratio(data["joints"]["path_length"], joint_straight),
        "wrist_path": data["wrist"]["path_length"],
        "wrist_straight": wrist_straight,
        "wrist_ratio": _ratio(data["wrist"]["path_length"], wrist_straight),
    }
    return data


def _ratio(length: float, straight: float) -> float | None:
    return None if straight < 1e-9 else length / straight


def likeness_summary(segments: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """The task's summary of its segments' reports (`segment_likeness`): how many have a
    unimodal wrist speed, and every goal variable unimodal, the most peaks of one, the largest
    path ratios and the median normalised jerk of the wrist against the minimum jerk."""
    moving = [s for s in segments if s["wrist"]["peaks"] > 0 or s["joints"]["peaks"] > 0]
    jerks = sorted(
        s["wrist"]["jerk_vs_minimum_jerk"]
        for s in moving
        if s["wrist"].get("jerk_vs_minimum_jerk") is not None
    )
    ratios = [s["path"]["joint_ratio"] for s in moving if s["path"]["joint_ratio"] is not None]
    return {
        "segments": len(segments),
        "moving_segments": len(moving),
        "wrist_unimodal": sum(s["wrist"]["peaks"] <= 1 for s in moving),
        "all_variables_unimodal": sum(
            s["wrist"]["peaks"] <= 1 and all(v["peaks"] <= 1 for v in s["variables"].values())
            for s in moving
        ),
        "most_wrist_peaks": max((s["wrist"]["peaks"] for s in moving), default=0),
        "largest_joint_path_ratio": max(ratios, default=None),
        "median_wrist_jerk_vs_minimum_jerk": (float(np.median(jerks)) if jerks else None),
    }


def _jerk(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f}"


def _yes(profile: SpeedProfile) -> str:
    return f"yes ({profile.peaks})" if profile.unimodal else f"no ({profile.peaks})"


def likeness_table(rows: Sequence[tuple[str, MotionLikeness]]) -> str:
    """A Markdown table comparing motions, one row per (label, likeness), e.g. the A²ML
    result and the GPM baseline on the figs. 10–12 case. Angles in degrees; the number of
    speed peaks in parentheses; NJ is the normalised jerk (module docstring)."""
    header = (
        "| motion | T [s] | wrist unimodal | wrist NJ | wrist peak [m/s] | joints unimodal "
        "| joints NJ | joints peak [rad/s] | swivel range [°] | elbow range [°] "
        "| beyond limits [°] |"
    )
    lines = [header, "|" + "---|" * 11]
    for label, m in rows:
        swivel = f"{math.degrees(m.swivel_range[0]):.1f} … {math.degrees(m.swivel_range[1]):.1f}"
        elbow = f"{math.degrees(m.elbow_range[0]):.1f} … {math.degrees(m.elbow_range[1]):.1f}"
        cells = [
            label.replace("|", "\\|"),
            f"{m.duration_s:.2f}",
            _yes(m.wrist),
            _jerk(m.wrist.normalised_jerk),
            f"{m.wrist.peak_speed:.3f}",
            _yes(m.joints),
            _jerk(m.joints.normalised_jerk),
            f"{m.joints.peak_speed:.3f}",
            swivel,
            elbow,
            f"{math.degrees(m.max_limit_excess):.1f}",
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
