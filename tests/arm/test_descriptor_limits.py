"""The descriptor's acceleration and jerk limits: one number or seven, positive; located errors."""

from __future__ import annotations

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.errors import InputError
from tests.arm.test_descriptor import _copy_coman


def _with(tmp_path, text: str):
    return _copy_coman(tmp_path, descriptor_edit=lambda t: t + text)


def test_one_number_for_every_joint(tmp_path):
    arm = load_arm(_with(tmp_path, "acceleration_limits: 8\n"))
    np.testing.assert_array_equal(arm.acceleration_limit, np.full(7, 8.0))
    assert arm.jerk_limit is None


def test_seven_numbers_and_jerk_limits(tmp_path):
    arm = load_arm(
        _with(tmp_path, "acceleration_limits: [1, 2, 3, 4, 5, 6, 7]\njerk_limits: 150\n")
    )
    np.testing.assert_array_equal(arm.acceleration_limit, np.arange(1.0, 8.0))
    np.testing.assert_array_equal(arm.jerk_limit, np.full(7, 150.0))


@pytest.mark.parametrize("value", ["0", "-3", "[1, 2, 3]", "fast"])
def test_bad_limits_are_located(tmp_path, value):
    path = _with(tmp_path, f"acceleration_limits: {value}\n")
    with pytest.raises(InputError) as info:
        load_arm(path)
    assert str(path) in str(info.value) and "acceleration_limits" in str(info.value)
