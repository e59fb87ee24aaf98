"""One way to say what a value may be, and one check of it, for every file the tools read.

A config parameter, a tree node's parameter, a world file's entry and a fault's setting are
each described by a `Field`: its kind, its unit, its bounds, its choices. `check` is the
only place a value is held against its description, so every file gets the same
one-line errors ("expected a number in m, got 'fast'", "expected at least 0.05 m").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from franklin_bt.core.yamlfile import KeyPath, YamlDocument

NUMBER, WHOLE, FLAG, TEXT, LIST = "number", "whole number", "flag", "text", "list"
UNITLESS = ("", "name", "count", "node", "bool")  # units that read badly after "in"


@dataclass(frozen=True)
class Field:
    kind: str  # NUMBER, WHOLE, FLAG, TEXT or LIST (of numbers)
    unit: str = ""
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False  # "more than" instead of "at least"
    choices: tuple[str, ...] = ()
    length: int | None = None  # of a LIST, when fixed

    @classmethod
    def like(cls, value: Any, unit: str = "", minimum: float | None = None,
             maximum: float | None = None) -> Field:
        """The field a default value implies: its kind, with the given unit and bounds."""
        if isinstance(value, bool):
            kind = FLAG
        elif isinstance(value, int):
            kind = WHOLE
        elif isinstance(value, float):
            kind = NUMBER
        elif isinstance(value, str):
            kind = TEXT
        else:
            kind = LIST
        return cls(kind, unit, minimum, maximum,
                   length=len(value) if kind == LIST and isinstance(value, list) else None)

    def describe(self) -> str:
        """What is expected, as the error messages say it."""
        if self.choices:
            return "one of " + ", ".join(self.choices)
        words = {NUMBER: "a number", WHOLE: "a whole number", FLAG: "true or false",
                 TEXT: "text", LIST: "a list of numbers" if self.length is None else
                 f"a list of {self.length} numbers"}[self.kind]
        return words + self._in_unit()

    def _in_unit(self) -> str:
        return f" in {self.unit}" if self.unit not in UNITLESS else ""


def check(doc: YamlDocument, path: KeyPath, value: Any, field: Field) -> Any:
    """`value` if it fits `field` (a number as float, a whole number as int), else the
    file's one-line error naming the key and its line."""
    def refuse(expected: str) -> Exception:
        return doc.error(path, f"expected {expected}, got {value!r}")

    if field.kind == FLAG:
        if not isinstance(value, bool):
            raise refuse(field.describe())
        return value
    if field.kind == TEXT:
        if not isinstance(value, str) or (field.choices and value not in field.choices):
            raise refuse(field.describe())
        return value
    if field.kind == LIST:
        if not isinstance(value, list) or (field.length is not None and
                                           len(value) != field.length):
            raise refuse(field.describe())
        item = Field(NUMBER, field.unit, field.minimum, field.maximum, field.exclusive_minimum)
        for i, v in enumerate(value):
            check(doc, (*path, i), v, item)
        return value
    if isinstance(value, bool) or not isinstance(value, int | float) or \
            not math.isfinite(value):
        raise refuse(Field(NUMBER, field.unit).describe() if field.kind == NUMBER
                     else field.describe())
    if field.kind == WHOLE and not isinstance(value, int):
        raise refuse(field.describe())
    unit = field._in_unit().removeprefix(" in")
    if field.minimum is not None and (value <= field.minimum if field.exclusive_minimum
                                      else value < field.minimum):
        word = "more than" if field.exclusive_minimum else "at least"
        raise refuse(f"{word} {field.minimum:g}{unit}")
    if field.maximum is not None and value > field.maximum:
        raise refuse(f"at most {field.maximum:g}{unit}")
    return int(value) if field.kind == WHOLE else float(value)
