"""Exports of a plan result: the JSON itself, CSV, and a ROS-style joint trajectory.

(The CSV and ROS exports are completed in the outputs issue; JSON is the contract.)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from a2ml_tamp.errors import UnknownNameError
from a2ml_tamp.outputs.result import dumps

FORMATS = ("json", "csv", "ros")


def write_export(data: dict[str, Any], path: Path, fmt: str = "json") -> None:
    """Write the plan result `data` to `path` as `fmt`."""
    if fmt not in FORMATS:
        raise UnknownNameError("export format", fmt, FORMATS)
    if fmt == "json":
        path.write_text(dumps(data), encoding="utf-8")
        return
    raise UnknownNameError("export format (not built yet)", fmt, ("json",))
