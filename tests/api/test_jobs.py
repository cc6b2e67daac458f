"""Plan jobs on both engines (the embedded pool and Celery workers over a real Redis): the
same tests, the same answers."""

from __future__ import annotations

import contextlib
import json
import time
import uuid
from pathlib import Path
from typing import Any

import httpx
import pytest

import a2ml_tamp
from a2ml_tamp.outputs.result import validate
from tests.api.tasks import (
    CORRIDOR_DOMAIN,
    REACH_DOMAIN,
    REACH_PROBLEM,
    REACH_SCENE,
    corridor_problem,
    hard_task,
    plan_body,
)
from tests.api.test_bounds import orphaned_planners as all_orphaned_planners

pytestmark = pytest.mark.slow  # every test runs the service (and Redis, Celery workers)

PACKAGE = str(Path(a2ml_tamp.__file__).parent).encode()


def orphaned_planners() -> set[int]:
    """This checkout's symbolic planners left to init (a stopped plan's would be)."""
    mine = set()
    for pid in all_orphaned_planners():
        with contextlib.suppress(OSError):
            if PACKAGE in Path(f"/proc/{pid}/cmdline").read_bytes():
                mine.add(pid)
    return mine


REACH = plan_body(REACH_DOMAIN, REACH_PROBLEM, scene=REACH_SCENE, robot="coman_right_arm")


def wait_finished(client: httpx.Client, job_id: str, timeout_s: float = 90.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job = client.get(f"/jobs/{job_id}").json()
        if job["state"] in ("done", "failed"):
            return job
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} did not finish in {timeout_s:g} s")


def events(client: httpx.Client, job_id: str) -> list[tuple[str, dict[str, Any]]]:
    """The job's server-sent events, read to the end of the stream."""
    found: list[tuple[str, dict[str, Any]]] = []
    kind = ""
    with client.stream("GET", f"/jobs/{job_id}/events") as stream:
        assert stream.status_code == 200
        assert stream.headers["content-type"].startswith("text/event-stream")
        for line in stream.iter_lines():
            if line.startswith("event:"):
                kind = line.split(":", 1)[1].strip()
            elif line.startswith("data:"):
                found.append((kind, json.loads(line.split(":", 1)[1])))
    return found


def test_a_job_is_queued_run_and_kept_with_its_result(engine_client: httpx.Client) -> None:
    response = engine_client.post("/jobs", json=REACH)
    assert response.status_code == 202, response.text
    job = response.json()
    assert response.headers["location"] == f"/jobs/{job['id']}"
    assert job["state"] in ("queued", "running")
    done = wait_finished(engine_client, job["id"])
    assert done["state"] == "done" and done["attempts"] == 1
    assert done["result"]["status"] == "solved"
    validate(done["result"])
    kept = engine_client.get(f"/plans/{job['id']}")
    assert kept.status_code == 200 and kept.json()["trajectory"] == done["result"]["trajectory"]


def test_its_events_are_queued_started_each_action_then_done(engine_client: httpx.Client) -> None:
    job = engine_client.post("/jobs", json=REACH).json()
    kinds = [kind for kind, _ in events(engine_client, job["id"])]
    assert kinds == ["queued", "started", "action", "done"], kinds
    seen = events(engine_client, job["id"])  # read again after the end: the same, ended
    assert [kind for kind, _ in seen] == kinds
    assert seen[2][1]["action"] == "(reach-out)" and seen[2][1]["ok"] is True


def test_the_same_idempotency_key_is_the_same_job(engine_client: httpx.Client) -> None:
    key = uuid.uuid4().hex
    body = plan_body(CORRIDOR_DOMAIN, corridor_problem(4))
    first = engine_client.post("/jobs", json=body, headers={"Idempotency-Key": key})
    again = engine_client.post("/jobs", json=body, headers={"Idempotency-Key": key})
    other = engine_client.post("/jobs", json=body, headers={"Idempotency-Key": key + "x"})
    assert first.status_code == 202 and again.status_code == 200
    assert again.json()["id"] == first.json()["id"] != other.json()["id"]
    bad = engine_client.post("/jobs", json=body, headers={"Idempotency-Key": "a b"})
    assert bad.status_code == 422 and bad.json()["error"] == "invalid_request"


def test_a_cancelled_job_stops_its_plan_and_the_next_is_served(
    engine_client: httpx.Client,
) -> None:
    domain, problem = hard_task(24)
    orphans_before = orphaned_planners()
    job = engine_client.post("/jobs", json=plan_body(domain, problem, timeout_s=60)).json()
    deadline = time.monotonic() + 60
    while engine_client.get(f"/jobs/{job['id']}").json()["state"] != "running":
        assert time.monotonic() < deadline
        time.sleep(0.1)
    started = time.monotonic()
    cancelled = engine_client.delete(f"/jobs/{job['id']}")
    assert cancelled.status_code == 200
    assert cancelled.json()["state"] == "failed"
    assert cancelled.json()["error"]["error"] == "cancelled"
    assert time.monotonic() - started < 5.0
    assert [k for k, _ in events(engine_client, job["id"])][-1] == "failed"
    answer = engine_client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(3)))
    assert answer.status_code == 200 and answer.json()["status"] == "solved"
    time.sleep(1.0)
    assert engine_client.get(f"/jobs/{job['id']}").json()["state"] == "failed"  # not resumed
    assert orphaned_planners() <= orphans_before  # its symbolic planner was stopped too


def test_post_plan_is_a_job_of_the_same_store(engine_client: httpx.Client) -> None:
    answer = engine_client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(5)))
    assert answer.status_code == 200
    plan_id = answer.json()["plan_id"]
    job = engine_client.get(f"/jobs/{plan_id}").json()
    assert job["state"] == "done" and job["result"]["status"] == "solved"
    assert len(job["result"]["plan"]) == 4


def test_a_job_with_a_bad_input_is_refused_at_once(engine_client: httpx.Client) -> None:
    response = engine_client.post("/jobs", json={**REACH, "robot": "nao"})
    assert response.status_code == 404 and response.json()["error"] == "unknown_name"
    bad_pddl = engine_client.post("/jobs", json=plan_body("(define (domain", corridor_problem(2)))
    job = wait_finished(engine_client, bad_pddl.json()["id"])
    assert job["state"] == "failed" and job["error"]["error"] == "invalid_input"
    assert job["error"]["location"]["source"] == "<domain>"


def test_unknown_jobs_are_json_404s(engine_client: httpx.Client) -> None:
    for method, path in (("GET", "/jobs/nope"), ("DELETE", "/jobs/nope"),
                         ("GET", "/jobs/nope/events"), ("GET", "/plans/nope")):  # fmt: skip
        response = engine_client.request(method, path)
        assert response.status_code == 404, (method, path)
        assert response.json()["error"] == "not_found"
