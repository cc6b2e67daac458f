"""Rodrigues' formula against scipy's rotations (an independent implementation)."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from a2ml_tamp.rotations import axis_angle_matrix, rotvec_matrix


def test_rotation_vectors_match_scipy_from_tiny_to_beyond_pi():
    rng = np.random.default_rng(4)
    for scale in (1e-14, 1e-9, 1e-3, 1.0, 3.0, 6.0):
        for rotvec in rng.normal(size=(20, 3)) * scale:
            expected = Rotation.from_rotvec(rotvec).as_matrix()
            np.testing.assert_allclose(rotvec_matrix(rotvec), expected, atol=1e-12)


def test_axis_angle_is_a_rotation_about_the_axis():
    axis = np.array([2.0, -1.0, 0.5]) / np.linalg.norm([2.0, -1.0, 0.5])
    for angle in (-2.5, -0.3, 0.0, 0.7, np.pi):
        rotation = axis_angle_matrix(axis, angle)
        np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(rotation @ axis, axis, atol=1e-14)  # the axis stays
        np.testing.assert_allclose(np.linalg.det(rotation), 1.0, atol=1e-14)
        np.testing.assert_allclose(
            rotation, Rotation.from_rotvec(angle * axis).as_matrix(), atol=1e-14
        )
