"""Progress: silent when disabled or not on a terminal; on a terminal, one report per
action with its type and every segment."""

from __future__ import annotations

import io

from rich.console import Console

from a2ml_tamp.facade import solve
from a2ml_tamp.outputs.progress import progress_reporter
from tests.outputs.conftest import TINY_DOMAIN, TINY_PROBLEM, TINY_SCENE


def _console(terminal: bool) -> tuple[Console, io.StringIO]:
    buffer = io.StringIO()
    return Console(file=buffer, force_terminal=terminal, width=120, color_system=None), buffer


def test_disabled_or_not_a_terminal_is_silent():
    for enabled, terminal in ((False, True), (True, False)):
        console, buffer = _console(terminal)
        with progress_reporter(enabled, console) as progress:
            assert progress is None
        assert buffer.getvalue() == ""


def test_each_action_and_segment_is_reported_on_a_terminal():
    console, buffer = _console(True)
    with progress_reporter(True, console) as progress:
        assert callable(progress)
        result = solve(
            TINY_DOMAIN, TINY_PROBLEM, scene=TINY_SCENE, robot="coman_right_arm",
            timeout_s=60, progress=progress,
        )  # fmt: skip
    assert result.solved
    text = buffer.getvalue()
    assert "✓  1. (lift)" in text and "type II" in text
    assert "✓  2. (push)" in text and "type I " in text
    assert text.count("segment 1: qp reached") == 2
    assert "(note)" not in text  # symbolic steps are not refined
