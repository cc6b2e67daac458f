"""`a2ml-tamp solve` for real, in a subprocess: the plan result JSON and the exit codes of
docs/ARCHITECTURE.md (0 solved, 1 no plan, 2 bad input), and a plain domain's symbolic-only result.

The solve of the flagship takes about 6 s here (the process's imports included)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from a2ml_tamp.facade import solve
from tests.pddl.helpers import PLAIN_DOMAIN, PLAIN_PROBLEM

UNSOLVABLE = """; nothing in the hand and the hand nowhere: no push_box action applies
(define (problem stuck)
  (:domain push_box)
  (:objects box-a - box thing - item)
  (:init)
  (:goal (pushed-aside box-a)))
"""

BROKEN = """(define (problem broken)
  (:domain push_box)
  (:objects box-a - box)
  (:init (holding box-a)
  (:goal (pushed-aside box-a)))
"""


def cli(*args: str, timeout: float = 180.0) -> subprocess.CompletedProcess[str]:
    command = shutil.which("a2ml-tamp")
    prefix = [command] if command else [sys.executable, "-m", "a2ml_tamp.cli"]
    return subprocess.run(
        [*prefix, *args], capture_output=True, text=True, timeout=timeout, check=False
    )


@pytest.mark.slow
def test_the_flagship_from_the_command_line(tmp_path) -> None:
    out = tmp_path / "plan.json"
    done = cli(
        "solve", "push_box", "push_box/paper_task", "--robot", "coman_right_arm", "--out", str(out)
    )
    assert done.returncode == 0, done.stderr
    result = json.loads(out.read_text())
    assert result["status"] == "solved"
    assert result["robot"]["name"] == "coman_right_arm"
    assert "<robot" in result["robot"]["urdf"]
    assert [step["action"] for step in result["plan"]][3:5] == [
        "(approach-to-move box-b)",
        "(move-away box-b box-a)",
    ]
    assert [step["type"] for step in result["plan"]] == ["III", "IV", "V", "II", "I", "V", "I"]
    assert result["replans"][0]["failed_action"] == "(push box-a)"
    assert "(obstructs box-b box-a)" in result["replans"][0]["fact_added"]
    verification = result["verification"]
    assert verification["ok"] is True and verification["min_clearance"] > 0.0
    assert verification["max_limit_violation"] < 1e-9
    trajectory = result["trajectory"]
    assert len(trajectory["t"]) == len(trajectory["q"]) == len(trajectory["qd"]) > 100
    assert all(len(q) == 7 for q in trajectory["q"][:5])
    timings = result["timings"]
    assert timings["total_s"] >= timings["symbolic_s"] + timings["geometric_s"] - 1e-6
    names = {o["name"] for o in result["scene"]["obstacles"]}
    assert {"table", "trash-can"} <= names


@pytest.mark.slow
def test_no_plan_exits_1(tmp_path) -> None:
    problem = tmp_path / "stuck.pddl"
    problem.write_text(UNSOLVABLE)
    done = cli("solve", "push_box", str(problem), "--robot", "coman_right_arm")
    assert done.returncode == 1, done.stderr
    assert "unsolvable" in done.stdout


@pytest.mark.slow
@pytest.mark.parametrize(
    ("problem", "message"),
    [
        (BROKEN, "broken.pddl:6:1: bad PDDL problem"),
        (None, "unknown problem 'push_box/nope'; valid: push_box/boxes_swapped"),
    ],
)
def test_bad_input_exits_2_with_a_located_message(tmp_path, problem, message) -> None:
    if problem is None:
        target = "push_box/nope"
    else:
        path = tmp_path / "broken.pddl"
        path.write_text(problem)
        target = str(path)
    done = cli("solve", "push_box", target)
    assert done.returncode == 2
    assert message in done.stderr
    assert "Traceback" not in done.stderr + done.stdout


def test_a_plain_domain_gives_a_symbolic_only_result() -> None:
    result = solve(PLAIN_DOMAIN, PLAIN_PROBLEM, robot="coman_right_arm", timeout_s=60)
    assert result.status == "solved"
    assert result.symbolic_only is True
    assert [str(s.action) for s in result.steps] == [
        "(go c1 c2)",
        "(go c2 c3)",
        "(go c3 c2)",
        "(go c2 c1)",
    ]
    assert all(step.result is None for step in result.steps)
    assert result.trajectory.duration == 0.0
    assert result.verification["ok"] is True
