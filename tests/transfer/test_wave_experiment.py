"""The worked example (experiments/wave_transfer.py): the human wave on COMAN and Centauro."""

from __future__ import annotations

import pytest

from experiments.wave_transfer import run

pytestmark = pytest.mark.slow  # full solves on two arms


def test_the_wave_is_reproduced_on_both_arms(tmp_path):
    outcome = run(tmp_path, echo=lambda *_: None)
    description = outcome["description"]
    spaces = [fit.space.value for fit in description.segments]
    assert spaces == ["CPSA", "HAT", "HAT", "HAT", "HAT", "CPSA"]  # raise, 4 swings, lower
    for fit in description.segments[1:5]:
        assert [f.feature for f in fit.fits] == ["rotation about r", "void", "rotation about r"]
    assert all(f.error <= f.tolerance for s in description.segments for f in s.fits)
    for (_, axes), transfer in outcome["transfers"].items():
        assert transfer.ok and transfer.task_result.verification["ok"]
        reach = transfer.target.l_u + transfer.target.l_f
        errors = transfer.wrist_errors()
        # the target's own r (axes "arm") differs from the human's for the same wrist point
        assert errors["hausdorff"] < (0.02 if axes == "arm" else 0.01) * reach
        assert errors["orientation_max"] < (0.05 if axes == "arm" else 0.005)  # [rad]
    for name in ("wave_human.csv", "wave.a2ml", "wrist_paths.png", "wave_coman_right_arm.json"):
        assert (tmp_path / name).is_file()
