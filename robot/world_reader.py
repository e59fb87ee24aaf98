"""Typed reading of a world file's YAML, every error naming the file, the key and its line."""

from __future__ import annotations

import math
from typing import Any

from franklin_bt.yamlfile import KeyPath, YamlDocument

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
        if isinstance(value, bool) or not isinstance(value, int | float) \
                or not math.isfinite(value):
            raise self.doc.error(path, f"expected a number in {unit}, got {value!r}")
        if minimum is not None and (value <= minimum if exclusive else value < minimum):
            word = "more than" if exclusive else "at least"
            raise self.doc.error(path, f"expected {word} {minimum} {unit}, got {value!r}")
        if maximum is not None and value > maximum:
            raise self.doc.error(path, f"expected at most {maximum} {unit}, got {value!r}")
        return float(value)

    def vector(self, value: Any, path: KeyPath, length: int, unit: str) -> list[float]:
        if not isinstance(value, list) or len(value) != length:
            raise self.doc.error(path,
                                 f"expected a list of {length} numbers ({unit}), got {value!r}")
        return [self.number(v, (*path, i), unit) for i, v in enumerate(value)]
