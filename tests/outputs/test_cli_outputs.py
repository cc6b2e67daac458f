"""The outputs from the command line: `solve --out --format --plot`, `plot`, `view`."""

from __future__ import annotations

import io
import json

import pytest

from a2ml_tamp.cli import main
from a2ml_tamp.outputs.exports import write_export
from tests.outputs.conftest import TINY_DOMAIN, TINY_PROBLEM, TINY_SCENE


@pytest.mark.slow
def test_solve_writes_the_csv_and_the_plots(tmp_path):
    (tmp_path / "domain.pddl").write_text(TINY_DOMAIN, encoding="utf-8")
    (tmp_path / "problem.pddl").write_text(TINY_PROBLEM, encoding="utf-8")
    (tmp_path / "problem.scene.yaml").write_text(json.dumps(TINY_SCENE), encoding="utf-8")
    out = io.StringIO()
    code = main(
        [
            "solve", str(tmp_path / "domain.pddl"), str(tmp_path / "problem.pddl"),
            "--robot", "coman_right_arm", "--out", str(tmp_path / "plan.csv"),
            "--format", "csv", "--plot", str(tmp_path / "plots"),
        ],
        out,
    )  # fmt: skip
    assert code == 0, out.getvalue()
    lines = (tmp_path / "plan.csv").read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("t,q1,") and len(lines) > 100
    assert "wrote 6 plots" in out.getvalue()
    assert len(list((tmp_path / "plots").glob("*.png"))) == 6


@pytest.mark.slow
def test_plot_and_view_read_a_saved_result(tiny_data, tmp_path):
    saved = tmp_path / "plan.json"
    write_export(tiny_data, saved, "json")
    out = io.StringIO()
    assert main(["plot", str(saved), str(tmp_path / "figures")], out) == 0
    listed = out.getvalue().split()
    assert len(listed) == 6 and all(name.endswith(".png") for name in listed)
    out = io.StringIO()
    assert main(["view", str(saved)], out) == 0
    page = tmp_path / "plan.html"
    assert out.getvalue().strip() == str(page)
    assert "a2ml-data" in page.read_text(encoding="utf-8")


def test_a_result_that_is_not_one_is_refused(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"status": "solved"}), encoding="utf-8")
    assert main(["view", str(bad)], io.StringIO()) == 2
    assert "not a plan result" in capsys.readouterr().err
