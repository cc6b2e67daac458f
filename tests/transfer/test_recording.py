"""Reading recordings: the plan result JSON, its CSV and ROS-style exports, located errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.errors import InputError
from a2ml_tamp.outputs.exports import csv_text, ros_trajectory
from a2ml_tamp.transfer import Recording, read_recording


def _plan_data(recording: Recording) -> dict:
    """The parts of a plan result the exports read (the ROS export also carries the limits)."""
    arm = load_arm("coman_right_arm")
    robot = {
        "name": arm.name,
        "joint_names": [f"j{i}" for i in range(7)],
        "lower": arm.lower.tolist(),
        "upper": arm.upper.tolist(),
        "velocity_limit": arm.velocity_limit.tolist(),
        "acceleration_limit": arm.acceleration_limit.tolist(),
        "jerk_limit": None,
    }
    return {
        "robot": robot,
        "trajectory": {
            "t": recording.t.tolist(),
            "q": recording.q.tolist(),
            "qd": np.zeros_like(recording.q).tolist(),
        },
    }


def test_the_three_formats_give_the_same_samples(tmp_path, strokes_recording):
    data = _plan_data(strokes_recording)
    (tmp_path / "plan.json").write_text(json.dumps(data))
    (tmp_path / "plan.csv").write_text(csv_text(data))
    (tmp_path / "ros.json").write_text(json.dumps(ros_trajectory(data)))
    plan = read_recording(tmp_path / "plan.json")
    assert plan.robot == "coman_right_arm"
    for name in ("plan.csv", "ros.json"):
        other = read_recording(tmp_path / name)
        np.testing.assert_allclose(other.q, plan.q, atol=1e-12)
        np.testing.assert_allclose(other.t, plan.t, atol=1e-9)  # ROS: nanoseconds


@pytest.mark.parametrize(
    ("name", "text", "where"),
    [
        ("bad.csv", "t,a,b\n0,1,2\n", "bad.csv:1"),
        ("short.csv", "t,q1,q2,q3,q4,q5,q6,q7\n0,1,2\n", "short.csv:2"),
        ("nan.csv", "t,q1,q2,q3,q4,q5,q6,q7\n0,1,2,3,4,5,6,x\n", "nan.csv:2"),
        ("bad.json", '{"points": [', "bad.json:1"),
        ("other.json", '{"hello": 1}', "other.json"),
        (
            "ros.json",
            '{"joint_names": [], "points": [{"positions": [1, 2], "time_from_start": 0}]}',
            "[points.0.positions]",
        ),
    ],
)
def test_bad_input_is_a_located_error(tmp_path, name, text, where):
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(InputError) as error:
        read_recording(path)
    assert where in str(error.value)


def test_times_must_increase_and_the_file_must_exist(tmp_path):
    with pytest.raises(InputError, match=r"t\[3\]"):
        Recording(np.array([0.0, 0.1, 0.2, 0.2, 0.4]), np.zeros((5, 7)), "x.csv")
    with pytest.raises(InputError, match="file not found"):
        read_recording(tmp_path / "missing.json")


def test_a_ros_trajectory_in_another_joint_order_is_reordered(tmp_path, coman, strokes_recording):
    from a2ml_tamp.transfer import describe

    names = list(coman.joint_names)
    order = [6, 0, 5, 1, 4, 2, 3]
    data = {
        "joint_names": [names[i] for i in order],
        "points": [
            {"positions": q[order].tolist(), "time_from_start": float(t)}
            for t, q in zip(strokes_recording.t, strokes_recording.q, strict=True)
        ],
    }
    (tmp_path / "ros.json").write_text(json.dumps(data))
    recording = read_recording(tmp_path / "ros.json").in_joint_order(tuple(names))
    np.testing.assert_allclose(recording.q, strokes_recording.q)
    assert len(describe(coman, read_recording(tmp_path / "ros.json")).segments) == 3
    data["joint_names"][0] = "elsewhere"
    (tmp_path / "ros.json").write_text(json.dumps(data))
    with pytest.raises(InputError, match=r"\[joint_names\]"):
        describe(coman, read_recording(tmp_path / "ros.json"))
