"""The installed `a2ml-tamp` console script: robots and inspect, run as a user would."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

from a2ml_tamp import load_arm

EXE = shutil.which("a2ml-tamp") or f"{sys.prefix}/bin/a2ml-tamp"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=60)


@pytest.mark.slow
def test_robots_lists_the_shipped_arms_with_limits():
    result = run("robots", "--json")
    assert result.returncode == 0, result.stderr
    rows = json.loads(result.stdout)
    names = [r["name"] for r in rows]
    assert names[:2] == ["centauro_right_arm", "coman_right_arm"] and "human_right_arm" in names
    coman = rows[1]
    assert coman["joint_names"][3] == "RElbj"
    assert coman["lower"][3] == pytest.approx(-2.3562) and coman["upper"][3] == 0.0
    text = run("robots").stdout
    assert "RWrj2" in text and "rad/s" in text


@pytest.mark.slow
def test_inspect_prints_both_states():
    q = "0.1,-0.3,0.2,-1.2,0.3,0.1,-0.2"
    result = run("inspect", "coman_right_arm", "--q", q, "--json")
    assert result.returncode == 0, result.stderr
    payload = json.loads(result.stdout)
    cpsa, hat = load_arm("coman_right_arm").states([float(v) for v in q.split(",")])
    np.testing.assert_allclose(payload["cpsa"]["P_w"], cpsa.P_w)
    assert payload["cpsa"]["theta_sw"] == pytest.approx(cpsa.theta_sw)
    assert payload["hat"]["alpha"] == pytest.approx(hat.alpha)
    human = run("inspect", "human_right_arm", "--q", "0,-10,0,-90,0,0,0", "--deg")
    assert human.returncode == 0 and "theta_sw" in human.stdout and "alpha" in human.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("inspect", "no_such_arm"), "unknown robot 'no_such_arm'; valid: centauro_right_arm"),
        (("inspect", "coman_right_arm", "--q", "1,2,3"), "7 comma-separated"),
        (("inspect", "coman_right_arm", "--q", "a,0,0,0,0,0,0"), "not a number"),
    ],
)
def test_bad_input_exits_2_without_traceback(args, message):
    result = run(*args)
    assert result.returncode == 2
    assert message in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.slow  # a CLI subprocess on a real robot
def test_inspect_reports_a_near_arms_class_and_offsets():
    descriptor = "g1_right_arm"  # shipped in the robots extra
    text = run("inspect", str(descriptor))
    assert text.returncode == 0, text.stderr
    assert "near-anthropomorphic: S to axis 1 8.08 mm" in text.stdout
    payload = json.loads(run("inspect", str(descriptor), "--json").stdout)
    assert payload["arm_class"]["kind"] == "near"
    assert payload["arm_class"]["offsets"]["W to axis 7"] == pytest.approx(0.023, abs=1e-4)
