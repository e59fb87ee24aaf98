"""Typed reading of a world file's YAML, every error naming the file, the key and its line."""

from __future__ import annotations

from typing import Any

from franklin_bt.core.schema import LIST, NUMBER, Field, check
from franklin_bt.core.yamlfile import KeyPath, YamlDocument

COLOURS = ("red", "green", "blue")


class Reader:
    """Typed access to one YAML document, raising errors that point at the key."""

    def __init__(self, doc: YamlDocument) -> None:
        self.doc = doc

    def mapping(self, value: Any, path: KeyPath, allowed: set[str],
                required: tuple[str, ...] = ()) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.doc.error(path, "expected a mapping")
        for key in value:
            if key not in allowed:
                raise self.doc.error((*path, key),
                                     f"unknown key (expected one of: {', '.join(sorted(allowed))})")
        for key in required:
            if key not in value:
                raise self.doc.error((*path, key), "required key is missing")
        return value

    def number(self, value: Any, path: KeyPath, unit: str, minimum: float | None = None,
               exclusive: bool = False, maximum: float | None = None) -> float:
        return check(self.doc, path, value, Field(NUMBER, unit, minimum, maximum, exclusive))

    def vector(self, value: Any, path: KeyPath, length: int, unit: str) -> list[float]:
        return [float(v) for v in check(self.doc, path, value, Field(LIST, unit, length=length))]
