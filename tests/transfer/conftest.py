"""Shared recordings for the transfer tests: minimum-jerk strokes through IK (not plans of
ours) and a plan of ours (plan_action on COMAN), each built once per session."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm, plan_action
from a2ml_tamp.transfer import Recording, WristPose, minimum_jerk_recording

PLANNED_ACTION = """Pw^p(linear, d=[0, 0, 1], S=0.08) +Pa Pw^-p(void)
 +Tr Os theta_e Ow^p(Os=(rotation, axis=r, S=0.3), theta_e=void, Ow=void)
 +Tr Os theta_e Ow^p(Os=void, theta_e=(monotonic, S=-0.4), Ow=(rotation, axis=l, S=-0.4))"""
"""Three segments of three kinds: a vertical wrist line (CPSA), the upper arm turning about
its own axis r, the elbow flexing with the hand following it about l (HAT)."""

STROKES = ((0.0, 0.0, 0.08), (0.0, 0.06, 0.0), (0.04, 0.0, -0.05))
"""Wrist displacements [m] of the minimum-jerk recording's strokes, from COMAN's home."""


@pytest.fixture(scope="session")
def coman():
    return load_arm("coman_right_arm")


@pytest.fixture(scope="session")
def strokes_recording(coman) -> Recording:
    """Three minimum-jerk wrist strokes of COMAN (orientation and θ_sw held), through IK."""
    home = coman.cpsa(coman.home)
    poses = [WristPose(tuple(home.P_w), home.O_w, home.theta_sw)]
    for step in STROKES:
        last = np.asarray(poses[-1].P_w)
        poses.append(WristPose(tuple(last + np.asarray(step)), home.O_w, home.theta_sw))
    return minimum_jerk_recording(coman, poses, [1.0, 0.9, 1.1])


@pytest.fixture(scope="session")
def planned(coman):
    """PLANNED_ACTION planned on COMAN from its home: the ActionResult and its recording."""
    result = plan_action(coman, None, coman.home, PLANNED_ACTION)
    assert result.ok, result.message
    recording = Recording(result.trajectory.t, result.trajectory.q, "<plan>", coman.name)
    return result, recording


def signature(description) -> list[tuple[str, tuple[tuple[str, str], ...]]]:
    """(space, ((variable, feature), ...)) per segment: the primitive sequence."""
    return [
        (fit.space.value, tuple((f.variable.symbol, f.feature) for f in fit.fits))
        for fit in description.segments
    ]
