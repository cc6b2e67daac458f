"""Loading arms from descriptors: located errors, and refusal of non-anthropomorphic chains."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.errors import InputError, NotAnthropomorphicError, RobotModelError, UnknownNameError
from a2ml_tamp.resources import shipped_dir

COMAN = shipped_dir("robots") / "coman_right_arm"


def _replace(old: str, new: str):
    """An edit that replaces `old` by `new` (which must be present)."""
    return lambda text: text.replace(old, new)


def _copy_coman(tmp_path: Path, urdf_edit=None, descriptor_edit=None) -> Path:
    folder = tmp_path / "arm"
    shutil.copytree(COMAN, folder)
    urdf = folder / "coman_right_arm.urdf"
    descriptor = folder / "arm.yaml"
    if urdf_edit:
        text = urdf.read_text()
        edited = urdf_edit(text)
        assert edited != text, "the edit must change the URDF"
        urdf.write_text(edited)
    if descriptor_edit:
        text = descriptor.read_text()
        edited = descriptor_edit(text)
        assert edited != text
        descriptor.write_text(edited)
    return descriptor


def test_user_descriptor_loads_like_the_shipped_one(tmp_path):
    user = load_arm(_copy_coman(tmp_path))
    shipped = load_arm("coman_right_arm")
    q = shipped.home
    np.testing.assert_allclose(user.cpsa(q).P_w, shipped.cpsa(q).P_w)
    assert load_arm(tmp_path / "arm").name == "coman_right_arm"  # a folder works too


def test_unknown_robot_lists_valid_names():
    with pytest.raises(UnknownNameError, match="coman_right_arm"):
        load_arm("no_such_arm")


def test_missing_field_is_located(tmp_path):
    path = _copy_coman(tmp_path, descriptor_edit=lambda t: t.replace("base_frame: DWYTorso\n", ""))
    with pytest.raises(InputError) as info:
        load_arm(path)
    assert str(path) in str(info.value) and "base_frame" in str(info.value)


def test_bad_field_names_line_and_field(tmp_path):
    path = _copy_coman(
        tmp_path, descriptor_edit=lambda t: t.replace("palm_axis: [0, 1, 0]", "palm_axis: [0, 1]")
    )
    with pytest.raises(InputError) as info:
        load_arm(path)
    loc = info.value.location
    assert loc.line == 10 and loc.field == "hand.palm_axis"


def test_unknown_field_is_refused(tmp_path):
    path = _copy_coman(tmp_path, descriptor_edit=lambda t: t + "hnad: 1\n")
    with pytest.raises(InputError, match="unknown field"):
        load_arm(path)


def test_six_joints_refused(tmp_path):
    path = _copy_coman(tmp_path, descriptor_edit=lambda t: t.replace(", RWrj2]", "]"))
    with pytest.raises(InputError, match="7 joints"):
        load_arm(path)


def test_wrist_axes_that_miss_load_as_a_near_arm_with_their_offsets(tmp_path):
    # move the last wrist axis 8 mm sideways: axes 5-7 no longer meet
    edit = _replace(
        '<parent link="RWrMot2"/><child link="RWrMot3"/>\n    <origin xyz="0 0 0"',
        '<parent link="RWrMot2"/><child link="RWrMot3"/>\n    <origin xyz="0 0.008 0"',
    )
    arm = load_arm(_copy_coman(tmp_path, urdf_edit=edit))
    assert arm.arm_class.kind == "near"
    assert arm.geometry.centres.axis_distances["5-7"] == pytest.approx(0.008, abs=1e-9)
    assert "W to axis 7 8.00 mm" in arm.arm_class.describe()
    q = arm.home + 0.1
    np.testing.assert_allclose(arm.ik_cpsa(arm.cpsa(q), q), q, atol=1e-9)


def test_shoulder_axes_that_miss_load_as_a_near_arm(tmp_path):
    edit = _replace('<origin xyz="0.0 -0.0733 0.0"', '<origin xyz="0.0 -0.0733 0.02"')
    arm = load_arm(_copy_coman(tmp_path, urdf_edit=edit))
    assert arm.arm_class.kind == "near"
    assert arm.geometry.centres.axis_distances["1-2"] == pytest.approx(0.02, abs=1e-9)
    q = arm.home + 0.1
    np.testing.assert_allclose(arm.ik_hat(arm.hat(q), q), q, atol=1e-9)
    # S is fixed in link 3, so it moves with the shoulder joints
    assert np.linalg.norm(arm.pose(q).shoulder - arm.pose(arm.home).shoulder) > 1e-3


def test_wrist_off_the_triangle_plane_is_a_tilted_triangle(tmp_path):
    # shift the forearm 10 mm along the elbow axis: W leaves the plane ⟂ z_4 through E
    edit = _replace('<origin xyz="-0.015 0.0 -0.1078"', '<origin xyz="-0.015 0.01 -0.1078"')
    arm = load_arm(_copy_coman(tmp_path, urdf_edit=edit))
    assert abs(arm.geometry.tilt) == pytest.approx(0.01, abs=1e-9)
    q = arm.home + 0.1
    np.testing.assert_allclose(arm.ik_cpsa(arm.cpsa(q), q), q, atol=1e-9)


def test_wrist_axes_far_from_their_centre_are_refused(tmp_path):
    edit = _replace(
        '<parent link="RWrMot2"/><child link="RWrMot3"/>\n    <origin xyz="0 0 0"',
        '<parent link="RWrMot2"/><child link="RWrMot3"/>\n    <origin xyz="0 0.15 0"',
    )
    with pytest.raises(NotAnthropomorphicError) as info:
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))
    message = str(info.value)
    assert "wrist axes miss their centre by too much" in message
    assert "W to axis 7 0.150000 m" in message and "60%" in message
    assert message.startswith(str(tmp_path))


def test_steeply_tilted_triangle_is_refused(tmp_path):
    edit = _replace('<origin xyz="-0.015 0.0 -0.1078"', '<origin xyz="-0.015 0.06 -0.1078"')
    with pytest.raises(NotAnthropomorphicError, match="too far from perpendicular"):
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))


def test_elbow_not_between_shoulder_and_wrist_is_refused(tmp_path):
    edit = _replace('<origin xyz="0.015 0.0 -0.13519153"', '<origin xyz="0.015 0.0 0.04"')
    with pytest.raises(NotAnthropomorphicError, match="elbow is not between shoulder and wrist"):
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))


def test_prismatic_joint_refused(tmp_path):
    edit = _replace('<joint name="RElbj" type="revolute">', '<joint name="RElbj" type="prismatic">')
    with pytest.raises(NotAnthropomorphicError, match="RElbj"):
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))


def test_joints_out_of_order_refused(tmp_path):
    edit = _replace("[RShSag, RShLat, RShYaw", "[RShLat, RShSag, RShYaw")
    with pytest.raises(RobotModelError, match="chain order"):
        load_arm(_copy_coman(tmp_path, descriptor_edit=edit))


def test_moving_base_frame_refused(tmp_path):
    edit = _replace("base_frame: DWYTorso", "base_frame: RShy")
    with pytest.raises(RobotModelError, match="moved by the arm"):
        load_arm(_copy_coman(tmp_path, descriptor_edit=edit))


def test_full_robot_urdf_with_extra_joints_is_reduced(tmp_path):
    """A URDF with more joints than the arm's 7 (here a waist joint below the mount) works
    through the descriptor alone: the extra joints are locked."""

    def add_waist(text: str) -> str:
        return text.replace(
            '<robot name="coman_right_arm">',
            '<robot name="coman_right_arm">\n  <link name="pelvis"/>\n'
            '  <joint name="WaistYaw" type="revolute">'
            '<parent link="pelvis"/><child link="DWYTorso"/>'
            '<origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>'
            '<limit lower="-1" upper="1" velocity="1" effort="1"/></joint>',
        )

    def lock(text: str) -> str:
        return text.replace(
            "base_frame: DWYTorso", "base_frame: pelvis\nlocked_joints: {WaistYaw: 0.2}"
        )

    arm = load_arm(_copy_coman(tmp_path, urdf_edit=add_waist, descriptor_edit=lock))
    assert arm.joint_names[0] == "RShSag"
    shipped = load_arm("coman_right_arm")
    # the same arm, yawed by 0.2 rad and raised 0.1 m: link lengths unchanged
    assert arm.l_u == pytest.approx(shipped.l_u)
    c, s = np.cos(0.2), np.sin(0.2)
    expected = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ shipped.shoulder_centre + [0, 0, 0.1]
    np.testing.assert_allclose(arm.shoulder_centre, expected, atol=1e-9)


def _y_up_base(text: str) -> str:
    """A frame on the torso whose y axis is the torso's z (a y-up base frame)."""
    frame = (
        '<link name="y_up_base"/>\n'
        '  <joint name="y_up_mount" type="fixed"><parent link="DWYTorso"/>'
        '<child link="y_up_base"/><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/></joint>\n'
        "</robot>"
    )
    return text.replace("</robot>", frame)


