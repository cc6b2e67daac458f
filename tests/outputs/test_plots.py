"""Plots: every file is written, is a PNG of the promised size and is not blank, from the
result JSON alone (also for a robot the registry does not know)."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.image import imread

from a2ml_tamp.errors import InputError
from a2ml_tamp.outputs.plots import write_plots
from a2ml_tamp.outputs.result_arm import arm_of_result

PLOTS = (
    "joints",
    "joint_velocities",
    "joint_accelerations",
    "swivel_elbow",
    "wrist_path",
    "speed_profiles",
)


def _ink(path) -> float:
    """Fraction of pixels that are not (near) white."""
    image = imread(path)[..., :3]
    return float(np.mean(np.any(image < 0.9, axis=-1)))


@pytest.mark.slow
def test_every_plot_is_written_and_drawn(tiny_data, tmp_path):
    written = write_plots(tiny_data, tmp_path / "plots")
    assert [p.name for p in written] == [f"{name}.png" for name in PLOTS]
    for path in written:
        assert path.is_file() and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        image = imread(path)
        assert image.shape[0] > 300 and image.shape[1] > 500
        assert _ink(path) > 0.01, f"{path.name} is blank"


@pytest.mark.slow
def test_a_symbolic_result_has_no_speed_profiles(symbolic_data, tmp_path):
    written = write_plots(symbolic_data, tmp_path)
    assert {p.stem for p in written} == set(PLOTS) - {"speed_profiles"}
    assert not (tmp_path / "speed_profiles.png").exists()


@pytest.mark.slow
def test_an_unshipped_robot_is_rebuilt_from_the_result(tiny_data, tmp_path):
    shipped = arm_of_result(tiny_data)
    tiny_data["robot"]["name"] = "my_arm"
    rebuilt = arm_of_result(tiny_data)
    assert rebuilt is not shipped and rebuilt.name == "my_arm"
    for q in tiny_data["trajectory"]["q"][::40]:
        np.testing.assert_allclose(rebuilt.cpsa(q).P_w, shipped.cpsa(q).P_w, atol=1e-12)
        assert rebuilt.cpsa(q).theta_sw == pytest.approx(shipped.cpsa(q).theta_sw, abs=1e-12)
    assert len(write_plots(tiny_data, tmp_path)) == len(PLOTS)
    del tiny_data["robot"]["palm_axis"]
    with pytest.raises(InputError, match="palm_axis"):
        arm_of_result(tiny_data)
