"""The `franklin` command: one module a subcommand."""

from franklin_bt.cli.command_line import main

__all__ = ["main"]
