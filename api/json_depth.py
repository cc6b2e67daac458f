"""How deeply JSON nests: of parsed data (`data_depth`) and of raw text (`text_depth`).

Both walk without recursion, so a hostile body nested a thousand levels deep is measured, not
crashed on; both stop counting past `limit`.
"""

from __future__ import annotations

import re
from typing import Any

_STRING = re.compile(rb'"(?:[^"\\\\]|\\\\.)*"')


def data_depth(value: Any, limit: int = 1 << 30) -> int:
    """The nesting depth of lists and dicts in `value` (a scalar: 0), up to `limit` + 1."""
    deepest = 0
    stack = [(value, 1)]
    while stack:
        item, depth = stack.pop()
        if isinstance(item, dict | list | tuple):
            deepest = max(deepest, depth)
            if deepest > limit:
                return deepest
            children = item.values() if isinstance(item, dict) else item
            stack.extend((child, depth + 1) for child in children)
    return deepest


def text_depth(text: bytes, limit: int = 1 << 30) -> int:
    """The deepest nesting of [ ] and { } in JSON `text` outside strings, up to `limit` + 1."""
    bare = _STRING.sub(b"", text)
    depth = deepest = 0
    for byte in bare:
        if byte in b"[{":
            depth += 1
            if depth > deepest:
                deepest = depth
                if deepest > limit:
                    return deepest
        elif byte in b"]}":
            depth -= 1
    return deepest
