"""Every example of NOTATION.md parses, and its normal form is the one shown."""

import re
from pathlib import Path

import pytest

from a2ml_tamp.language import parse, to_text

NOTATION = Path(__file__).resolve().parents[2] / "a2ml_tamp" / "language" / "NOTATION.md"
FENCED = re.findall(r"^```(\w*)\n(.*?)^```$", NOTATION.read_text(encoding="utf-8"), re.S | re.M)
BLOCKS = [body for language, body in FENCED if language != "python"]
# the names the one-line examples use
NAMES = (
    "MS1 = Ow Pw theta_sw^g(T=2); MS2 = Ow Pw theta_sw^g(T=2); MS3 = Ow Pw theta_sw^g(T=2)\n"
    "A1 = MS1 +Tr MS2; A2 = MS3\n"
)


def examples() -> list[str]:
    found = []
    for block in BLOCKS:
        if re.match(r"\w+ = ", block):  # a text of definitions
            found.append(block)
            continue
        if block.startswith("Os^p(rotation, axis=r, S=0.43"):
            found.append(block)  # one segment across its lines
            continue
        for line in block.splitlines():
            code = line.split("#")[0].strip()
            found.extend(part for part in re.split(r"\s{2,}", code) if part)
    return found


@pytest.mark.parametrize("text", examples())
def test_the_example_parses(text: str) -> None:
    if text == "void":
        parse(text, start="goal_constraint")
    elif re.search(r"\b(MS\d|A\d)\b", text) and " = " not in text:
        parse(NAMES + text)
    else:
        parse(text)


def test_the_normal_form_of_eq_12_is_the_one_shown() -> None:
    with_numbers = next(b for b in BLOCKS if "24.7deg" in b)
    shown = next(b for b in BLOCKS if b.startswith("Os^p(rotation, axis=r, S=0.4310963252425994"))
    assert to_text(parse(with_numbers)) + "\n" == shown
