"""Segmentation: the series' rates against finite differences; strokes found with noise."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp.transfer import segment_series, state_series
from a2ml_tamp.transfer.series import SAMPLE_STEP

from .conftest import STROKES


def test_rates_are_the_derivatives_of_the_variables(coman, strokes_recording):
    series = state_series(coman, strokes_recording)
    inner = slice(20, -20)
    finite = np.gradient(series.P_w, SAMPLE_STEP, axis=0)
    np.testing.assert_allclose(series.P_w_rate[inner], finite[inner], atol=2e-3)
    finite_e = np.gradient(series.theta_e, SAMPLE_STEP)
    np.testing.assert_allclose(series.theta_e_rate[inner], finite_e[inner], atol=2e-2)


@pytest.mark.parametrize("noise", [0.0, 0.001, 0.003])
@pytest.mark.parametrize("seed", [0, 1])
def test_each_stroke_is_one_segment_even_with_noise(coman, strokes_recording, noise, seed):
    recording = strokes_recording.with_noise(noise, seed) if noise else strokes_recording
    windows = segment_series(state_series(coman, recording))
    assert len(windows) == len(STROKES)
    starts = [0.0, 1.0, 1.9]
    for window, start, duration in zip(windows, starts, [1.0, 0.9, 1.1], strict=True):
        # eq. 9's bell fitted to a minimum-jerk stroke: T within 15 % (its peak is 1.875 D/T)
        assert window.duration == pytest.approx(duration, rel=0.15)
        assert abs(window.centre - (start + duration / 2)) < 0.05
    assert [w.after for w in windows] == ["rest", "rest", None]  # strokes meet at rest


def test_a_still_recording_has_no_segment(coman, strokes_recording):
    from a2ml_tamp.transfer import Recording

    still = Recording(strokes_recording.t, np.tile(coman.home, (len(strokes_recording.t), 1)))
    assert segment_series(state_series(coman, still)) == ()
