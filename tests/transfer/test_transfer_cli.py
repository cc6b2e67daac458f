"""`a2ml-tamp describe` and `a2ml-tamp transfer`, run for real."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from a2ml_tamp.cli import main
from a2ml_tamp.outputs.result import load_result


def _write_csv(path, recording):
    rows = ["t," + ",".join(f"q{i + 1}" for i in range(7))]
    rows += [
        ",".join(repr(float(v)) for v in (t, *q))
        for t, q in zip(recording.t, recording.q, strict=True)
    ]
    path.write_text("\n".join(rows) + "\n")


def test_describe_prints_a2ml_that_parses(tmp_path, strokes_recording, capsys):
    path = tmp_path / "strokes.csv"
    _write_csv(path, strokes_recording)
    assert main(["describe", str(path), "--robot", "coman_right_arm"]) == 0
    text = capsys.readouterr().out
    (tmp_path / "strokes.a2ml").write_text(text)
    assert main(["parse", str(tmp_path / "strokes.a2ml")]) == 0
    assert text.count("Pw=(linear") == 3


@pytest.mark.slow
def test_transfer_writes_a_valid_plan_result(tmp_path, strokes_recording):
    path = tmp_path / "strokes.csv"
    _write_csv(path, strokes_recording)
    out = tmp_path / "plan.json"
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "a2ml_tamp.cli",
            "transfer",
            str(path),
            "--from",
            "coman_right_arm",
            "--to",
            "human_right_arm",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "reproduced" in done.stdout and "validated: True" in done.stdout
    data = load_result(out)  # checked against the plan result schema
    assert data["status"] == "solved" and data["robot"]["name"] == "human_right_arm"
    assert data["verification"]["ok"] and len(data["plan"]) == 3


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["describe", "{dir}/strokes.csv"], "give --robot ROBOT"),
        (["describe", "{dir}/missing.csv", "--robot", "coman_right_arm"], "file not found"),
        (["describe", "{dir}/strokes.csv", "--robot", "nobody"], "nobody"),
        (["transfer", "{dir}/bad.json", "--to", "coman_right_arm"], "bad.json:1:"),
        (["describe", "{dir}/plan.json", "--robot", "human_right_arm"], "[robot.name]"),
    ],
)
def test_bad_input_exits_2_with_a_located_message(
    tmp_path, strokes_recording, capsys, argv, message
):
    _write_csv(tmp_path / "strokes.csv", strokes_recording)
    (tmp_path / "bad.json").write_text("{ nope")
    plan = {
        "robot": {"name": "coman_right_arm"},
        "trajectory": {"t": strokes_recording.t.tolist(), "q": strokes_recording.q.tolist()},
    }
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    code = main([a.format(dir=tmp_path) for a in argv])
    assert code == 2
    assert message in capsys.readouterr().err


def test_describe_rebuilds_an_unshipped_arm_from_its_plan_result(tmp_path, coman, capsys):
    """A plan result of an arm that is not shipped: the arm comes from the result itself
    (here: a replay onto COMAN written as a plan result, its robot renamed)."""
    from a2ml_tamp.outputs.result import dumps, result_to_json
    from a2ml_tamp.transfer import WristPose, describe, minimum_jerk_recording, replay

    home = coman.cpsa(coman.home)
    poses = [
        WristPose(tuple(home.P_w), home.O_w, home.theta_sw),
        WristPose(tuple(home.P_w + np.array([0.0, 0.0, 0.06])), home.O_w, home.theta_sw),
    ]
    transfer = replay(describe(coman, minimum_jerk_recording(coman, poses, [1.0])), coman)
    data = result_to_json(transfer.task_result)
    data["robot"]["name"] = "my_arm"
    path = tmp_path / "mine.json"
    path.write_text(dumps(data))
    assert main(["describe", str(path)]) == 0
    out = capsys.readouterr().out
    assert "on my_arm: 1 segments" in out and "Pw=(linear" in out


def test_transfer_with_a_scene_reports_the_collision_and_exits_1(tmp_path, coman, capsys):
    """A post where the recorded wrist line ends (scene file, frame: shoulder)."""
    from a2ml_tamp.transfer import WristPose, minimum_jerk_recording

    home = coman.cpsa(coman.home)
    top = home.P_w + np.array([0.0, 0.0, 0.08])
    poses = [
        WristPose(tuple(home.P_w), home.O_w, home.theta_sw),
        WristPose(tuple(top), home.O_w, home.theta_sw),
    ]
    path = tmp_path / "up.csv"
    _write_csv(path, minimum_jerk_recording(coman, poses, [1.0]))
    scene = tmp_path / "post.scene.yaml"
    scene.write_text(
        "frame: shoulder\nobstacles:\n  - name: post\n    shape: box\n"
        f"    size: [0.05, 0.05, 0.05]\n    pose: {{xyz: [{top[0]}, {top[1]}, {top[2]}]}}\n"
    )
    code = main(
        [
            "transfer", str(path), "--from", "coman_right_arm", "--to", "coman_right_arm",
            "--scene", str(scene), "--out", str(tmp_path / "plan.json"),
        ]
    )  # fmt: skip
    out = capsys.readouterr().out
    assert code == 1
    assert "A1 (qp; auto failed too): NOT reproduced: a collision (with post)" in out
    data = load_result(tmp_path / "plan.json")  # what was reproduced (here: nothing), valid
    assert data["status"] == "geometric_failure" and data["plan"] == []
    assert "post" in data["message"] and data["verification"]["ok"]


def test_a_recording_beyond_the_arms_limits_is_refused(tmp_path, strokes_recording, capsys):
    """A recording whose shoulder joint goes 3 rad past COMAN's limit is not COMAN's."""
    from a2ml_tamp.transfer import Recording

    q = strokes_recording.q.copy()
    q[:, 1] -= 3.0
    path = tmp_path / "strokes.csv"
    _write_csv(path, Recording(strokes_recording.t, q))
    assert main(["describe", str(path), "--robot", "coman_right_arm"]) == 2
    error = capsys.readouterr().err
    assert "is this a recording of coman_right_arm?" in error and "strokes.csv [q[0][1]]" in error
