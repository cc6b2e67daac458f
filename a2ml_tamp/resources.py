"""Where the shipped robots, domains and problems live.

In a wheel they are package data under ``a2ml_tamp/shipped/``; in a source checkout
(an editable install) they are the repository's top-level folders.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def shipped_dir(kind: str) -> Path:
    """The folder of shipped `kind` ('robots', 'domains' or 'problems')."""
    installed = _PACKAGE / "shipped" / kind
    if installed.is_dir():
        return installed
    return _PACKAGE.parent / kind
