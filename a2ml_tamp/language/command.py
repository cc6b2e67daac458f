"""`a2ml-tamp parse TEXT|FILE`: check an A²ML text and print its normal form, or the error."""

from __future__ import annotations

from pathlib import Path
from typing import TextIO

from a2ml_tamp.errors import A2mlError, InputError
from a2ml_tamp.language.parser import parse, parse_file
from a2ml_tamp.language.printer import to_text


def run_parse_command(argument: str, out: TextIO, err: TextIO) -> int:
    """Parse `argument` (a file if one exists at that path, else the text itself); write the
    normal form to `out` and return 0, or write the located error to `err` and return 2."""
    path = _existing_file(argument)
    try:
        result = parse_file(path) if path is not None else parse(argument, source="<argument>")
        out.write(to_text(result) + "\n")
    except A2mlError as error:
        err.write(f"error: {error}\n")
        if isinstance(error, InputError):
            text = argument if path is None else _read(path)
            err.write(_pointer(text, error.location.line, error.location.column))
        return 2
    return 0


def _existing_file(argument: str) -> Path | None:
    try:
        path = Path(argument)
        return path if "\n" not in argument and path.is_file() else None
    except (OSError, ValueError):  # a name too long for the file system, or with a NUL
        return None


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return ""


def _pointer(text: str, line: int | None, column: int | None) -> str:
    """The offending line of `text` with a caret under `column` (empty if unknown)."""
    lines = text.splitlines()
    if line is None or column is None or not 1 <= line <= len(lines):
        return ""
    source = lines[line - 1]
    return f"  {source}\n  {' ' * (column - 1)}^\n"
