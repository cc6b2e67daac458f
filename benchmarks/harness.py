"""What every benchmark suite shares: timing samples (median, min, max), side-by-side
interleaved repeats, the main-table row, detail tables, machine facts, markdown.

A suite is a module with `run(quick: bool) -> SuiteResult`; `benchmarks/run.py` runs them and
writes BENCHMARKS.md. Times are kept in seconds and printed in a unit chosen per value.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "benchmarks" / "figures"
NO_VALUE = "—"


@dataclass(frozen=True)
class Timing:
    """Repeated measurements of one figure [s]; reported as median (min–max)."""

    samples: tuple[float, ...]

    @classmethod
    def of(cls, samples: Iterable[float]) -> Timing:
        values = tuple(float(s) for s in samples)
        if not values:
            raise ValueError("a timing needs at least one sample")
        return cls(values)

    @property
    def median(self) -> float:
        return statistics.median(self.samples)

    @property
    def low(self) -> float:
        return min(self.samples)

    @property
    def high(self) -> float:
        return max(self.samples)

    def scaled(self, factor: float) -> Timing:
        """The same samples times `factor` (e.g. per call from per batch)."""
        return Timing(tuple(s * factor for s in self.samples))

    def __str__(self) -> str:
        return f"{format_seconds(self.median)} ({format_range(self.low, self.high)})"


@dataclass(frozen=True)
class Row:
    """One line of the main table: ours beside the peer on the same task, same run.

    `pending` marks a slot whose figure is not measured yet (`note` says why)."""

    figure: str
    ours: Timing | None
    peer: Timing | None = None
    peer_name: str = ""
    note: str = ""
    pending: bool = False

    @property
    def ratio(self) -> float | None:
        """ours / peer of the medians (below 1: ours is faster)."""
        if self.ours is None or self.peer is None or self.peer.median == 0:
            return None
        return self.ours.median / self.peer.median


@dataclass
class Table:
    """A detail table: a title, column names and rows of already formatted cells."""

    title: str
    columns: Sequence[str]
    rows: list[Sequence[Any]] = field(default_factory=list)

    def add(self, *cells: Any) -> None:
        if len(cells) != len(self.columns):
            raise ValueError(f"{self.title}: {len(cells)} cells for {len(self.columns)} columns")
        self.rows.append(cells)


@dataclass
class SuiteResult:
    """What a suite measured: main-table rows, detail tables, notes, plots (PNG paths)."""

    name: str
    title: str
    rows: list[Row] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)
    seconds: float = 0.0


def pending_suite(name: str, title: str, figures: Sequence[str], why: str) -> SuiteResult:
    """A slot: a suite whose figures are not measured yet; one pending row names them all."""
    result = SuiteResult(name, title)
    result.rows = [Row(title, None, note=f"{'; '.join(figures)} — {why}", pending=True)]
    result.notes.append(f"**Pending.** To measure: {'; '.join(figures)}. {why}")
    return result


# -- measuring -----------------------------------------------------------------------------


def wall_time(function: Callable[[], Any]) -> tuple[float, Any]:
    """(seconds, return value) of one call."""
    began = time.perf_counter()
    value = function()
    return time.perf_counter() - began, value


def per_call_seconds(
    function: Callable[..., Any], arguments: Sequence[Sequence[Any]], repeats: int
) -> Timing:
    """Mean time per call over `arguments`, one sample per repeat."""
    return interleaved_per_call({"only": (function, arguments)}, repeats)["only"]


def interleaved_per_call(
    functions: dict[str, tuple[Callable[..., Any], Sequence[Sequence[Any]]]], repeats: int
) -> dict[str, Timing]:
    """Per-call timings of several functions measured side by side: each repeat runs every
    function over its arguments in turn (the order rotating between repeats), so slow phases of
    a noisy machine hit all of them alike."""
    samples: dict[str, list[float]] = {name: [] for name in functions}
    names = list(functions)
    for repeat in range(repeats):
        shift = repeat % len(names)
        for name in names[shift:] + names[:shift]:
            function, arguments = functions[name]
            began = time.perf_counter()
            for args in arguments:
                function(*args)
            samples[name].append((time.perf_counter() - began) / len(arguments))
    return {name: Timing.of(values) for name, values in samples.items()}


def interleaved(runs: dict[str, Callable[[int], float]], repeats: int) -> dict[str, Timing]:
    """Timings of several measurements side by side: `runs[name](repeat)` returns one sample
    [s]; each repeat runs every measurement once, the order rotating between repeats."""
    samples: dict[Any, list[float]] = {name: [] for name in runs}
    names = list(runs)
    for repeat in range(repeats):
        shift = repeat % len(names)
        for name in names[shift:] + names[:shift]:
            samples[name].append(runs[name](repeat))
    return {name: Timing.of(values) for name, values in samples.items()}


# -- the machine ---------------------------------------------------------------------------


def cpu_model() -> str:
    """The CPU's model name from /proc/cpuinfo (Linux), else platform's processor."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine() -> str:
    """CPU model, cores and Python version, for the machine column."""
    return f"{cpu_model()}, {os.cpu_count()} cores, Python {platform.python_version()}"


