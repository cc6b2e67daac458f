"""GET /health, /robots, /robots/{name}, /domains, /domains/{name} and the OpenAPI page."""

from __future__ import annotations

import httpx

import a2ml_tamp
from a2ml_tamp.api import schemas
from a2ml_tamp.arm import robot_names
from a2ml_tamp.motion.solver_names import BACKENDS
from a2ml_tamp.pddl import PLANNERS, shipped_domains, shipped_problems
from a2ml_tamp.scene import scene_from_data


def test_health_reports_the_ready_pool(client: httpx.Client) -> None:
    health = client.get("/health")
    assert health.status_code == 200
    body = health.json()
    assert body["status"] == "ok"
    assert body["version"] == a2ml_tamp.__version__
    assert body["workers"]["size"] == 2
    assert body["workers"]["ready"] + body["workers"]["busy"] == 2


def test_robots_are_the_shipped_ones_with_their_limits(client: httpx.Client) -> None:
    robots = client.get("/robots").json()
    assert [r["name"] for r in robots] == robot_names()
    for robot in robots:
        assert len(robot["joint_names"]) == 7
        assert all(lo < hi for lo, hi in zip(robot["lower"], robot["upper"], strict=True))
        assert all(v > 0 for v in robot["velocity_limit"])
    detail = client.get("/robots/centauro_right_arm").json()
    assert "<robot" in detail["urdf"]
    assert len(detail["home"]) == 7 and len(detail["shoulder_centre"]) == 3


def test_an_unknown_robot_is_a_404_listing_the_valid_names(client: httpx.Client) -> None:
    response = client.get("/robots/nao")
    assert response.status_code == 404
    body = response.json()
    assert body["error"] == "unknown_name" and body["kind"] == "robot"
    assert body["valid"] == robot_names()


def test_domains_with_their_annotated_pddl_and_problems(client: httpx.Client) -> None:
    domains = client.get("/domains").json()
    assert [d["name"] for d in domains] == list(shipped_domains())
    for domain in domains:
        assert domain["problems"] == [
            f"{domain['name']}/{p}" for p in shipped_problems(domain["name"])
        ]
    detail = client.get("/domains/push_box").json()
    assert "(define (domain push_box)" in detail["pddl"].lower()
    assert ";; @gc" in detail["pddl"]
    problems = {p["name"]: p for p in detail["problems"]}
    assert "push_box/paper_task" in problems
    flagship = problems["push_box/paper_task"]
    assert "(:goal" in flagship["pddl"]
    assert flagship["scene"]["obstacles"], "the scene `scene: null` stands for"
    scene_from_data(flagship["scene"], "<served>")  # the scene comes back as valid scene data


def test_an_unknown_domain_is_a_404_listing_the_valid_names(client: httpx.Client) -> None:
    response = client.get("/domains/blocks_world")
    assert response.status_code == 404
    assert response.json()["valid"] == list(shipped_domains())


def test_the_openapi_page_documents_every_endpoint_with_examples(client: httpx.Client) -> None:
    spec = client.get("/openapi.json").json()
    assert {
        "/plan",
        "/plans/{plan_id}",
        "/plans/{plan_id}/view",
        "/robots",
        "/robots/{name}",
        "/domains",
        "/domains/{name}",
        "/health",
    } <= set(spec["paths"])
    body = spec["paths"]["/plan"]["post"]["requestBody"]["content"]["application/json"]
    assert {"flagship", "symbolic"} <= set(body["examples"])
    assert client.get("/docs").status_code == 200


def test_the_schemas_name_the_librarys_planners_and_backends() -> None:
    assert schemas.PLANNERS == PLANNERS
    backend = schemas.PlanRequest.model_json_schema()["properties"]["backend"]
    assert tuple(backend["enum"]) == BACKENDS
