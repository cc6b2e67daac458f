"""The shared status words: one enum each, equal to and printed as the words of the result JSON."""

from __future__ import annotations

import json

from a2ml_tamp.cli import EXIT_CODES
from a2ml_tamp.outputs.result import schema
from a2ml_tamp.pddl import CAUSES
from a2ml_tamp.status import FeedbackCause, TaskStatus


def test_the_task_statuses_are_the_schemas_and_each_has_an_exit_code() -> None:
    statuses = schema()["properties"]["status"]["enum"]
    assert sorted(statuses) == sorted(TaskStatus)
    assert set(EXIT_CODES) == set(TaskStatus)
    assert json.dumps({"status": TaskStatus.GEOMETRIC_FAILURE}) == '{"status": "geometric_failure"}'
    assert f"{TaskStatus.TIMEOUT}" == "timeout" and TaskStatus.SOLVED == "solved"


def test_the_domain_failure_causes_are_the_enum() -> None:
    assert tuple(CAUSES) == tuple(FeedbackCause)
