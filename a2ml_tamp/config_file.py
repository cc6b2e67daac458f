"""YAML / JSON input files whose every field knows its line, for located errors.

A `ConfigDocument` holds the plain data (dicts, lists, scalars) and, for each field
path such as ("obstacles", 2, "size"), the line and column it was written at, so a
validator can say `scene.yaml:14:9 [obstacles[2].size]: must be 3 positive numbers`.
JSON is read by the same YAML composer (JSON is YAML 1.2 flow syntax).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from a2ml_tamp.errors import InputError, Location

FieldPath = tuple[str | int, ...]


def field_name(path: FieldPath) -> str:
    """'obstacles[2].size' for ('obstacles', 2, 'size')."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += f".{part}" if text else part
    return text


@dataclass(frozen=True)
class ConfigDocument:
    """Parsed data plus the line/column of every field (1-based)."""

    data: Any
    source: str
    positions: Mapping[FieldPath, tuple[int, int]] = field(default_factory=dict)

    def location(self, path: FieldPath = ()) -> Location:
        """The location of `path`, or of its nearest written ancestor."""
        probe = tuple(path)
        while probe and probe not in self.positions:
            probe = probe[:-1]
        line, column = self.positions.get(probe, (None, None))
        return Location(self.source, line, column, field_name(tuple(path)) or None)

    def error(self, path: FieldPath, message: str) -> InputError:
        return InputError(message, self.location(path))


def _walk(node: yaml.Node, path: FieldPath, positions: dict[FieldPath, tuple[int, int]]) -> Any:
    positions[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
    if isinstance(node, yaml.MappingNode):
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            key = yaml.safe_load(yaml.serialize(key_node)) if key_node.tag else key_node.value
            key = str(key)
            if key in out:
                line = key_node.start_mark.line + 1
                raise InputError(f"duplicate key {key!r}", Location("", line))
            out[key] = _walk(value_node, (*path, key), positions)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_walk(item, (*path, i), positions) for i, item in enumerate(node.value)]
    return _SCALARS.construct_object(node)


# builds scalar values from composed nodes (their tags are resolved): what safe_load would
# give, without serialising and re-parsing every scalar (seconds for a long descriptor)
_SCALARS = yaml.SafeLoader("")


def parse_config_text(text: str, source: str = "<text>") -> ConfigDocument:
    """Parse YAML or JSON text; syntax errors are located."""
    try:
        node = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        line = mark.line + 1 if mark is not None else None
        column = mark.column + 1 if mark is not None else None
        raise InputError(
            f"not valid YAML/JSON: {exc.problem}", Location(source, line, column)
        ) from None
    except yaml.YAMLError as exc:
        raise InputError(f"not valid YAML/JSON: {exc}", Location(source)) from None
    if node is None:
        return ConfigDocument({}, source, {(): (1, 1)})
    positions: dict[FieldPath, tuple[int, int]] = {}
    try:
        data = _walk(node, (), positions)
    except InputError as exc:
        raise InputError(exc.message, Location(source, exc.location.line)) from None
    return ConfigDocument(data, source, positions)


def load_config_file(path: str | Path) -> ConfigDocument:
    """Read and parse a YAML or JSON file; a missing or unreadable file is an InputError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("file not found", Location(str(path))) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read: {exc}", Location(str(path))) from None
    return parse_config_text(text, str(path))


def from_data(data: Any, source: str = "<data>") -> ConfigDocument:
    """Wrap already-parsed data (e.g. a JSON body) so validators can name fields."""
    return ConfigDocument(data, source, {})


class FieldReader:
    """Typed, located access to the fields of a ConfigDocument mapping."""

    def __init__(self, document: ConfigDocument, path: FieldPath = ()) -> None:
        self.document = document
        self.path = path
        value = self._value(path)
        if not isinstance(value, dict):
            raise document.error(path, "must be a mapping of fields")
        self.data: dict[str, Any] = value

    def _value(self, path: FieldPath) -> Any:
        value = self.document.data
        for part in path:
            value = value[part]
        return value

    def error(self, key: str | int | None, message: str) -> InputError:
        path = self.path if key is None else (*self.path, key)
        return self.document.error(path, message)

    def has(self, key: str) -> bool:
        return key in self.data

    def keys(self) -> Iterator[str]:
        return iter(self.data)

    def reject_unknown(self, allowed: set[str] | frozenset[str]) -> None:
        """Refuse fields that are not in `allowed` (a typo should not pass silently)."""
        for key in self.data:
            if key not in allowed:
                raise self.error(key, f"unknown field; valid fields: {', '.join(sorted(allowed))}")

    def child(self, key: str) -> FieldReader:
        if key not in self.data:
            raise self.error(None, f"missing field {key!r}")
        return FieldReader(self.document, (*self.path, key))

    def get(self, key: str, default: Any = None) -> Any:
        return self.data.get(key, default)

    def string(self, key: str, default: str | None = None) -> str:
        if key not in self.data:
            if default is None:
                raise self.error(None, f"missing field {key!r}")
            return default
        value = self.data[key]
        if not isinstance(value, str) or not value:
            raise self.error(key, "must be a non-empty string")
        return value

    def number(
        self,
        key: str,
        default: float | None = None,
        *,
        minimum: float | None = None,
        exclusive_minimum: float | None = None,
    ) -> float:
        if key not in self.data:
            if default is None:
                raise self.error(None, f"missing field {key!r}")
            return default
        value = self.data[key]
        if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
            raise self.error(key, f"must be a finite number, got {value!r}")
        if minimum is not None and value < minimum:
            raise self.error(key, f"must be >= {minimum}, got {value}")
        if exclusive_minimum is not None and value <= exclusive_minimum:
            raise self.error(key, f"must be > {exclusive_minimum}, got {value}")
        return float(value)

    def vector(self, key: str, length: int, default: list[float] | None = None) -> np.ndarray:
        if key not in self.data:
            if default is None:
                raise self.error(None, f"missing field {key!r}")
            return np.asarray(default, dtype=float)
        return self.vector_value(self.data[key], key, length)

    def vector_value(self, value: Any, key: str | int, length: int) -> np.ndarray:
        ok = (
            isinstance(value, list)
            and len(value) == length
            and all(
                isinstance(v, int | float) and not isinstance(v, bool) and np.isfinite(v)
                for v in value
            )
        )
        if not ok:
            raise self.error(key, f"must be a list of {length} finite numbers, got {value!r}")
        return np.asarray(value, dtype=float)

    def string_list(self, key: str) -> list[str]:
        value = self.data.get(key)
        if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
            raise self.error(key if key in self.data else None, "must be a list of names")
        return list(value)
