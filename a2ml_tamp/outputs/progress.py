"""Progress of a solve on a terminal (completed in the outputs issue)."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any


@contextmanager
def progress_reporter(enabled: bool = True) -> Iterator[Any]:
    """A callback `progress(action, result)` for `solve`, or None when disabled."""
    yield None
