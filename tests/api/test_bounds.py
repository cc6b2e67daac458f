"""The bounds, on a server of one planning worker that takes at most 2 plans at once and
stops a worker 0.25 s past its job's deadline: bodies over the cap are 413; a plan over its
budget is stopped and answered `timeout` in about its budget, with nothing left running; a
plan beyond the cap is a 503 with Retry-After."""

from __future__ import annotations

import os
import signal
import threading
import time
from pathlib import Path

import httpx
import pytest

from a2ml_tamp.outputs.result import validate
from tests.api.conftest import Service
from tests.api.tasks import CORRIDOR_DOMAIN, corridor_problem, hard_task, plan_body

pytestmark = pytest.mark.slow  # every test here takes seconds (a full solve or a server)

CAP = 1_000_000  # the default body cap


def orphaned_planners() -> set[int]:
    """Planner workers (pddl/_worker.py) left to init: a stopped worker's children would be."""
    found = set()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes()
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        parent = int(stat[stat.rfind(")") + 2 :].split()[1])
        if b"pddl/_worker.py" in command and parent == 1:
            found.add(int(entry.name))
    return found


def test_a_body_over_the_cap_is_a_413(bounded_service: Service) -> None:
    with bounded_service.client() as client:
        padded = plan_body(CORRIDOR_DOMAIN, corridor_problem(3) + " " * CAP)
        response = client.post("/plan", json=padded)
        assert response.status_code == 413
        assert response.json()["error"] == "request_too_large"

        def chunks():  # no Content-Length: counted as it arrives
            for _ in range(12):
                yield b" " * 100_000

        streamed = client.post(
            "/plan", content=chunks(), headers={"content-type": "application/json"}
        )
        assert streamed.status_code == 413
        assert streamed.json()["error"] == "request_too_large"


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="counts processes through /proc")
def test_a_plan_over_its_budget_is_stopped_and_answered_timeout(bounded_service: Service) -> None:
    domain, problem = hard_task()
    budget = 3.0
    with bounded_service.client() as client:
        restarts = client.get("/health").json()["workers"]["restarts"]
        before = orphaned_planners()
        started = time.monotonic()
        response = client.post("/plan", json=plan_body(domain, problem, timeout_s=budget))
        elapsed = time.monotonic() - started
        assert response.status_code == 200, response.text
        result = response.json()
        validate(result)
        assert result["status"] == "timeout"
        assert budget - 0.5 <= elapsed <= budget + 3.0  # stopped at budget + 0.25 s
        assert result["trajectory"]["t"] == [0.0]  # the arm at rest where it started
        assert client.get("/health").json()["workers"]["restarts"] == restarts + 1
        time.sleep(0.5)
        assert orphaned_planners() - before == set(), "the stopped worker's planner lives on"
    bounded_service.wait_ready()  # the replacement
    with bounded_service.client() as client:
        again = client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(4)))
        assert again.status_code == 200 and again.json()["status"] == "solved"


def test_a_plan_beyond_the_cap_is_a_503_with_retry_after(bounded_service: Service) -> None:
    domain, problem = hard_task()
    answers: list[httpx.Response] = []

    def post() -> None:
        with bounded_service.client() as session:
            answers.append(session.post("/plan", json=plan_body(domain, problem, timeout_s=3)))

    threads = [threading.Thread(target=post) for _ in range(2)]
    for thread in threads:
        thread.start()
    with bounded_service.client() as client:
        deadline = time.monotonic() + 2.0
        while client.get("/health").json()["workers"]["in_flight"] < 2:
            assert time.monotonic() < deadline, "the two plans did not arrive"
            time.sleep(0.05)
        busy = client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(3)))
        assert busy.status_code == 503
        assert busy.json()["error"] == "busy"
        assert int(busy.headers["retry-after"]) >= 1
    for thread in threads:
        thread.join()
    assert [a.status_code for a in answers] == [200, 200]
    for answer in answers:  # one ran until stopped, one waited for the worker until its deadline
        assert answer.json()["status"] == "timeout"
    bounded_service.wait_ready()


def test_the_process_tree_helper_sees_the_servers_workers(bounded_service: Service) -> None:
    from a2ml_tamp.api.process_tree import descendants

    if not Path("/proc").is_dir():
        pytest.skip("needs /proc")
    below = descendants(bounded_service.process.pid)
    assert len(below) >= 2  # the planning worker and its planner worker
    assert os.getpid() not in below


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="finds the worker through /proc")
def test_a_worker_that_died_idle_is_replaced_and_the_plan_still_served(
    bounded_service: Service,
) -> None:
    from a2ml_tamp.api.process_tree import descendants

    bounded_service.wait_ready()
    workers = [
        pid
        for pid in descendants(bounded_service.process.pid)
        if b"a2ml_tamp.api.worker" in Path(f"/proc/{pid}/cmdline").read_bytes()
    ]
    assert len(workers) == 1
    os.kill(workers[0], signal.SIGKILL)
    time.sleep(0.2)
    with bounded_service.client() as client:
        restarts = client.get("/health").json()["workers"]["restarts"]
        response = client.post(
            "/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(3), timeout_s=60)
        )
        assert response.status_code == 200, response.text
        assert response.json()["status"] == "solved"
        assert client.get("/health").json()["workers"]["restarts"] == restarts + 1