def test_a_base_frame_far_from_z_up_is_refused_with_the_angle(tmp_path):
    path = _copy_coman(
        tmp_path,
        urdf_edit=_y_up_base,
        descriptor_edit=_replace("base_frame: DWYTorso", "base_frame: y_up_base"),
    )
    with pytest.raises(RobotModelError, match=r"90\.0° from z-up .*`up:`"):
        load_arm(path)


def test_up_gives_the_base_frames_up_direction(tmp_path):
    path = _copy_coman(
        tmp_path,
        urdf_edit=_y_up_base,
        descriptor_edit=_replace("base_frame: DWYTorso", "base_frame: y_up_base\nup: [0, 1, 0]"),
    )
    arm, shipped = load_arm(path), load_arm("coman_right_arm")
    q = shipped.home + 0.2
    # z_b is the torso's z again: the same states as the z-up arm
    np.testing.assert_allclose(arm.cpsa(q).P_w, shipped.cpsa(q).P_w, atol=1e-12)
    assert arm.cpsa(q).theta_sw == pytest.approx(shipped.cpsa(q).theta_sw, abs=1e-12)


def test_nearly_unit_vectors_are_normalised_with_a_note(tmp_path):
    path = _copy_coman(
        tmp_path,
        descriptor_edit=_replace("finger_axis: [0, 0, -1]", "finger_axis: [0, 0.0004, -0.9995]"),
    )
    arm = load_arm(path)
    assert np.linalg.norm(arm.descriptor.finger_axis) == pytest.approx(1.0, abs=1e-15)
    assert abs(float(arm.descriptor.finger_axis @ arm.descriptor.palm_axis)) < 1e-15
    assert any("hand.finger_axis: normalised" in note for note in arm.notes)
    assert any("hand.palm_axis: made perpendicular" in note for note in arm.notes)


def test_vectors_far_from_unit_are_refused_with_the_norm(tmp_path):
    path = _copy_coman(
        tmp_path, descriptor_edit=_replace("finger_axis: [0, 0, -1]", "finger_axis: [0, 0, -0.99]")
    )
    with pytest.raises(InputError, match=r"must be a unit vector \(norm 0\.99"):
        load_arm(path)
