"""The shared status words: one enum each, equal to and printed as the words of the result JSON."""

from __future__ import annotations

import json

from a2ml_tamp.cli import EXIT_CODES
from a2ml_tamp.outputs.result import schema
from a2ml_tamp.pddl import CAUSES
from a2ml_tamp.status import ActionStatus, FeedbackCause, TaskStatus, task_status


def test_the_task_statuses_are_the_schemas_and_each_has_an_exit_code() -> None:
    statuses = schema()["properties"]["status"]["enum"]
    assert sorted(statuses) == sorted(TaskStatus)
    assert set(EXIT_CODES) == set(TaskStatus)
    assert json.dumps({"status": TaskStatus.GEOMETRIC_FAILURE}) == '{"status": "geometric_failure"}'
    assert f"{TaskStatus.TIMEOUT}" == "timeout" and TaskStatus.SOLVED == "solved"


def test_the_domain_failure_causes_are_the_enum() -> None:
    assert tuple(CAUSES) == tuple(FeedbackCause)


def test_an_action_read_as_a_task_keeps_its_word_and_exit_code() -> None:
    mapped = {status: task_status(status) for status in ActionStatus}
    assert all(type(t) is TaskStatus and t.value == a.value for a, t in mapped.items())
    assert [EXIT_CODES[t] for t in mapped.values()] == [0, 1, 3]  # solved, failure, timeout
