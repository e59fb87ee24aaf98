"""The `franklin` command: one module a subcommand (command_line.py holds them together).

`main` is the console script. It catches Ctrl-C from the first import on, so an
interrupt at any moment ends with one line and exit 130, never a traceback.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence


def main(argv: Sequence[str] | None = None) -> int:
    try:
        from franklin_bt.cli.command_line import main as run

        return run(argv)
    except KeyboardInterrupt:
        print("franklin: interrupted", file=sys.stderr)
        return 130


__all__ = ["main"]
