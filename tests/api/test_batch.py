"""`a2ml-tamp batch` for real: problems planned in parallel, one result file each, a summary
table; a second run skips what the first finished. Locally, and on the Celery workers."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from a2ml_tamp.outputs.result import validate
from tests.api.cluster import Cluster, cli
from tests.api.tasks import CORRIDOR_DOMAIN, corridor_problem

pytestmark = pytest.mark.slow  # batches through the service and the cluster


def problems(folder: Path, count: int) -> list[str]:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "domain.pddl").write_text(CORRIDOR_DOMAIN)
    paths = []
    for rooms in range(3, 3 + count):
        path = folder / f"walk{rooms}.pddl"
        path.write_text(corridor_problem(rooms))
        paths.append(str(path))
    return paths


def batch(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [*cli(), "batch", *args], capture_output=True, text=True, timeout=300, check=False
    )


def test_a_batch_plans_each_problem_once_and_resumes(tmp_path: Path) -> None:
    inputs = problems(tmp_path / "tasks", 3)
    out = tmp_path / "results"
    first = batch(*inputs, "--robot", "human_right_arm", "--out", str(out), "--workers", "2")
    assert first.returncode == 0, first.stderr
    files = sorted(out.glob("*.json"))
    assert [f.name for f in files] == [f"tasks__walk{n}.json" for n in (3, 4, 5)]
    for n, path in zip((3, 4, 5), files, strict=True):
        result = json.loads(path.read_text())
        validate(result)
        assert result["status"] == "solved" and len(result["plan"]) == n - 1
        assert result["robot"]["name"] == "human_right_arm"
    assert "status" in first.stdout and "replans" in first.stdout
    assert "3 planned, 0 skipped" in first.stdout
    (out / "tasks__walk4.json").unlink()
    again = batch(*inputs, "--robot", "human_right_arm", "--out", str(out), "--workers", "2")
    assert again.returncode == 0 and "1 planned, 2 skipped" in again.stdout


def test_a_batch_of_an_unknown_problem_is_a_clear_error(tmp_path: Path) -> None:
    run = batch("push_box/nope", "--out", str(tmp_path))
    assert run.returncode == 2
    assert "push_box/nope" in run.stderr and "Traceback" not in run.stderr


def test_a_batch_runs_on_the_cluster(cluster: Cluster, tmp_path: Path) -> None:
    inputs = problems(tmp_path / "tasks", 2)
    out = tmp_path / "results"
    run = batch(*inputs, "--out", str(out), "--broker", cluster.redis.url)
    assert run.returncode == 0, run.stderr
    assert len(list(out.glob("*.json"))) == 2 and "2 planned" in run.stdout
