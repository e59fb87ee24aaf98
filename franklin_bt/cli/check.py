"""`franklin check --robot turtlebot [--interactive]`: the lab robot checked before a run,
as a table with a verdict per line; exit 0 when every line passes, 1 otherwise."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


def add_parser(sub: argparse._SubParsersAction) -> None:
    check = sub.add_parser("check", help="pre-flight check of the lab robot: topics, rates, "
                           "latency, frames, intrinsics; with --interactive also odometry, "
                           "bumper, button and sound")
    check.add_argument("--robot", choices=("turtlebot",), required=True,
                       help="the robot to check: the lab's TurtleBot through robolab_turtlebot")
    check.add_argument("--interactive", action="store_true",
                       help="also the hands-on lines, each with a prompt: push the robot, "
                       "press a bumper and the button, listen for the sound")
    check.set_defaults(handler=run_check)


def run_check(args: argparse.Namespace, config: Config) -> int:
    from rich.console import Console
    from rich.table import Table

    from franklin_bt.missions.preflight import preflight
    from franklin_bt.robot.lab import import_robolab

    module = import_robolab()
    ask = (lambda prompt: input(f"{prompt} ")) if args.interactive else None
    lines = preflight(module, config, ask)
    table = Table(title="franklin check --robot turtlebot")
    for column in ("item", "measured", "expected", "verdict"):
        table.add_column(column)
    styles = {"ok": "green", "FAIL": "bold red", "skipped": "dim"}
    for line in lines:
        table.add_row(line.item, line.measured, line.expected,
                      f"[{styles[line.verdict]}]{line.verdict}[/]")
    Console(file=sys.stdout).print(table)
    failed = [line.item for line in lines if line.failed]
    if failed:
        print(f"{len(failed)} failed: {'; '.join(failed)}")
        return 1
    print("all checks passed" if not any(line.verdict == "skipped" for line in lines)
          else "passed (hands-on lines skipped: --interactive checks them)")
    return 0
