"""docs/ARCHITECTURE.md's "Layers" table names the layers tests/test_layering.py enforces:
every top-level module at the same layer number, none missing, none extra."""

from __future__ import annotations

import re
from pathlib import Path

from tests.test_layering import LAYERS

DOC = Path(__file__).resolve().parents[1] / "docs" / "ARCHITECTURE.md"


def documented_layers(text: str) -> dict[str, int]:
    """module → layer number, from the rows `| N | `module`, ... | ...` of the Layers table."""
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    layers: dict[str, int] = {}
    for row in re.finditer(r"^\| (\d+) \| ([^|]+) \|", section, flags=re.MULTILINE):
        for module in re.findall(r"`([^`]+)`", row.group(2)):
            layers[module] = int(row.group(1))
    return layers


def test_the_layers_table_matches_the_enforced_layers() -> None:
    assert documented_layers(DOC.read_text(encoding="utf-8")) == LAYERS


def test_the_table_reader_reads_rows() -> None:
    text = (
        "## Layers\n\n| layer | modules |\n|---|---|\n| 0 | `errors` | x |\n| 3 | `a`, `b` | y |\n"
    )
    assert documented_layers(text + "\n## Next\n| 9 | `c` | z |\n") == {"errors": 0, "a": 3, "b": 3}
