"""What hostile testing found, each fixed (issue: the service at scale, item 6): nesting
depth, scene sizes, abandoned requests, tiny budgets, the schema's bounds, seeds, memory,
and the server's own 400s, all answered as JSON that says what is wrong."""

from __future__ import annotations

import json
import socket
import time
from pathlib import Path

import httpx
import pytest

from tests.api.conftest import Service, start_service
from tests.api.tasks import CORRIDOR_DOMAIN, corridor_problem, hard_task, plan_body

CORRIDOR = plan_body(CORRIDOR_DOMAIN, corridor_problem(3))


def nested(depth: int) -> bytes:
    """A POST /plan body whose scene nests `depth` levels (the issue's was 960: 5.8 KB)."""
    inner = b"[" * (depth - 2) + b"]" * (depth - 2)
    return json.dumps(CORRIDOR)[:-1].encode() + b', "scene": {"obstacles": ' + inner + b"}}"


@pytest.mark.parametrize("depth", [40, 960, 2000])
def test_deep_nesting_is_a_422_that_says_so_and_leaks_no_worker(
    service: Service, depth: int
) -> None:
    with service.client() as client:
        for _ in range(3):  # more than the server's workers
            response = client.post(
                "/plan", content=nested(depth), headers={"content-type": "application/json"}
            )
            assert response.status_code == 422, response.text
            assert "nests deeper than 32 levels" in response.json()["message"]
        workers = client.get("/health").json()["workers"]
        assert workers["ready"] == workers["size"] and workers["in_flight"] == 0
        assert client.post("/plan", json=CORRIDOR).json()["status"] == "solved"


def test_a_scene_over_the_size_cap_is_a_422_at_once(client: httpx.Client) -> None:
    box = {"shape": "box", "size": [0.01, 0.01, 0.01], "pose": {"xyz": [2.0, 2.0, 2.0]}}
    scene = {"obstacles": [{**box, "name": f"o{i}"} for i in range(8000)]}
    started = time.monotonic()
    response = client.post("/plan", json={**CORRIDOR, "scene": scene, "timeout_s": 3})
    assert response.status_code == 422
    body = response.json()
    assert body["location"]["field"] == "scene.obstacles"
    assert "at most 1000 obstacles and objects" in body["message"]
    assert time.monotonic() - started < 3.0


def test_a_large_scene_is_answered_within_its_budget(client: httpx.Client) -> None:
    box = {"shape": "box", "size": [0.01, 0.01, 0.01], "pose": {"xyz": [2.0, 2.0, 2.0]}}
    scene = {"obstacles": [{**box, "name": f"o{i}"} for i in range(1000)]}
    domain, problem = hard_task(24)
    started = time.monotonic()
    response = client.post(
        "/plan", json=plan_body(domain, problem, scene=scene, timeout_s=3, robot="coman_right_arm")
    )
    elapsed = time.monotonic() - started
    assert response.status_code == 200 and response.json()["status"] == "timeout"
    assert elapsed < 3 + 1 + 1.5, elapsed  # the budget, the documented grace, the answer


def test_a_budget_too_small_to_plan_in_says_so(client: httpx.Client) -> None:
    response = client.post("/plan", json={**CORRIDOR, "timeout_s": 0.001})
    assert response.status_code == 200
    message = response.json()["message"]
    assert response.json()["status"] == "timeout"
    assert "too small" in message and "waited" not in message


@pytest.mark.parametrize(
    ("field", "value", "says"),
    [
        ("seed", True, "valid integer"),
        ("seed", 1.5, "valid integer"),
        ("timeout_s", "NaN", "finite number"),
        ("timeout_s", 301, "at most 300 s on this server"),
    ],
)
def test_bad_fields_are_422s_naming_them(
    client: httpx.Client, field: str, value: object, says: str
) -> None:
    text = json.dumps({**CORRIDOR, field: value}).replace('"NaN"', "NaN")
    response = client.post("/plan", content=text, headers={"content-type": "application/json"})
    assert response.status_code == 422, response.text
    body = response.json()
    assert body["location"]["field"] == field and says in body["message"]


def test_the_schema_states_the_servers_real_bounds(client: httpx.Client) -> None:
    schema = client.get("/openapi.json").json()["components"]["schemas"]["PlanRequest"]
    budget = next(o for o in schema["properties"]["timeout_s"]["anyOf"] if "type" in o)
    assert budget["maximum"] == 300  # the server's max_timeout_s, not the schema's 3600
    assert schema["properties"]["seed"]["type"] == "integer"
    assert schema["properties"]["robot"]["pattern"] == r"^[A-Za-z0-9][A-Za-z0-9_\-]*$"


def test_a_bad_content_length_is_a_json_400(service: Service) -> None:
    host, port = service.url.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=10) as raw:
        raw.sendall(
            b"POST /plan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: twelve\r\n\r\n{}"
        )
        answer = b""
        while chunk := raw.recv(65536):
            answer += chunk
    head, _, body = answer.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 400")
    assert b"content-type: application/json" in head.lower()
    error = json.loads(body)
    assert error["error"] == "invalid_request" and "cannot be parsed" in error["message"]


def test_abandoned_requests_free_their_slots_and_stop_their_plans(
    bounded_service: Service,
) -> None:
    domain, problem = hard_task(24)
    with bounded_service.client() as client:
        restarts = client.get("/health").json()["workers"]["restarts"]
    for _ in range(2):  # the server's 2 slots
        with (
            bounded_service.client(timeout=0.3) as impatient,
            pytest.raises(httpx.TimeoutException),
        ):
            impatient.post("/plan", json=plan_body(domain, problem, timeout_s=60))
    with bounded_service.client() as client:
        deadline = time.monotonic() + 3.0
        while client.get("/health").json()["workers"]["in_flight"] > 0:
            assert time.monotonic() < deadline, "the abandoned plans kept their slots"
            time.sleep(0.05)
        assert client.get("/health").json()["workers"]["restarts"] > restarts  # stopped
        bounded_service.wait_ready()
        answer = client.post("/plan", json=CORRIDOR)
        assert answer.status_code == 200 and answer.json()["status"] == "solved"


@pytest.mark.slow
def test_a_plan_over_the_memory_cap_is_a_clear_422(tmp_path: Path) -> None:
    # a cap below what a warm worker holds: the plan's first big allocation is refused
    capped = start_service(tmp_path / "capped", workers=1, worker_memory_mb=100)
    try:
        capped.wait_ready()
        objects = " ".join(f"o{i}" for i in range(12))
        domain = """(define (domain blow) (:requirements :strips)
          (:predicates (p ?a ?b ?c ?d ?e) (g))
          (:action a :parameters (?a ?b ?c ?d ?e) :precondition (p ?a ?b ?c ?d ?e) :effect (g)))"""
        problem = f"""(define (problem b) (:domain blow) (:objects {objects})
          (:init (p o0 o0 o0 o0 o0)) (:goal (g)))"""
        with capped.client() as client:
            response = client.post("/plan", json=plan_body(domain, problem, timeout_s=60))
            assert response.status_code == 422, response.text
            body = response.json()
            assert body["error"] == "over_memory_limit"
            assert "more memory than a planning worker may use here (100 MiB" in body["message"]
            capped.wait_ready()  # the worker at its cap was replaced
            assert client.get("/health").json()["workers"]["restarts"] >= 1
    finally:
        capped.stop()
