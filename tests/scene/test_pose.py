"""Pose: the rpy, quaternion and matrix forms agree with explicit rotations; group laws."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from a2ml_tamp.errors import InputError
from a2ml_tamp.scene import Pose
from a2ml_tamp.scene.pose import matrix_to_quaternion, quaternion_to_matrix


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


angles = st.floats(-math.pi, math.pi, allow_nan=False)
unit_quaternions = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 4).filter(
    lambda q: sum(v * v for v in q) > 1e-3
)


def _normalised(q):
    norm = math.sqrt(sum(v * v for v in q))
    return tuple(v / norm for v in q)


def test_yaw_of_90_degrees_turns_x_onto_y():
    pose = Pose.from_xyz_rpy([1, 2, 3], [0, 0, math.pi / 2])
    np.testing.assert_allclose(pose.rotation @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(pose.transform_point([1, 0, 0]), [1, 3, 3], atol=1e-15)
    np.testing.assert_allclose(pose.quat_xyzw, [0, 0, math.sqrt(0.5), math.sqrt(0.5)])


@settings(max_examples=200, deadline=None)
@given(angles, st.floats(-1.5, 1.5), angles)
def test_rpy_is_rz_ry_rx(roll, pitch, yaw):
    pose = Pose.from_xyz_rpy([0, 0, 0], [roll, pitch, yaw])
    np.testing.assert_allclose(pose.rotation, _rz(yaw) @ _ry(pitch) @ _rx(roll), atol=1e-12)
    np.testing.assert_allclose(
        Pose.from_xyz_rpy([0, 0, 0], pose.rpy).rotation, pose.rotation, atol=1e-12
    )


@settings(max_examples=200, deadline=None)
@given(unit_quaternions)
def test_quaternion_and_matrix_invert_each_other(raw):
    q = _normalised(raw)
    back = matrix_to_quaternion(quaternion_to_matrix(q))
    sign = 1.0 if q[3] >= 0 else -1.0
    if abs(q[3]) > 1e-9:
        np.testing.assert_allclose(back, [sign * v for v in q], atol=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(back), quaternion_to_matrix(q), atol=1e-12)


@settings(max_examples=100, deadline=None)
@given(unit_quaternions, unit_quaternions)
def test_composition_and_inverse(a, b):
    p = Pose((0.1, -0.2, 0.3), _normalised(a))
    r = Pose((-1.0, 0.5, 2.0), _normalised(b))
    composed = p @ r
    np.testing.assert_allclose(composed.matrix, p.matrix @ r.matrix, atol=1e-12)
    assert (p @ p.inverse()).isclose(Pose.identity(), 1e-12)
    assert Pose.from_matrix(composed.matrix).isclose(composed, 1e-12)


def test_poses_refuse_what_is_not_a_rotation():
    with pytest.raises(InputError, match="unit norm"):
        Pose((0, 0, 0), (0, 0, 0, 0.5))
    with pytest.raises(InputError, match="not a rotation"):
        Pose.from_rotation([0, 0, 0], np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(InputError, match="not a rotation"):
        Pose.from_rotation([0, 0, 0], 1.1 * np.eye(3))
    with pytest.raises(InputError, match="3 numbers"):
        Pose((0, 0))  # type: ignore[arg-type]
    with pytest.raises(InputError, match="finite"):
        Pose((0, 0, math.nan))


def test_the_data_form_is_xyz_and_quat_xyzw():
    pose = Pose.from_xyz_rpy([1, 2, 3], [0.1, 0.2, 0.3])
    data = pose.to_data()
    assert set(data) == {"xyz", "quat_xyzw"}
    assert Pose(data["xyz"], data["quat_xyzw"]) == pose
    # q and −q are one rotation; the stored one has w >= 0
    assert Pose((0, 0, 0), (0, 0, 0, -1)) == Pose.identity()
