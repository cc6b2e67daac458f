"""Goal values: positions, orientations by two axes, and their constructors."""

import math

import numpy as np
import pytest

from a2ml_tamp.errors import InputError
from a2ml_tamp.language import Orientation, Position, StateVariable
from a2ml_tamp.language.values import as_goal


def test_position_keeps_its_floats() -> None:
    position = Position([0.27, -0.10, 0.05])
    assert position.xyz == (0.27, -0.1, 0.05)
    assert position == Position((0.27, -0.1, 0.05))
    with pytest.raises(InputError, match="3 numbers"):
        Position([1.0, 2.0])
    with pytest.raises(InputError, match="finite"):
        Position([1.0, math.inf, 0.0])


def test_orientation_derives_the_third_axis() -> None:
    # f forward, p leftward (sec. 6.3): the palm normal's cross product points up
    frame = Orientation((1, 0, 0), (0, 1, 0)).matrix
    np.testing.assert_array_equal(frame, np.eye(3))


def test_orientation_axes_must_be_unit_and_perpendicular() -> None:
    with pytest.raises(InputError, match="unit"):
        Orientation((2, 0, 0), (0, 1, 0))
    with pytest.raises(InputError, match="perpendicular"):
        s = math.sqrt(0.5)
        Orientation((1, 0, 0), (s, s, 0))


def test_rpy_is_roll_then_pitch_then_yaw_about_the_base_axes() -> None:
    # yaw 90°: the finger axis x_b turns to y_b, the palm axis y_b to −x_b
    frame = Orientation.from_rpy(0.0, 0.0, math.pi / 2).matrix
    np.testing.assert_allclose(frame[:, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(frame[:, 1], [-1, 0, 0], atol=1e-15)
    # roll 90° then yaw 90°: z_b rolls to −y_b, then yaws to x_b
    frame = Orientation.from_rpy(math.pi / 2, 0.0, math.pi / 2).matrix
    np.testing.assert_allclose(frame @ [0, 0, 1], [1, 0, 0], atol=1e-15)


def test_quaternion_is_scalar_last() -> None:
    # a half turn about z: [0, 0, 1, 0]
    frame = Orientation.from_quaternion([0, 0, 1, 0]).matrix
    np.testing.assert_allclose(frame, np.diag([-1, -1, 1]), atol=1e-15)
    with pytest.raises(InputError, match="not all zero"):
        Orientation.from_quaternion([0, 0, 0, 0])


def test_from_matrix_keeps_columns_and_refuses_a_reflection() -> None:
    matrix = Orientation.from_rpy(0.3, -0.2, 1.1).matrix
    orientation = Orientation.from_matrix(matrix)
    assert orientation.x == tuple(matrix[:, 0]) and orientation.y == tuple(matrix[:, 1])
    with pytest.raises(InputError, match="right-handed"):
        Orientation.from_matrix(np.diag([1.0, 1.0, -1.0]))


def test_matrix_is_exactly_orthonormal_for_axes_within_tolerance() -> None:
    orientation = Orientation((1.0, 4e-7, 0.0), (0.0, 1.0, 0.0))
    frame = orientation.matrix
    np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=1e-15)


def test_goals_take_the_form_of_their_variable() -> None:
    assert as_goal(StateVariable.P_W, [0, 0, 1]) == Position((0, 0, 1))
    assert as_goal(StateVariable.O_W, np.eye(3)) == Orientation((1, 0, 0), (0, 1, 0))
    assert as_goal(StateVariable.THETA_SW, 1) == 1.0
    with pytest.raises(InputError, match="orientation"):
        as_goal(StateVariable.O_S, [1, 0, 0])
    with pytest.raises(InputError, match="number"):
        as_goal(StateVariable.THETA_E, [1, 0, 0])
