"""Nothing is lost, with real processes: a redis-server (append-only), two `a2ml-tamp worker`
processes and `a2ml-tamp serve` over them (tests/api/cluster.py). Skipped without
redis-server on a developer's machine; required when $CI is set."""

from __future__ import annotations

import json
import time
from typing import Any

import httpx
import pytest

from tests.api.cluster import VISIBILITY_TIMEOUT_S, Cluster
from tests.api.tasks import CORRIDOR_DOMAIN, corridor_problem, hard_task, plan_body
from tests.api.test_jobs import events, wait_finished

pytestmark = pytest.mark.slow  # redis-server, two Celery workers and the API, killed and restarted


def _running_on(client: httpx.Client, job_id: str, timeout_s: float = 60.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job = client.get(f"/jobs/{job_id}").json()
        if job["state"] == "running":
            return job
        time.sleep(0.05)
    raise AssertionError("the job did not start")


def _done_events(client: httpx.Client, job_id: str) -> int:
    return sum(kind == "done" for kind, _ in events(client, job_id))


def test_a_job_whose_worker_is_killed_completes_on_the_other_once(cluster: Cluster) -> None:
    with cluster.api.client() as client:
        domain, problem = hard_task(24)  # runs its whole budget: time to kill its worker
        job = client.post("/jobs", json=plan_body(domain, problem, timeout_s=3)).json()
        running = _running_on(client, job["id"])
        victim = running["worker"].split()[0].removeprefix("celery@")
        survivor = "w2" if victim == "w1" else "w1"
        cluster.worker(victim).kill9()
        done = wait_finished(client, job["id"], timeout_s=VISIBILITY_TIMEOUT_S + 60)
        assert done["state"] == "done", done
        assert done["result"]["status"] == "timeout"  # its plan, run to its budget
        assert done["attempts"] == 2
        assert done["worker"].startswith(f"celery@{survivor} ")
        assert _done_events(client, job["id"]) == 1
        kinds = [kind for kind, _ in events(client, job["id"])]
        assert kinds.count("started") == 2 and kinds[-1] == "done"
    cluster.start_worker(victim).wait_ready()


def test_queued_jobs_survive_a_redis_restart(cluster: Cluster) -> None:
    for worker in cluster.workers.values():
        worker.stop()
    with cluster.api.client() as client:
        ids = [
            client.post("/jobs", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(3 + i))).json()[
                "id"
            ]
            for i in range(5)
        ]
        assert all(client.get(f"/jobs/{i}").json()["state"] == "queued" for i in ids)
        assert cluster.redis.client().llen("a2ml-tamp") == 5
        cluster.redis.restart()
        assert cluster.redis.client().llen("a2ml-tamp") == 5  # the append-only file kept them
        for name in ("w1", "w2"):
            cluster.start_worker(name)
        for name in ("w1", "w2"):
            cluster.worker(name).wait_ready()
        for i, job_id in enumerate(ids):
            done = wait_finished(client, job_id)
            assert done["state"] == "done" and len(done["result"]["plan"]) == 2 + i


def test_results_outlive_a_restart_of_the_api(cluster: Cluster) -> None:
    with cluster.api.client() as client:
        answer = client.post("/plan", json=plan_body(CORRIDOR_DOMAIN, corridor_problem(4)))
        assert answer.status_code == 200
        plan_id = answer.json()["plan_id"]
    api = cluster.restart_api()
    with api.client() as client:
        kept = client.get(f"/plans/{plan_id}")
        assert kept.status_code == 200
        assert kept.json()["plan"] == answer.json()["plan"]
        assert client.get(f"/jobs/{plan_id}").json()["state"] == "done"


@pytest.mark.slow
def test_two_hundred_jobs_through_two_workers_each_end_once(cluster: Cluster) -> None:
    with cluster.api.client() as client:
        started = time.monotonic()
        ids = []
        for i in range(200):
            body = plan_body(CORRIDOR_DOMAIN, corridor_problem(2 + i % 5))
            response = client.post("/jobs", json=body, headers={"Idempotency-Key": f"bulk-{i}"})
            assert response.status_code == 202
            ids.append(response.json()["id"])
        assert len(set(ids)) == 200
        deadline = time.monotonic() + 240
        finished: dict[str, dict[str, Any]] = {}
        while len(finished) < 200:
            assert time.monotonic() < deadline, f"{len(finished)} of 200 finished"
            for job_id in ids:
                if job_id not in finished:
                    job = client.get(f"/jobs/{job_id}").json()
                    if job["state"] in ("done", "failed"):
                        finished[job_id] = job
            time.sleep(0.2)
        elapsed = time.monotonic() - started
    assert all(job["state"] == "done" for job in finished.values())
    assert all(job["attempts"] == 1 for job in finished.values())
    for i, job_id in enumerate(ids):  # each its own result, once
        assert len(finished[job_id]["result"]["plan"]) == 1 + i % 5
    workers = {job["worker"].split()[0] for job in finished.values()}
    assert workers == {"celery@w1", "celery@w2"}
    redis = cluster.redis.client()
    done = [
        sum(json.loads(fields[b"data"])["type"] == "done"
            for _, fields in redis.xrange(f"a2ml-tamp:events:{job_id}"))
        for job_id in ids
    ]  # fmt: skip
    assert done == [1] * 200
    print(f"200 jobs through 2 workers in {elapsed:.1f} s")
