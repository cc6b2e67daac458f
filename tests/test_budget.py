"""The time budget: one name (`timeout_s`), one default, the former names still accepted."""

from __future__ import annotations

import inspect

import pytest

from a2ml_tamp import facade
from a2ml_tamp.budget import DEFAULT_TIMEOUT_S, checked_timeout_s, renamed_timeout
from a2ml_tamp.cli import build_parser
from a2ml_tamp.errors import InputError
from a2ml_tamp.execution import plan_action
from a2ml_tamp.pddl import plan
from a2ml_tamp.tamp import solve_task


def test_every_entry_point_takes_timeout_s_with_the_one_default() -> None:
    for function in (facade.solve, solve_task, plan_action, plan):
        parameter = inspect.signature(function).parameters["timeout_s"]
        assert parameter.default == DEFAULT_TIMEOUT_S, function.__qualname__
    assert build_parser().parse_args(["solve", "d", "p"]).timeout_s == DEFAULT_TIMEOUT_S


def test_the_cli_still_reads_its_former_flag() -> None:
    parser = build_parser()
    assert parser.parse_args(["solve", "d", "p", "--timeout", "5"]).timeout_s == 5.0
    assert parser.parse_args(["solve", "d", "p", "--timeout-s", "7"]).timeout_s == 7.0


def test_a_former_keyword_warns_and_is_used() -> None:
    with pytest.warns(DeprecationWarning, match=r"solve\(timeout=...\) is deprecated"):
        assert renamed_timeout(DEFAULT_TIMEOUT_S, 5.0, "timeout", "solve") == 5.0
    assert renamed_timeout(9.0, None, "timeout", "solve") == 9.0
    # through the facade: the old keyword's value is the one checked
    with pytest.warns(DeprecationWarning), pytest.raises(InputError, match="positive"):
        facade.solve("push_box", "push_box/paper_task", timeout=0)


@pytest.mark.parametrize("bad", [0, -1.0, float("nan"), float("inf"), "10", True])
def test_a_bad_budget_is_refused_naming_the_field(bad) -> None:
    with pytest.raises(InputError) as caught:
        checked_timeout_s(bad)
    assert caught.value.location.field == "timeout_s"


def test_the_budget_counts_the_loading_too() -> None:
    """A budget spent before the loop starts (reading the task, building the world) is answered
    as a timeout right after the loading, with a result a viewer can read."""
    from a2ml_tamp.outputs.result import result_to_json, validate

    result = facade.solve("push_box", "push_box/paper_task", timeout_s=1e-4)
    assert result.status == "timeout"
    assert "while loading the task" in result.message
    assert result.steps == () and result.trajectory.duration == 0.0
    validate(result_to_json(result))


@pytest.mark.slow  # a full solve
def test_a_solve_reports_its_loading_within_its_total() -> None:
    result = facade.solve("wave_and_point", "wave_and_point/one_visitor", timeout_s=60)
    assert 0.0 < result.timings["loading_s"] < result.timings["total_s"]
