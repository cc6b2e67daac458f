"""POST /plan over HTTP: results valid against the plan result schema, trajectories within the
robot's limits, parallel requests each answered with their own result, the stored result and
its viewer page, and the flagship within a generous budget."""

from __future__ import annotations

import importlib
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import httpx
import numpy as np
import pytest

from a2ml_tamp.arm import robot_names
from a2ml_tamp.outputs.result import validate
from tests.api.conftest import Service
from tests.api.tasks import (
    CORRIDOR_DOMAIN,
    REACH_DOMAIN,
    REACH_PROBLEM,
    REACH_SCENE,
    corridor_problem,
    plan_body,
)

STATUSES = {"solved", "unsolvable", "geometric_failure", "timeout"}


def check_trajectory(result: dict[str, Any]) -> None:
    """Times strictly increase; every q within [lower, upper], every |qd| within the limit."""
    robot, trajectory = result["robot"], result["trajectory"]
    t = np.asarray(trajectory["t"], dtype=float)
    q = np.asarray(trajectory["q"], dtype=float)
    qd = np.asarray(trajectory["qd"], dtype=float)
    assert q.shape == qd.shape == (t.size, 7)
    assert np.all(np.diff(t) > 0)
    lower, upper = np.asarray(robot["lower"]), np.asarray(robot["upper"])
    assert np.all(q >= lower - 1e-9) and np.all(q <= upper + 1e-9)
    velocity_limit = np.asarray(robot["velocity_limit"])
    assert np.all(np.abs(qd) <= velocity_limit * (1 + 1e-6) + 1e-9)


def test_symbolic_plan_is_a_valid_plan_result(client: httpx.Client) -> None:
    response = client.post(
        "/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(5), robot="human_right_arm")
    )
    assert response.status_code == 200, response.text
    result = response.json()
    validate(result)
    assert result["status"] == "solved"
    assert result["symbolic_only"] is True
    assert [step["action"] for step in result["plan"]] == [
        f"(walk room{i} room{i + 1})" for i in range(4)
    ]
    assert result["robot"]["name"] == "human_right_arm"
    check_trajectory(result)
    assert isinstance(result["plan_id"], str) and result["plan_id"]


def _reaching(names: list[str]) -> list[str]:
    """The robots whose arm (l_u + l_f) reaches 10 % past the reach task's target from S:
    iCub's child-size arm (0.291 m) ends at the 0.289 m target, out of reach in its limits."""
    from a2ml_tamp import load_arm

    distance = float(np.linalg.norm(REACH_SCENE["named_poses"]["target"]["position"]))
    return [n for n in names if load_arm(n).l_u + load_arm(n).l_f >= 1.1 * distance]


@pytest.mark.parametrize("robot", _reaching(robot_names()))
def test_motion_plan_respects_the_robots_limits(client: httpx.Client, robot: str) -> None:
    response = client.post(
        "/plan",
        json=plan_body(REACH_DOMAIN, REACH_PROBLEM, scene=REACH_SCENE, robot=robot, timeout_s=60),
    )
    assert response.status_code == 200, response.text
    result = response.json()
    validate(result)
    assert result["status"] == "solved", result["message"]
    assert result["plan"][0]["segments"], "the reach is refined into segments"
    assert len(result["trajectory"]["t"]) > 2
    assert result["verification"]["ok"] is True
    check_trajectory(result)
    limits = client.get(f"/robots/{robot}").json()
    assert result["robot"]["joint_names"] == limits["joint_names"]
    assert result["robot"]["upper"] == pytest.approx(limits["upper"])


@pytest.mark.slow
def test_eight_parallel_requests_are_each_answered_with_their_own_plan(
    service: Service,
) -> None:
    rooms = list(range(3, 11))  # 8 different problems: 2 .. 9 steps

    def post(count: int) -> tuple[int, httpx.Response]:
        with service.client() as session:
            body = plan_body(CORRIDOR_DOMAIN, corridor_problem(count), timeout_s=60)
            return count, session.post("/plan", json=body)

    with ThreadPoolExecutor(max_workers=8) as pool:
        answers = list(pool.map(post, rooms))
    plan_ids = set()
    for count, response in answers:
        assert response.status_code == 200, response.text
        result = response.json()
        validate(result)
        assert result["status"] == "solved"
        assert len(result["plan"]) == count - 1
        assert result["plan"][-1]["action"] == f"(walk room{count - 2} room{count - 1})"
        plan_ids.add(result["plan_id"])
    assert len(plan_ids) == 8


def test_a_result_is_kept_by_id_with_its_viewer_page(client: httpx.Client) -> None:
    posted = client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(3))).json()
    kept = client.get(f"/plans/{posted['plan_id']}")
    assert kept.status_code == 200
    assert kept.json() == posted
    view = client.get(f"/plans/{posted['plan_id']}/view")
    try:
        importlib.import_module("a2ml_tamp.outputs.viewer").viewer_html  # noqa: B018
    except (ImportError, AttributeError):
        assert view.status_code == 501
        assert view.json()["error"] == "not_implemented"
    else:
        assert view.status_code == 200
        assert view.headers["content-type"].startswith("text/html")
        assert "<html" in view.text.lower()
    for path in ("/plans/0123abcd", "/plans/0123abcd/view"):
        missing = client.get(path)
        assert missing.status_code == 404
        assert missing.json()["error"] == "not_found"


def test_a_planning_failure_is_a_200_with_its_status(client: httpx.Client) -> None:
    problem = corridor_problem(3).replace("(door room1 room2)", "")
    response = client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, problem))
    assert response.status_code == 200, response.text
    result = response.json()
    validate(result)
    assert result["status"] == "unsolvable"
    assert result["message"]


@pytest.mark.slow
def test_the_flagship_answers_a_valid_result_within_its_budget(client: httpx.Client) -> None:
    """The paper's task with its shipped scene: solved, or a failure the result reports (the
    scene is being tuned); either way a valid result, within the budget."""
    body = {"domain": "push_box", "problem": "push_box/paper_task", "scene": None}
    response = client.post("/plan", json={**body, "robot": "coman_right_arm", "timeout_s": 60})
    assert response.status_code == 200, response.text
    result = response.json()
    validate(result)
    assert result["status"] in STATUSES
    assert result["timings"]["total_s"] <= 60 + 2
    assert result["scene"]["obstacles"], "the shipped scene came along"
    if result["status"] == "solved":
        assert result["verification"]["ok"] is True
    check_trajectory(result)
