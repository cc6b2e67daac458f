"""What a2ml-tamp reads of an SRDF: its disabled collision pairs."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from a2ml_tamp.errors import Location, RobotModelError


def read_disabled_collisions(path: Path) -> list[tuple[str, str, str]]:
    """(link1, link2, reason) of every `<disable_collisions>` of the SRDF at `path`."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise RobotModelError(f"cannot read SRDF: {exc}", Location(str(path))) from None
    pairs = []
    for element in root.iter("disable_collisions"):
        first, second = element.get("link1"), element.get("link2")
        if not first or not second:
            line = getattr(element, "sourceline", None)
            raise RobotModelError(
                "a <disable_collisions> needs link1 and link2", Location(str(path), line)
            )
        pairs.append((first, second, element.get("reason", "")))
    return pairs
