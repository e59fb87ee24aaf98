"""The one error type that user input may raise: the CLI turns it into exit code 2."""

from __future__ import annotations


class InputError(ValueError):
    """Bad input (tree, world, config or argument), said in one line naming file and key."""

    def __init__(self, source: str, key: str, problem: str, line: int | None = None) -> None:
        where = f"{source}:{line}" if line is not None else source
        super().__init__(f"{where}: {key}: {problem}" if key else f"{where}: {problem}")
        self.source = source
        self.key = key
        self.line = line
