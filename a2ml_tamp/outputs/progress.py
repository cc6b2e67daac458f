"""Progress of a solve on a terminal (rich): a live line while the next action is planned,
and one line per refined action with its type, time span and every segment (solver,
status, duration).

`progress_reporter(enabled)` is a context manager yielding the callback
`progress(action, action_result)` that `a2ml_tamp.facade.solve` calls after each geometric
action, or None when disabled. It writes to standard error, and only when that is a
terminal: with `--quiet`, or piped, or in CI nothing is printed.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from rich.console import Console
from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn
from rich.text import Text

ProgressCallback = Callable[[Any, Any], None]


def _segments_text(result: Any) -> Text:
    text = Text()
    for record in result.segments:
        status = record.result.status.value
        style = "green" if record.result.done else "red"
        text.append(f"\n     segment {record.index + 1}: ", style="dim")
        text.append(f"{record.backend} ")
        text.append(status, style=style)
        text.append(f"  {record.t_end - record.t_start:.2f} s", style="dim")
        tried = [f"{b} {s}" for b, s, _ in record.attempts[:-1]]
        if tried:
            text.append(f"  (after {', '.join(tried)})", style="dim")
    return text


def action_line(number: int, action: Any, result: Any, seconds: float) -> Text:
    """The report of one refined action: ✓/✗, its number, name, type, duration, segments."""
    ok = bool(result.ok)
    line = Text()
    line.append("✓ " if ok else "✗ ", style="bold green" if ok else "bold red")
    line.append(f"{number:>2}. {action!s:<32}", style="bold")
    decomposition = result.decomposition
    line.append(f" type {decomposition.type.value:<4}")
    line.append(f" {result.trajectory.duration:6.2f} s of motion", style="cyan")
    line.append(f"  planned in {seconds:.2f} s", style="dim")
    if not ok:
        line.append(f"\n     {result.status}: {result.message}", style="red")
    line.append_text(_segments_text(result))
    return line


@contextmanager
def progress_reporter(
    enabled: bool = True, console: Console | None = None
) -> Iterator[ProgressCallback | None]:
    """The progress callback for `solve` (module docstring), or None when disabled or when
    `console` (default: standard error) is not a terminal."""
    console = console if console is not None else Console(stderr=True)
    if not enabled or not console.is_terminal:
        yield None
        return
    count = 0
    last = time.perf_counter()
    with Progress(
        SpinnerColumn(),
        TextColumn("{task.description}"),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as bar:
        task = bar.add_task("planning the task (symbolic plan, then action 1)", total=None)

        def progress(action: Any, result: Any) -> None:
            nonlocal count, last
            count += 1
            now = time.perf_counter()
            bar.console.print(action_line(count, action, result, now - last))
            last = now
            upcoming = "replanning" if not result.ok else f"planning action {count + 1}"
            bar.update(task, description=f"{upcoming} (after {action})")

        yield progress
