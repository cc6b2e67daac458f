"""Planning on the packaged real robots: IK, one action as a plan result, time budgets, the
service serving an operator's robots."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from a2ml_tamp import load_arm, plan_action, robot_names, solve
from a2ml_tamp.arm.registry import ROBOTS_DIR_VARIABLE, descriptor_path
from a2ml_tamp.outputs.result import result_to_json, validate
from a2ml_tamp.scene import CollisionWorld
from a2ml_tamp.scene.validate import validate_trajectory
from tests.api.conftest import start_service

EXE = str(Path(sys.executable).with_name("a2ml-tamp"))
REAL = ("human_model_right_arm", "romeo_right_arm", "simple_humanoid_right_arm")


def type_v_action(arm) -> str:
    """A type V action from home: move the wrist 5 cm, the upper arm turning about l (soft)."""
    pose = arm.pose(arm.home)
    target = pose.wrist - pose.shoulder + np.array([0.04, 0.0, 0.03])
    vector = lambda v: "[" + ",".join(f"{x:.9f}" for x in v) + "]"  # noqa: E731
    f, p = pose.O_w[:, 0], pose.O_w[:, 1]
    goal = f"Pw Ow^g(Pw={vector(target)}, Ow=(f={vector(f)}, p={vector(p)}))"
    return "GC(A) = {" + goal + "}; PC(A) = {Os^p(rotation, axis=l), soft}"


def test_robot_names_lists_the_real_robots_when_installed():
    assert set(REAL) <= set(robot_names())


@pytest.mark.parametrize("name", REAL)
def test_ik_round_trips_on_the_real_robots(name):
    arm = load_arm(name)
    rng = np.random.default_rng(0)
    failures = 0
    for q in rng.uniform(arm.lower + 0.02, arm.upper - 0.02, size=(300, 7)):
        for state, solve_ik in ((arm.cpsa(q), arm.ik_cpsa), (arm.hat(q), arm.ik_hat)):
            try:
                back = solve_ik(state, q)
            except Exception:
                failures += 1
                continue
            np.testing.assert_allclose(
                arm.pose(back).hand_position, arm.pose(q).hand_position, atol=1e-8
            )
    assert failures <= 3  # ≥ 99.5 % of 600


@pytest.mark.slow
def test_a_type_v_action_on_romeo_is_a_valid_plan_result(tmp_path):
    arm = load_arm("romeo_right_arm")
    action = plan_action(arm, None, arm.home, type_v_action(arm))
    assert action.status == "solved", action.message
    assert action.decomposition.type.value == "V"
    report = validate_trajectory(arm, CollisionWorld(arm), action.trajectory)
    assert report.ok, report
    data = action.to_json()
    validate(data)
    assert data == result_to_json(action)
    assert data["plan"][0]["type"] == "V" and data["robot"]["name"] == "romeo_right_arm"
    assert data["robot"]["collision_mesh"] == "convex"
    assert any("guessed" in w for w in data["warnings"])


@pytest.mark.slow
def test_act_writes_a_plan_result_that_the_viewer_and_plots_take(tmp_path):
    arm = load_arm("romeo_right_arm")
    out = tmp_path / "act.json"
    result = subprocess.run(
        [EXE, "act", "romeo_right_arm", type_v_action(arm), "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    assert "status: solved" in result.stdout and "warning: the hand axes" in result.stdout
    data = json.loads(out.read_text())
    validate(data)
    assert data["status"] == "solved" and data["verification"]["ok"] is True
    view = subprocess.run([EXE, "view", str(out)], capture_output=True, text=True, timeout=120)
    assert view.returncode == 0, view.stderr
    assert (tmp_path / "act.html").stat().st_size > 1000


@pytest.mark.slow  # CLI subprocesses
def test_act_refuses_bad_input_without_a_traceback():
    result = subprocess.run(
        [EXE, "act", "romeo_right_arm", "GC(A) = {Pw^g(Pw=[1,2])}"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 2 and "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_task_on_the_mesh_heavy_whole_body_robot_keeps_its_budget():
    """The budget counts from the call (reading the task and building the world included)."""
    arm = load_arm("romeo_right_arm")
    for budget in (1.5, 3.0):
        started = time.perf_counter()
        result = solve(
            "shelf_pick_place", "shelf_pick_place/cup_to_shelf", robot=arm, timeout_s=budget
        )
        wall = time.perf_counter() - started
        assert wall <= 1.1 * budget, (budget, wall, result.timings)
        assert result.timings["total_s"] <= wall


@pytest.mark.slow  # runs the service
def test_the_service_serves_the_operators_robots(tmp_path):
    robots = tmp_path / "robots" / "my_romeo"
    robots.mkdir(parents=True)
    text = (
        descriptor_path("romeo_right_arm")
        .read_text()
        .replace("name: romeo_right_arm", "name: my_romeo")
    )
    (robots / "arm.yaml").write_text(text)
    service = start_service(tmp_path / "service", workers=1, robots_dir=tmp_path / "robots")
    try:
        service.wait_ready()
        with service.client() as client:
            names = [r["name"] for r in client.get("/robots").json()]
            assert "my_romeo" in names and "romeo_right_arm" in names
            mine = client.get("/robots/my_romeo").json()
            assert mine["joint_names"][0] == "RShoulderPitch"
            assert any("guessed" in w for w in mine["warnings"])
            human = client.get("/robots/human_model_right_arm").json()
            assert any("no collision geometry" in w for w in human["warnings"])
            refused = client.get(f"/robots/{str(robots).replace('/', '%2F')}")
            assert refused.status_code in (404, 422)
    finally:
        service.stop()


def test_the_robots_folder_variable_adds_names(tmp_path, monkeypatch):
    folder = tmp_path / "mine"
    shutil.copytree(descriptor_path("coman_right_arm").parent, folder / "my_coman")
    monkeypatch.setenv(ROBOTS_DIR_VARIABLE, str(tmp_path))
    assert "mine" not in robot_names()  # a folder holds robot folders
    monkeypatch.setenv(ROBOTS_DIR_VARIABLE, str(folder))
    assert "my_coman" in robot_names()
    assert load_arm("my_coman").joint_names == load_arm("coman_right_arm").joint_names


def test_serve_refuses_a_robots_folder_that_is_not_one(tmp_path):
    started = time.perf_counter()
    result = subprocess.run(
        [EXE, "serve", "--robots", str(tmp_path / "none")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2 and "is not a folder" in result.stderr
    assert time.perf_counter() - started < 30


def test_a_result_of_an_arm_with_relative_mesh_paths_is_viewed_from_the_json_alone(tmp_path):
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    try:
        from real_robots import meshed_coman  # COMAN's shapes as OBJ meshes beside its URDF
    finally:
        sys.path.pop(0)
    from a2ml_tamp.outputs.result_arm import arm_of_result

    arm = meshed_coman(tmp_path)
    action = plan_action(arm, None, arm.home, "GC(A) = {Pw^g(Pw=[0.25, -0.1, -0.1])}")
    assert action.status == "solved", action.message
    data = json.loads(json.dumps(action.to_json()))
    rebuilt = arm_of_result(data)
    assert len(rebuilt.collision_model.geometryObjects) == len(arm.collision_model.geometryObjects)
    np.testing.assert_allclose(rebuilt.pose(arm.home).wrist, arm.pose(arm.home).wrist)
