"""`franklin render TREE` and `franklin validate TREE`."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from franklin_bt.bt.tree_file import load_tree
from franklin_bt.bt.tree_paths import resolve_tree
from franklin_bt.bt.tree_render import FORMATS, render
from franklin_bt.core.config import Config


def add_parsers(sub: argparse._SubParsersAction) -> None:
    r = sub.add_parser("render", help="draw a tree for documentation")
    r.add_argument("tree")
    r.add_argument("--format", choices=FORMATS, default=None,
                   help="default: from the output's suffix, else ascii")
    r.add_argument("-o", "--output", type=Path, default=None, help="file (default: stdout)")
    r.set_defaults(handler=render_tree)
    v = sub.add_parser("validate", help="check a tree file without running it")
    v.add_argument("tree")
    v.set_defaults(handler=validate_tree)


def render_tree(args: argparse.Namespace, config: Config) -> int:
    fmt = args.format or (args.output.suffix.lstrip(".") if args.output and
                          args.output.suffix.lstrip(".") in FORMATS else "ascii")
    tree = load_tree(resolve_tree(args.tree), config)
    data = render(tree.root, fmt)
    if args.output is None:
        sys.stdout.buffer.write(data)
    else:
        args.output.parent.mkdir(parents=True, exist_ok=True)
        args.output.write_bytes(data)
        print(args.output)
    return 0


def validate_tree(args: argparse.Namespace, config: Config) -> int:
    tree = load_tree(resolve_tree(args.tree), config)
    count = sum(1 for _ in tree.root.iterate())
    print(f"{args.tree}: valid ({count} nodes from {len(tree.files)} file"
          f"{'s' if len(tree.files) != 1 else ''})")
    return 0
