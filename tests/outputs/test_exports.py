"""Exports: every result validates against the schema (and broken ones do not), the JSON
round-trips, the CSV and the ROS-style trajectory carry the samples exactly."""

from __future__ import annotations

import csv
import json

import pytest

from a2ml_tamp.errors import InputError, UnknownNameError
from a2ml_tamp.outputs.exports import csv_text, ros_trajectory, write_export
from a2ml_tamp.outputs.result import load_result, validate


def test_every_result_validates(tiny_data, symbolic_data):
    validate(tiny_data)
    validate(symbolic_data)
    assert symbolic_data["plan"][0]["symbolic_only"] is True
    assert symbolic_data["plan"][0]["likeness"] is None
    assert len(symbolic_data["trajectory"]["t"]) == 1


@pytest.mark.parametrize(
    ("breakage", "field"),
    [
        (lambda d: d.pop("likeness"), None),
        (lambda d: d["plan"][0]["segments"][0].pop("reference"), "plan.0.segments.0"),
        (lambda d: d["plan"][0]["segments"][0]["likeness"]["wrist"].update(peaks=-1), "peaks"),
        (lambda d: d["trajectory"]["q"][3].pop(), "trajectory.q.3"),
        (lambda d: d["trajectory"]["q"].__setitem__(0, [0.0] * 8), "trajectory.q.0"),
        (lambda d: d["trajectory"]["t"].__setitem__(40, "1.0"), "trajectory.t.40"),
        (lambda d: d["trajectory"]["qd"][7].__setitem__(2, True), "trajectory.qd.7"),
        (lambda d: d["trajectory"]["qd"].__setitem__(9, None), "trajectory.qd.9"),
        (lambda d: d["trajectory"].update(q=[]), "trajectory.q"),
        (lambda d: d["robot"].update(finger_axis=[1, 0]), "robot.finger_axis"),
        (
            lambda d: d["plan"][1]["segments"][0]["reference"]["primitives"][0].update(kind="x"),
            "kind",
        ),
    ],
)
def test_a_broken_result_is_refused_naming_the_field(tiny_data, breakage, field):
    breakage(tiny_data)
    with pytest.raises(InputError, match="not a plan result") as caught:
        validate(tiny_data)
    if field is not None:
        assert field in (caught.value.location.field or "")


def test_the_fast_path_judges_as_the_whole_schema_does(tiny_data):
    """validate() leaves the trajectory's samples past the first to a plain loop: on results
    broken there and elsewhere, it accepts and refuses exactly what jsonschema does on the
    whole document."""
    import copy

    import jsonschema

    from a2ml_tamp.outputs.result import schema

    whole = jsonschema.Draft202012Validator(schema())
    breakages = [
        lambda d: None,
        lambda d: d["trajectory"]["t"].__setitem__(-1, False),
        lambda d: d["trajectory"]["t"].__setitem__(5, 3),  # an int is a JSON number
        lambda d: d["trajectory"]["q"].__setitem__(-1, [0.5] * 6),
        lambda d: d["trajectory"]["q"].__setitem__(2, (0.5,) * 7),  # a tuple dumps as an array
        lambda d: d["trajectory"]["qd"][11].__setitem__(6, "0"),
        lambda d: d["trajectory"].update(t="0.0"),
        lambda d: d["trajectory"]["q"].__setitem__(1, {"q": 1}),
    ]
    for breakage in breakages:
        data = copy.deepcopy(tiny_data)
        breakage(data)
        data = json.loads(json.dumps(data))  # as a client would send it
        try:
            validate(data)
            ours = True
        except InputError:
            ours = False
        assert ours == whole.is_valid(data)


def test_the_json_round_trips(tiny_data, tmp_path):
    path = tmp_path / "sub" / "plan.json"
    write_export(tiny_data, path, "json")
    assert load_result(path) == json.loads(json.dumps(tiny_data))


def test_csv_has_a_header_and_every_sample(tiny_data, tmp_path):
    path = tmp_path / "plan.csv"
    write_export(tiny_data, path, "csv")
    rows = list(csv.reader(path.open(encoding="utf-8")))
    header, body = rows[0], rows[1:]
    assert header == ["t", *(f"q{i}" for i in range(1, 8)), *(f"qd{i}" for i in range(1, 8))]
    trajectory = tiny_data["trajectory"]
    assert len(body) == len(trajectory["t"]) > 100
    for row, t, q, qd in zip(body, trajectory["t"], trajectory["q"], trajectory["qd"], strict=True):
        assert [float(v) for v in row] == [t, *q, *qd]  # exact: repr round-trips floats


def test_ros_trajectory_points_carry_positions_velocities_and_times(tiny_data, tmp_path):
    path = tmp_path / "plan.ros.json"
    write_export(tiny_data, path, "ros")
    message = json.loads(path.read_text(encoding="utf-8"))
    assert message == json.loads(json.dumps(ros_trajectory(tiny_data)))
    assert message["joint_names"] == tiny_data["robot"]["joint_names"]
    assert message["header"]["frame_id"] == tiny_data["robot"]["base_frame"]
    trajectory = tiny_data["trajectory"]
    assert len(message["points"]) == len(trajectory["t"])
    for point, t, q, qd in zip(
        message["points"], trajectory["t"], trajectory["q"], trajectory["qd"], strict=True
    ):
        stamp = point["time_from_start"]
        assert set(stamp) == {"secs", "nsecs"} and 0 <= stamp["nsecs"] < 1_000_000_000
        assert stamp["secs"] + stamp["nsecs"] * 1e-9 == pytest.approx(t, abs=1e-9)
        assert point["positions"] == q and point["velocities"] == qd


def test_ros_times_round_to_the_nanosecond_with_carry(symbolic_data):
    data = json.loads(json.dumps(symbolic_data))
    data["trajectory"]["t"] = [1.9999999999]
    stamp = ros_trajectory(data)["points"][0]["time_from_start"]
    assert stamp == {"secs": 2, "nsecs": 0}


def test_csv_of_a_symbolic_result_is_one_row_at_rest(symbolic_data):
    lines = csv_text(symbolic_data).splitlines()
    assert len(lines) == 2 and lines[1].split(",")[0] == "0.0"
    assert all(float(v) == 0.0 for v in lines[1].split(",")[8:])


def test_unknown_formats_and_invalid_data_are_refused(tiny_data, tmp_path):
    with pytest.raises(UnknownNameError, match="export format"):
        write_export(tiny_data, tmp_path / "x", "yaml")
    tiny_data.pop("trajectory")
    with pytest.raises(InputError):
        write_export(tiny_data, tmp_path / "x.csv", "csv")
    assert not (tmp_path / "x.csv").exists()
