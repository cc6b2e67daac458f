"""Reading PDDL through unified-planning's PDDLReader, with every error located.

All PDDL parsing is the PDDLReader's. This module only reads the files, calls the reader, and
turns what it raises (pyparsing exceptions with `.lineno`/`.column`; its own SyntaxErrors whose
messages say "line: 11, col 39"; the odd KeyError) into an InputError naming the file, the line
and the column. No exception of unified-planning or pyparsing leaves this module.

unified-planning builds its environment (and so imports its engines) on the first reader:
about 0.4 s once per process, ConfigSpace and scipy.stats deferred (`lazy_configspace`).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING

from a2ml_tamp.errors import InputError, Location
from a2ml_tamp.pddl import lazy_configspace
from a2ml_tamp.pddl.parse_cache import parse_problem_string

if TYPE_CHECKING:
    from unified_planning.io import PDDLReader
    from unified_planning.model import Problem

_POSITION = re.compile(r"line:?\s*(\d+),\s*col:?\s*(\d+)")
_WRAPPED = re.compile(r"^\w+Error\((['\"])(.*)\1\)$", re.DOTALL)


def source_text(path_or_text: str | Path, source: str | None, what: str) -> tuple[str, str]:
    """The text and its name in errors. A Path, or a string without '(', is a file to read;
    any other string is the PDDL text itself."""
    if isinstance(path_or_text, Path) or "(" not in path_or_text:
        path = Path(path_or_text)
        name = source or str(path)
        try:
            return path.read_text(encoding="utf-8-sig"), name
        except OSError as error:
            reason = error.strerror or str(error)
            raise InputError(f"cannot read the {what} file: {reason}", Location(name)) from None
        except UnicodeDecodeError as error:
            message = f"the {what} file is not UTF-8 text ({error.reason})"
            raise InputError(message, Location(name)) from None
    return path_or_text, source or f"<{what}>"


def _reader() -> PDDLReader:
    """A new reader (cheap once the environment exists): readers keep state between parses."""
    lazy_configspace.install()  # the environment without ConfigSpace and scipy.stats
    from unified_planning.io import PDDLReader

    return PDDLReader()


def read_domain(text: str, source: str) -> Problem:
    """The domain `text` as a unified-planning Problem without objects; errors located in it."""
    try:
        return parse_problem_string(_reader(), text)
    except Exception as error:  # every failure of the reader is the text's fault
        raise located_error(error, text, source, "domain") from None


def read_problem(domain_text: str, text: str, source: str) -> Problem:
    """The problem `text` over a domain already read; errors located in the problem."""
    try:
        return parse_problem_string(_reader(), domain_text, text)
    except Exception as error:
        raise located_error(error, text, source, "problem") from None


def located_error(error: Exception, text: str, source: str, what: str) -> InputError:
    """An exception of the reader as an InputError at its line and column in `text`."""
    line = getattr(error, "lineno", None)
    column = getattr(error, "col", None) if line is not None else None
    message = str(error)
    if line is not None:  # pyparsing: "Expected ')', found end of text  (at char 3), (line:..)"
        message = message.split("  (at char")[0]
    else:
        found = _POSITION.search(message)
        if found:
            line, column = int(found.group(1)), int(found.group(2))
    message = _clean(message)
    if isinstance(error, KeyError) and error.args:
        name = str(error.args[0])
        message = f"unknown name {name!r} (an undeclared type?)"
        line, column = _find_word(text, name)
    if not message:
        message = type(error).__name__
    return InputError(f"bad PDDL {what}: {message}", Location(source, line, column))


def _clean(message: str) -> str:
    """The reader's message without its positions and wrappers."""
    first = message.strip().splitlines()[0] if message.strip() else ""
    wrapped = _WRAPPED.match(first)
    if wrapped:
        first = wrapped.group(2)
    for marker in (" found at line", " From line", " from line", "Error from line"):
        first = first.split(marker)[0]
    return first.strip().rstrip(".")


def _find_word(text: str, word: str) -> tuple[int | None, int | None]:
    """Where `word` first appears as a whole word outside comments (1-based), if it does."""
    pattern = re.compile(rf"(?<![\w?-]){re.escape(word)}(?![\w-])", re.IGNORECASE)
    for number, line in enumerate(text.splitlines(), start=1):
        code = line.split(";", 1)[0]
        found = pattern.search(code)
        if found:
            return number, found.start() + 1
    return None, None
