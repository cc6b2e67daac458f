"""Recognition: features and fitted parameters of known motions; the text parses."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from a2ml_tamp.cli import main
from a2ml_tamp.language import Axis, Kind, Linear, StateVariable
from a2ml_tamp.transfer import describe, parse_description
from a2ml_tamp.transfer.recognition import fit_angle, fit_orientation, fit_position

from .conftest import STROKES


@pytest.mark.parametrize("noise", [0.0, 0.002])
def test_minimum_jerk_strokes_are_linear_wrist_paths(coman, strokes_recording, noise):
    recording = strokes_recording.with_noise(noise, 3) if noise else strokes_recording
    description = describe(coman, recording)
    assert len(description.segments) == len(STROKES)
    for fit, step in zip(description.segments, STROKES, strict=True):
        assert fit.space.value == "CPSA"
        features = {f.variable: f for f in fit.fits}
        wrist = features[StateVariable.P_W].basic
        assert isinstance(wrist.feature, Linear)
        direction = np.asarray(wrist.feature.direction)
        truth = np.asarray(step) / np.linalg.norm(step)
        assert np.degrees(np.arccos(np.clip(direction @ truth, -1, 1))) < 3.0
        assert wrist.size == pytest.approx(np.linalg.norm(step), abs=0.004)
        assert features[StateVariable.O_W].feature == "void"
        assert features[StateVariable.THETA_SW].feature == "void"
        assert all(f.error <= f.tolerance for f in fit.fits)


def test_the_text_is_a2ml_the_parser_accepts(tmp_path, coman, strokes_recording, capsys):
    description = describe(coman, strokes_recording.with_noise(0.002, 0))
    text = description.text()
    assert "# MS1:" in text and "mm" in text  # the fit errors as comments
    assert parse_description(text) == description.task
    path = tmp_path / "strokes.a2ml"
    path.write_text(text)
    assert main(["parse", str(path)]) == 0
    assert "Pw=(linear" in capsys.readouterr().out


def test_a_turn_about_r_is_named_and_a_fitted_axis_is_kept():
    shoulder = Rotation.from_euler("xyz", [0.3, -0.2, 0.5]).as_matrix()
    angles = np.linspace(0.0, 0.6, 50)
    about_r = Rotation.from_rotvec(angles[:, None] * shoulder[:, 0]) * Rotation.from_matrix(
        shoulder
    )
    fit = fit_orientation(about_r.as_matrix(), StateVariable.O_S, shoulder, 1.0)
    assert fit.basic.feature.axis is Axis.R
    assert fit.basic.size == pytest.approx(0.6, abs=1e-4)
    assert fit.error < 1e-6
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    other = Rotation.from_rotvec(-angles[:, None] * axis)
    fit = fit_orientation(other.as_matrix(), StateVariable.O_W, shoulder, 1.0)
    assert np.allclose(fit.basic.feature.axis, -axis, atol=1e-4)  # turned about −axis
    assert fit.basic.size == pytest.approx(0.6, abs=1e-4)  # S ≥ 0 about the fitted axis


def test_paths_that_break_their_feature_are_goals_with_their_error():
    t = np.linspace(0.0, 1.0, 60)
    arc = np.column_stack([np.cos(np.pi * t), np.sin(np.pi * t), 0 * t]) * 0.1
    fit = fit_position(arc, 1.0)
    assert fit.basic.kind is Kind.GOAL and fit.error == pytest.approx(0.1, abs=2e-3)
    there_and_back = 0.5 * np.sin(np.pi * t) + 0.1 * t
    fit = fit_angle(there_and_back, StateVariable.THETA_E, 1.0)
    assert fit.basic.kind is Kind.GOAL and fit.basic.goal == pytest.approx(0.1, abs=1e-5)
    assert fit.error == pytest.approx(0.5, abs=0.05)
    still = fit_angle(0.001 * np.sin(9 * t), StateVariable.THETA_SW, 1.0)
    assert still.feature == "void"