# -- formatting ----------------------------------------------------------------------------


def _unit(seconds: float) -> tuple[float, str]:
    magnitude = abs(seconds)
    if magnitude >= 1.0:
        return 1.0, "s"
    if magnitude >= 1e-3:
        return 1e3, "ms"
    return 1e6, "µs"


def _number(value: float) -> str:
    return f"{value:.3g}" if abs(value) < 100 else f"{value:.0f}"


def format_seconds(seconds: float) -> str:
    """A time in the unit that suits it: 12.3 µs, 4.56 ms, 1.23 s."""
    factor, unit = _unit(seconds)
    return f"{_number(seconds * factor)} {unit}"


def format_range(low: float, high: float) -> str:
    """min–max in the unit of the larger one."""
    factor, unit = _unit(high)
    return f"{_number(low * factor)}–{_number(high * factor)} {unit}"


def format_ratio(ratio: float | None) -> str:
    if ratio is None:
        return NO_VALUE
    return f"{ratio:.2f}" if ratio < 10 else f"{ratio:.0f}"


def markdown_table(columns: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """A GitHub markdown table; cells are str()-ed, pipes escaped."""

    def cell(value: Any) -> str:
        return str(value).replace("|", "\\|").replace("\n", " ")

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


def main_table(rows: Iterable[Row], machine_text: str) -> str:
    """The main table: figure | ours | peer | ratio | machine."""
    cells = []
    for row in rows:
        if row.pending:
            cells.append((row.figure, "*pending*", NO_VALUE, NO_VALUE, machine_text))
            continue
        peer = NO_VALUE if row.peer is None else f"{row.peer} {row.peer_name}".strip()
        ours = NO_VALUE if row.ours is None else str(row.ours)
        cells.append((row.figure, ours, peer, format_ratio(row.ratio), machine_text))
    return markdown_table(("figure", "ours", "peer", "ratio", "machine"), cells)


def suite_markdown(suite: SuiteResult, relative_to: Path) -> str:
    """A suite's section: its rows with notes, detail tables, notes and plots."""
    parts = [f"## {suite.title}", ""]
    noted = [row for row in suite.rows if row.note]
    if noted:
        parts += [
            f"- {row.figure}{' *(pending)*' if row.pending else ''}: {row.note}" for row in noted
        ] + [""]
    for table in suite.tables:
        parts += [f"**{table.title}**", "", markdown_table(table.columns, table.rows), ""]
    for note in suite.notes:
        parts += [note, ""]
    for figure in suite.figures:
        path = os.path.relpath(figure, relative_to)
        parts += [f"![{figure.stem}]({path})", ""]
    parts.append(f"*Suite run time: {suite.seconds:.1f} s.*")
    return "\n".join(parts)


def echo(*parts: Any) -> None:
    """Progress on stderr (the report goes to BENCHMARKS.md)."""
    print(*parts, file=sys.stderr, flush=True)


def print_suite(suite: SuiteResult) -> None:
    """A suite's tables and notes on stdout (a suite run as a script)."""
    print(f"machine: {machine()}")
    for table in suite.tables:
        print(table.title)
        print(markdown_table(table.columns, table.rows))
    for note in suite.notes:
        print(note)


def script_main(
    run: Callable[[bool, int], SuiteResult], doc: str, option: str = "--repeats", default: int = 5
) -> None:
    """The command line of a suite module: `option` sets its repeat count (`run(False, n)`),
    then its tables and notes are printed."""
    parser = argparse.ArgumentParser(description=doc.split("\n")[0])
    parser.add_argument(option, type=int, default=default, dest="count")
    print_suite(run(False, parser.parse_args().count))
