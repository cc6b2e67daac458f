"""Clients never name server files: a path where a robot, a domain or a problem's name
belongs is refused before anything is opened (even a path to a real shipped file), and no
answer shows where the server keeps its files."""

from __future__ import annotations

from typing import Any

import httpx
import pytest

from a2ml_tamp.pddl import shipped_domain_file, shipped_problem_file
from a2ml_tamp.resources import shipped_dir
from tests.api.tasks import CORRIDOR_DOMAIN, corridor_problem, plan_body

CORRIDOR = plan_body(CORRIDOR_DOMAIN, corridor_problem(3))
REAL_DOMAIN = str(shipped_domain_file("push_box"))
REAL_PROBLEM = str(shipped_problem_file("push_box", "paper_task"))
REAL_ROBOT = str(shipped_dir("robots") / "coman_right_arm" / "arm.yaml")

PATHS = [
    "/etc/passwd",
    "../../etc/passwd",
    "~/.ssh/id_rsa",
    "C:\\Windows\\win.ini",
    "file:///etc/passwd",
    "domain.pddl",
    ".",
    "..",
]


def refused(client: httpx.Client, body: dict[str, Any], field: str) -> None:
    response = client.post("/plan", json=body)
    assert response.status_code == 422, response.text
    error = response.json()
    assert error["error"] == "invalid_input"
    assert error["location"]["field"] == field
    assert "never opens a file" in error["message"]


@pytest.mark.parametrize("path", [*PATHS, REAL_DOMAIN, "domains/push_box/domain.pddl"])
def test_a_path_as_the_domain_is_refused(client: httpx.Client, path: str) -> None:
    refused(client, {**CORRIDOR, "domain": path}, "domain")


@pytest.mark.parametrize(
    "path", [*PATHS, REAL_PROBLEM, "push_box/../push_box/paper_task", "push_box/paper_task.pddl"]
)
def test_a_path_as_the_problem_is_refused(client: httpx.Client, path: str) -> None:
    refused(client, {**CORRIDOR, "domain": "push_box", "problem": path}, "problem")


@pytest.mark.parametrize("path", [*PATHS, REAL_ROBOT, "robots/coman_right_arm"])
def test_a_path_as_the_robot_is_refused(client: httpx.Client, path: str) -> None:
    refused(client, {**CORRIDOR, "robot": path}, "robot")
    refused(client, {**CORRIDOR, "scene": {"robot": path}}, "scene.robot")


@pytest.mark.parametrize("path", ["coman_right_arm.yaml", "..%2F..%2Fetc%2Fpasswd"])
def test_a_path_in_a_url_is_not_opened(client: httpx.Client, path: str) -> None:
    for resource in ("robots", "domains"):
        response = client.get(f"/{resource}/{path}")
        assert response.status_code in (404, 422), response.text
        assert response.headers["content-type"].startswith("application/json")


def test_no_answer_shows_where_the_server_keeps_its_files(client: httpx.Client) -> None:
    """An error inside a shipped domain names it relative to the shipped folders."""
    body = {"domain": "push_box", "problem": "push_box/paper_task", "scene": {}, "timeout_s": 30}
    response = client.post("/plan", json=body)  # the annotations need the scene's names
    assert response.status_code in (200, 422), response.text
    for root in ("domains", "problems", "robots"):
        assert str(shipped_dir(root)) not in response.text
    if response.status_code == 422:
        assert response.json()["location"]["source"].startswith(("domains/", "problems/"))
