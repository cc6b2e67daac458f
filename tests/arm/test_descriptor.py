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


def test_wrist_axes_that_miss_are_refused_with_distances(tmp_path):
    # move the last wrist axis 8 mm sideways: axes 5-7 no longer meet
    edit = _replace(
        '<parent link="RWrMot2"/><child link="RWrMot3"/>\n    <origin xyz="0 0 0"',
        '<parent link="RWrMot2"/><child link="RWrMot3"/>\n    <origin xyz="0 0.008 0"',
    )
    with pytest.raises(NotAnthropomorphicError) as info:
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))
    message = str(info.value)
    assert "wrist axes 5-7 do not meet" in message
    assert "5-7: 0.008000 m" in message and message.startswith(str(tmp_path))


def test_shoulder_axes_that_miss_are_refused(tmp_path):
    edit = _replace('<origin xyz="0.0 -0.0733 0.0"', '<origin xyz="0.0 -0.0733 0.02"')
    with pytest.raises(NotAnthropomorphicError, match="shoulder axes 1-3 do not meet"):
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))


def test_prismatic_joint_refused(tmp_path):
    edit = _replace('<joint name="RElbj" type="revolute">', '<joint name="RElbj" type="prismatic">')
    with pytest.raises(NotAnthropomorphicError, match="RElbj"):
        load_arm(_copy_coman(tmp_path, urdf_edit=edit))


def test_wrist_off_the_triangle_plane_refused(tmp_path):
    # shift the forearm 10 mm along the elbow axis: W leaves the plane ⟂ z_4 through E
    edit = _replace('<origin xyz="-0.015 0.0 -0.1078"', '<origin xyz="-0.015 0.01 -0.1078"')
    with pytest.raises(NotAnthropomorphicError, match="not perpendicular to the elbow axis"):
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
