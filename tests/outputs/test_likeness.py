"""The human-likeness measures: exact on analytic profiles (eq. 9's bell scores 2π², the
minimum-jerk profile √360, independent of amplitude and duration; two bumps are not
unimodal), and the QP against the GPM baseline on one wrist line, in one table."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.language import parse
from a2ml_tamp.motion.movements import count_prominent_peaks, movement_bounds
from a2ml_tamp.outputs.likeness import (
    BELL_NORMALISED_JERK,
    MINIMUM_JERK_NORMALISED_JERK,
    circular_range,
    likeness_table,
    motion_likeness,
    segment_likeness,
    speed_profile,
)
from a2ml_tamp.scene import CollisionWorld
from a2ml_tamp.trajectory import JointTrajectory

LINE = "Pw^p(linear, d=[0, 0, 1], S=0.1, T=2) +Pa Pw^-p(void, T=2)"


def _bell(t, distance, duration):
    return (distance / duration) * (1.0 - np.cos(2.0 * np.pi * t / duration))


def test_the_swivel_range_is_the_smallest_arc_holding_every_sample():
    """Across ±π, through a jump of a full turn, and a motion that sweeps the whole circle."""
    assert circular_range(np.radians([170.0, 180.0, -170.0])) == pytest.approx(
        (math.radians(170.0), math.radians(190.0))
    )
    jumped = np.radians([59.5, 80.0, 80.0 + 360.0, 100.0])  # an unwrapped jump of one turn
    assert circular_range(jumped) == pytest.approx((math.radians(59.5), math.radians(100.0)))
    sweep = np.linspace(0.0, 2.0 * math.pi, 361)[:-1]
    start, end = circular_range(sweep)
    assert end - start == pytest.approx(math.radians(359.0))
    assert circular_range(np.array([0.3])) == pytest.approx((0.3, 0.3))


@pytest.mark.parametrize("seed", range(40))
def test_peak_count_agrees_with_scipy_find_peaks(seed):
    """The numpy count against scipy's own definition, on noisy bumps with plateaus (values
    rounded to a coarse grid) and random thresholds."""
    from scipy.signal import find_peaks

    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 400))
    t = np.linspace(0.0, 1.0, n)
    x = np.sin(rng.uniform(1, 12) * np.pi * t) ** 2 + rng.normal(0.0, rng.uniform(0, 0.3), n)
    x = np.round(x, int(rng.integers(1, 4)))
    for prominence in (0.0, 0.01, 0.05, 0.2, 0.6):
        assert count_prominent_peaks(x, prominence) == len(find_peaks(x, prominence=prominence)[0])


@pytest.mark.parametrize(("distance", "duration"), [(0.1, 2.0), (0.5, 0.7), (2.0, 5.0)])
def test_eq9_bell_scores_two_pi_squared_whatever_its_size(distance, duration):
    t = np.linspace(0.0, duration, 2001)
    direction = np.array([0.6, 0.0, 0.8])
    profile = speed_profile(t, _bell(t, distance, duration)[:, None] * direction)
    assert profile.unimodal and profile.peaks == 1
    assert profile.peak_speed == pytest.approx(2 * distance / duration, rel=1e-6)
    assert profile.peak_time == pytest.approx(duration / 2, abs=duration / 1000)
    assert profile.path_length == pytest.approx(distance, rel=1e-6)
    assert profile.normalised_jerk == pytest.approx(BELL_NORMALISED_JERK, rel=2e-3)


def test_minimum_jerk_scores_root_360_and_rests_do_not_count():
    t = np.linspace(0.0, 1.0, 2001)
    speed = 30 * t**2 - 60 * t**3 + 30 * t**4  # d/dt of 10t³ − 15t⁴ + 6t⁵
    padded_t = np.concatenate([t, 1.0 + np.linspace(0.01, 0.5, 50)])  # then at rest
    padded = np.concatenate([speed, np.zeros(50)])
    profile = speed_profile(padded_t, padded)
    assert profile.normalised_jerk == pytest.approx(MINIMUM_JERK_NORMALISED_JERK, rel=2e-3)


def test_two_bumps_are_not_unimodal_but_small_ripples_are_ignored():
    t = np.linspace(0.0, 2.0, 801)
    two = np.where(t < 1.0, _bell(t, 0.1, 1.0), _bell(t - 1.0, 0.1, 1.0))
    assert speed_profile(t, two).peaks == 2 and not speed_profile(t, two).unimodal
    rippled = _bell(t, 0.1, 2.0) * (1.0 + 0.01 * np.sin(40 * t))
    assert speed_profile(t, rippled).unimodal
    still = speed_profile(t, np.zeros_like(t))
    assert still.peaks == 0 and still.normalised_jerk is None


def test_a_held_quantity_has_no_peak_however_it_wobbles():
    """A path-held wrist drifting at 0.4 mm/s (the QP's feedback corrections) is held, not
    two bells; the same two bumps at 20 times the speed (8 mm/s) are two peaks."""
    t = np.linspace(0.0, 2.0, 801)
    bumps = np.where(t < 1.0, _bell(t, 1.0, 1.0), 0.6 * _bell(t - 1.0, 1.0, 1.0))
    drift = speed_profile(t, 2e-4 * bumps)
    assert drift.peaks == 0 and drift.normalised_jerk is None
    assert drift.peak_speed == pytest.approx(4e-4, rel=1e-3)
    assert speed_profile(t, 4e-3 * bumps).peaks == 2


def _joint_motion(arm, joint_speed, t):
    """A trajectory from a posture off home whose joints all move along one direction at
    the given speed profile [rad/s] (positions its integral)."""
    direction = np.array([1.0, -0.6, 0.5, 0.8, -0.4, 0.3, 0.2])
    direction /= np.linalg.norm(direction)
    q0 = np.array(arm.home) + 0.3 * (0.5 * (arm.lower + arm.upper) - np.array(arm.home))
    travelled = np.concatenate([[0.0], np.cumsum(0.5 * (joint_speed[1:] + joint_speed[:-1]))])
    travelled *= t[1] - t[0]
    return JointTrajectory(t, q0 + np.outer(travelled, direction), np.outer(joint_speed, direction))


def test_two_rest_to_rest_bells_are_two_movements_of_one_peak_each():
    """A via stop (every joint at rest for one sample) splits the motion: the likeness rule
    counts each movement's own peaks; a deep dip that does not stop stays one movement of
    two peaks."""
    arm = load_arm("coman_right_arm")
    t = np.linspace(0.0, 2.0, 401)
    two = np.where(t < 1.0, _bell(t, 0.3, 1.0), _bell(t - 1.0, 0.2, 1.0))
    (a, b), (c, d) = movement_bounds(np.outer(two, np.ones(7)))  # the samples near rest out
    assert 0 <= a < 5 and 195 < b <= 200 <= c < 205 and 395 < d <= 400
    via = motion_likeness(arm, _joint_motion(arm, two, t))
    assert via.movements == 2 and via.joints.movement_peaks == (1, 1) and via.joints.unimodal
    assert via.wrist.movement_peaks == (1, 1) and via.wrist.unimodal
    data = segment_likeness(arm, _joint_motion(arm, two, t), ["Pw", "Ow"])
    assert data["movements"] == 2
    assert data["variables"]["Pw"]["movement_peaks"] == [1, 1]
    assert data["variables"]["Pw"]["peaks"] == 1
    dipped = two + 0.01  # the dip at t = 1 s: 0.01 rad/s, deep but no stop
    dipped[[0, -1]] = 0.0
    slow = motion_likeness(arm, _joint_motion(arm, dipped, t))
    assert slow.movements == 1 and slow.joints.peaks == 2 and not slow.joints.unimodal
    assert slow.wrist.peaks == 2


@pytest.fixture(scope="module")
def qp_and_gpm():
    """The QP (eq. 7) and the GPM baseline (eqs. 15–16) on one free wrist line, COMAN."""
    arm = load_arm("coman_right_arm")
    q0 = np.array(arm.home) + 0.5 * (0.5 * (arm.lower + arm.upper) - np.array(arm.home))
    world = CollisionWorld(arm)
    results = {}
    for name in ("qp", "gpm"):
        result = get_solver(name).solve(arm, world, parse(LINE), q0, time_budget=30)
        if name == "gpm" and result.status is SegmentStatus.UNSAFE:
            # the GPM limits nothing: its start jolt (below) breaks the acceleration limits
            assert result.stats["first_violation"]["kind"] == "acceleration_limit"
            assert result.stats["first_violation"]["time"] == 0.0
        else:
            assert result.status is SegmentStatus.REACHED, result.message
        results[name] = motion_likeness(arm, result.trajectory)
    return arm, results


def test_qp_and_gpm_on_one_wrist_line(qp_and_gpm):
    _, m = qp_and_gpm
    for name in ("qp", "gpm"):
        assert m[name].wrist.path_length == pytest.approx(0.1, abs=2e-3)
        assert m[name].wrist.peak_speed == pytest.approx(0.1, rel=0.02)  # 2D/T
        assert m[name].max_limit_excess == 0.0
    # the QP's wrist is eq. 9's bell; the GPM's null-space term k (I − J⁺J) ∇H jolts the
    # joints at the start (~4 rad/s at once), which shows as a first bump of the wrist
    assert m["qp"].wrist.unimodal and m["qp"].joints.unimodal
    assert not m["gpm"].wrist.unimodal and not m["gpm"].joints.unimodal
    assert m["qp"].wrist.normalised_jerk == pytest.approx(BELL_NORMALISED_JERK, rel=0.1)
    assert m["gpm"].joints.normalised_jerk > 2 * m["qp"].joints.normalised_jerk
    low, high = m["qp"].swivel_range
    assert high - low < math.radians(1.0)  # the QP holds θ_sw (void path)


def test_likeness_table_has_one_row_per_motion(qp_and_gpm):
    _, m = qp_and_gpm
    table = likeness_table([("A²ML (QP, eq. 7)", m["qp"]), ("GPM | baseline", m["gpm"])])
    lines = table.strip().splitlines()
    assert len(lines) == 4 and lines[1].startswith("|---")
    columns = [len(line.split(" | ")) for line in lines if not line.startswith("|---")]
    assert len(set(columns)) == 1  # the escaped | does not add a column
    assert lines[2].startswith("| A²ML (QP, eq. 7) | 2.0")
    assert "GPM \\| baseline" in lines[3]
    assert f"{m['gpm'].joints.normalised_jerk:.1f}" in lines[3]
    assert "yes (1)" in lines[2]


def test_a_joint_beyond_its_limit_is_measured():
    arm = load_arm("coman_right_arm")
    q = np.tile(arm.home, (3, 1))
    q[1, 3] = arm.upper[3] + 0.2
    trajectory = JointTrajectory(np.array([0.0, 0.5, 1.0]), q, np.zeros_like(q))
    assert motion_likeness(arm, trajectory).max_limit_excess == pytest.approx(0.2)


def test_the_result_reports_likeness_per_segment_action_and_task(tiny_data):
    lift, push, note = tiny_data["plan"]
    for action in (lift, push):
        for segment in action["segments"]:
            report = segment["likeness"]
            assert report["wrist"]["unimodal"] and report["joints"]["unimodal"]
            assert report["wrist"]["normalised_jerk"] == pytest.approx(
                BELL_NORMALISED_JERK, rel=0.1
            )
        low, high = action["likeness"]["swivel_range"]
        assert low <= high
    assert note["likeness"] is None
    reference = push["segments"][0]["reference"]["primitives"]
    wrist = next(p for p in reference if p["variable"] == "Pw")
    assert wrist["kind"] == "path" and wrist["distance"] == pytest.approx(0.08)
    np.testing.assert_allclose(np.subtract(wrist["end"], wrist["start"]), [0, 0.08, 0], atol=1e-12)
    assert push["segments"][0]["likeness"]["wrist"]["peak_speed"] == pytest.approx(
        wrist["peak_speed"], rel=0.02
    )
    task = tiny_data["likeness"]["task"]
    # two actions, rest to rest: two movements of one bell each (peaks count per movement)
    assert task["movements"] == 2 and task["wrist"]["movement_peaks"] == [1, 1]
    assert task["wrist"]["peaks"] == 1 and task["wrist"]["unimodal"]
    assert "normalised_jerk" in tiny_data["likeness"]["definitions"]
