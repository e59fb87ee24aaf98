"""The `franklin` command.

Exit codes: 0 success, 1 the mission ran and failed (robot stopped), 2 bad input,
3 internal error, 130 interrupted (Ctrl-C). Every error is one line on stderr naming the
file and key or line. Building the parser imports no numerical module: each subcommand
loads what it needs when it runs, so `--help` answers at once.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from franklin_bt.cli.exit_codes import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_OK
from franklin_bt.core.errors import InputError


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and exit code 2."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see --help)\n")


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("franklin_bt")
    except PackageNotFoundError:  # run from a source tree that was never installed
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    from franklin_bt.cli import bench, calibrate, check, detect, perf, replay, run, trees, worlds

    parser = _Parser(prog="franklin", description="TurtleBot garage-parking missions as "
                     "behaviour trees, on the simulated or the lab robot.")
    parser.add_argument("--version", action="version", version=f"franklin {_version()}")
    parser.add_argument("--config", type=Path, default=None,
                        help="YAML file of parameter values laid over the defaults "
                        "(see `franklin config`)")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser,
                                metavar="COMMAND")
    run.add_parser(sub)
    check.add_parser(sub)
    trees.add_parsers(sub)
    worlds.add_parser(sub)
    replay.add_parser(sub)
    bench.add_parsers(sub)
    detect.add_parser(sub)
    calibrate.add_parser(sub)
    perf.add_parser(sub)
    config = sub.add_parser("config", help="print every parameter with its unit and reason")
    config.set_defaults(handler=_print_config)
    return parser


def _print_config(args: argparse.Namespace, config) -> int:
    from franklin_bt.core.config import describe

    print(describe(config))
    return EXIT_OK


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        from franklin_bt.core.config import load_config

        config = load_config(args.config)
        return int(args.handler(args, config))
    except InputError as exc:
        message = str(exc)
        print(message if message.startswith("franklin") else f"franklin: {message}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("franklin: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except Exception as exc:  # a bug of ours: say so in one line, exit 3
        print(f"franklin: internal error: {exc.__class__.__name__}: {exc}", file=sys.stderr)
        return EXIT_INTERNAL
