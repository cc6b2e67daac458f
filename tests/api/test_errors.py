"""Every bad input is a located 4xx with a JSON body, never a 500: malformed JSON, bodies that
break the schema, bad PDDL and annotations (line and column), scene fields out of range (the
field), unknown names (404 with the valid ones), unknown routes and methods."""

from __future__ import annotations

from typing import Any

import httpx
import pytest

from a2ml_tamp.arm import robot_names
from a2ml_tamp.pddl import shipped_domains, shipped_problems
from tests.api.tasks import (
    CORRIDOR_DOMAIN,
    REACH_DOMAIN,
    REACH_PROBLEM,
    REACH_SCENE,
    corridor_problem,
    plan_body,
)

CORRIDOR = plan_body(CORRIDOR_DOMAIN, corridor_problem(3))


def post_error(client: httpx.Client, status: int, **kwargs: Any) -> dict[str, Any]:
    response = client.post("/plan", **kwargs)
    assert response.status_code == status, response.text
    assert response.headers["content-type"].startswith("application/json")
    body = response.json()
    assert body["message"] and "Traceback" not in response.text
    return body


@pytest.mark.parametrize(
    "text",
    [
        b"{not json",
        b'{"domain": "push_box",',
        b"",
        b"\xff\xfe",
        b'{"domain": "\xe9"}',
        b"[1, 2, 3]",
        b'"push_box"',
    ],
)
def test_malformed_json_is_a_422(client: httpx.Client, text: bytes) -> None:
    body = post_error(client, 422, content=text, headers={"content-type": "application/json"})
    assert body["error"] == "invalid_request"
    assert body["location"]["field"]


def test_a_body_that_breaks_the_schema_names_every_field(client: httpx.Client) -> None:
    body = post_error(
        client,
        422,
        json={**CORRIDOR, "planner": "lama", "timeout_s": -1, "seed": "x", "colour": "red"},
    )
    fields = {error["field"] for error in body["errors"]}
    assert fields == {"planner", "timeout_s", "seed", "colour"}
    missing = post_error(client, 422, json={"problem": CORRIDOR["problem"]})
    assert missing["location"]["field"] == "domain"


def test_a_budget_over_the_servers_limit_is_a_422(client: httpx.Client) -> None:
    body = post_error(client, 422, json={**CORRIDOR, "timeout_s": 3000})
    assert body["location"]["field"] == "timeout_s"


def test_bad_pddl_is_located_by_line_and_column(client: httpx.Client) -> None:
    broken = CORRIDOR_DOMAIN.replace("(at ?to)", "(at ?to")
    body = post_error(client, 422, json={**CORRIDOR, "domain": broken})
    assert body["error"] == "invalid_input"
    location = body["location"]
    assert location["source"] == "<domain>"
    assert isinstance(location["line"], int) and isinstance(location["column"], int)
    assert "bad PDDL domain" in body["message"]

    problem = corridor_problem(3).replace("(door room0 room1)", "(door room0 attic)")
    body = post_error(client, 422, json={**CORRIDOR, "problem": problem})
    assert body["location"]["source"] == "<problem>"


@pytest.mark.parametrize(
    ("old", "new", "column"),
    [
        ("Pw^g(Pw=target.position)", "Pw^g(Pw=target.position", 36),  # A²ML syntax
        ("@gc", "@gcc", 8),  # an unknown key
        ("Pw^g(Pw=", "Pw^p(Pw=", 18),  # a parameter the primitive does not take
    ],
)
def test_a_bad_annotation_is_located_in_the_domain(
    client: httpx.Client, old: str, new: str, column: int
) -> None:
    domain = REACH_DOMAIN.replace(old, new)
    body = post_error(client, 422, json=plan_body(domain, REACH_PROBLEM, scene=REACH_SCENE))
    assert body["location"]["source"] == "<domain>"
    assert body["location"]["line"] == 6  # the ;; @gc line
    assert body["location"]["column"] == column
    assert body["location"]["field"] == "action reach-out"


@pytest.mark.parametrize(
    ("scene", "field"),
    [
        (
            {"obstacles": [{"name": "t", "shape": "box", "size": [0.5, -0.1, 0.1]}]},
            "obstacles[0].size",
        ),
        (
            {"obstacles": [{"name": "c", "shape": "cylinder", "radius": 0, "length": 1}]},
            "obstacles[0].radius",
        ),
        (
            {"objects": [{"name": "b", "shape": "sphere", "radius": 0.1, "pose": {"xyz": [0, 0]}}]},
            "objects[0].pose.xyz",
        ),
        (
            {
                "obstacles": [
                    {
                        "name": "b",
                        "shape": "box",
                        "size": [1, 1, 1],
                        "pose": {"quat_xyzw": [0, 0, 0, 3]},
                    }
                ]
            },
            "obstacles[0].pose.quat_xyzw",
        ),
        ({"initial_q": [0, 0, 0]}, "initial_q"),
        ({"initial_q": [9, 0, 0, 0, 0, 0, 0]}, "initial_q"),  # outside the joint limits
        ({"frame": "world"}, "frame"),
        ({"obstacle": []}, "obstacle"),
    ],
)
def test_a_scene_field_out_of_range_is_a_422_naming_it(
    client: httpx.Client, scene: dict[str, Any], field: str
) -> None:
    body = post_error(client, 422, json={**CORRIDOR, "scene": scene, "robot": "coman_right_arm"})
    assert body["error"] == "invalid_input"
    assert body["location"]["field"] == field
    assert body["location"]["source"] == "<scene>"


@pytest.mark.parametrize(
    ("change", "kind", "valid"),
    [
        ({"robot": "nao"}, "robot", robot_names()),
        ({"domain": "blocks_world"}, "domain", list(shipped_domains())),
        (
            {"domain": "push_box", "problem": "push_box/towers"},
            "problem",
            [f"push_box/{p}" for p in shipped_problems("push_box")],
        ),
        ({"scene": {"robot": "asimo"}}, "robot", robot_names()),
    ],
)
def test_an_unknown_name_is_a_404_listing_the_valid_ones(
    client: httpx.Client, change: dict[str, Any], kind: str, valid: list[str]
) -> None:
    body = post_error(client, 404, json={**CORRIDOR, **change})
    assert body["error"] == "unknown_name"
    assert body["kind"] == kind
    assert body["valid"] == valid


def test_unknown_routes_and_methods_are_json_errors(client: httpx.Client) -> None:
    missing = client.get("/nowhere")
    assert missing.status_code == 404 and missing.json()["error"] == "not_found"
    wrong = client.get("/plan")
    assert wrong.status_code == 405 and wrong.json()["error"] == "method_not_allowed"
