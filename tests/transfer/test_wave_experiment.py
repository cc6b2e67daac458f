"""The worked example (experiments/wave_transfer.py): the human wave on COMAN and Centauro."""

from __future__ import annotations

from experiments.wave_transfer import run


def test_the_wave_is_reproduced_on_both_arms(tmp_path):
    outcome = run(tmp_path, echo=lambda *_: None)
    description = outcome["description"]
    assert len(description.segments) == 6  # raise, four strokes, lower
    assert all(f.error <= f.tolerance for s in description.segments for f in s.fits)
    for transfer in outcome["transfers"].values():
        assert transfer.ok and transfer.task_result.verification["ok"]
        reach = transfer.target.l_u + transfer.target.l_f
        assert transfer.wrist_errors()["hausdorff"] < 0.01 * reach
    for name in ("wave_human.csv", "wave.a2ml", "wrist_paths.png", "wave_coman_right_arm.json"):
        assert (tmp_path / name).is_file()
