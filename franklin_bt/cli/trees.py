"""`franklin render TREE`, `franklin validate TREE`, `franklin export TREE` and
`franklin nodes`."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from franklin_bt.cli.plugins import warn_unloaded
from franklin_bt.core.errors import InputError

if TYPE_CHECKING:
    from franklin_bt.core.config import Config

FORMATS = ("ascii", "dot", "svg", "png")
SUFFIXES = {".txt": "ascii", ".dot": "dot", ".gv": "dot", ".svg": "svg", ".png": "png"}
_TREE_HELP = ("tree file (.yaml or BT.CPP .xml), the name of a packaged tree, or NAME:PATH "
              "of a tree collection")


def add_parsers(sub: argparse._SubParsersAction) -> None:
    r = sub.add_parser("render", help="draw a tree for documentation")
    r.add_argument("tree", help=_TREE_HELP)
    r.add_argument("--format", choices=FORMATS, default=None,
                   help="ascii, dot, svg or png (default: from the output's suffix: .txt, "
                   ".dot/.gv, .svg, .png; ascii on the terminal)")
    r.add_argument("-o", "--output", type=Path, default=None,
                   help="file to write (default: the terminal)")
    r.add_argument("--params", choices=("set", "all", "none"), default="set",
                   help="parameters shown under each node: those the file sets (default), "
                   "all with their defaults, or none")
    r.set_defaults(handler=render_tree)
    v = sub.add_parser("validate", help="check a tree file without running it")
    v.add_argument("tree", help=_TREE_HELP)
    v.set_defaults(handler=validate_tree)
    e = sub.add_parser("export", help="write a tree as BehaviorTree.CPP v4 XML (Groot2 opens "
                       "it), or an XML tree as YAML")
    e.add_argument("tree", help=_TREE_HELP)
    e.add_argument("-o", "--output", type=Path, required=True,
                   help="FILE.xml: one BT.CPP file with every subtree and a TreeNodesModel; "
                   "FILE.yaml: the main tree, each subtree beside it as ID.yaml")
    e.set_defaults(handler=export_tree)
    n = sub.add_parser("nodes", help="list every node a tree may use, franklin's and the "
                       "plugins', with parameters and blackboard keys")
    n.add_argument("--json", action="store_true", help="print the catalogue as JSON")
    n.set_defaults(handler=list_nodes)


def output_format(given: str | None, output: Path | None) -> str:
    """The format asked for, else the output's suffix says it; a suffix that names no
    format, or one that contradicts --format, is refused before anything is drawn."""
    suffix = output.suffix.lower() if output is not None else ""
    by_suffix = SUFFIXES.get(suffix)
    if output is not None and by_suffix is None:
        raise InputError(str(output), "-o", f"unknown picture type {suffix or '(none)'!r} "
                         f"(expected {', '.join(SUFFIXES)})")
    if given is not None and by_suffix is not None and given != by_suffix:
        raise InputError(str(output), "--format", f"{given} does not fit a {suffix} file")
    return given or by_suffix or "ascii"


def render_tree(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.bt.tree_render import render

    fmt = output_format(args.format, args.output)
    tree = load_tree(resolve_tree(args.tree), config)
    warn_unloaded()
    data = render(tree.root, fmt, title=tree.name, params=args.params)
    if args.output is None:
        sys.stdout.buffer.write(data)
    else:
        args.output.parent.mkdir(parents=True, exist_ok=True)
        args.output.write_bytes(data)
        print(args.output)
    return 0


def validate_tree(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.bt.tree_paths import resolve_tree

    tree = load_tree(resolve_tree(args.tree), config)
    warn_unloaded()
    count = sum(1 for _ in tree.root.iterate())
    print(f"{args.tree}: valid ({count} nodes from {len(tree.files)} file"
          f"{'s' if len(tree.files) != 1 else ''})")
    return 0


def export_tree(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bt.tree_file import read_definitions
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.bt.tree_sources import write_yaml_definitions
    from franklin_bt.bt.tree_xml import write_xml

    suffix = args.output.suffix.lower()
    if suffix not in (".xml", ".yaml"):
        raise InputError(str(args.output), "-o", f"expected a .xml or .yaml file, got "
                         f"{suffix or '(no suffix)'!r}")
    if args.output.is_dir():
        raise InputError(str(args.output), "-o", "is a folder: expected a file name")
    definitions = read_definitions(resolve_tree(args.tree), config)
    warn_unloaded()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".xml":
        args.output.write_text(write_xml(definitions, config), encoding="utf-8")
        written = [args.output]
    else:
        written = write_yaml_definitions(definitions, args.output)
    for path in written:
        print(path)
    return 0


def list_nodes(args: argparse.Namespace, config: Config) -> int:
    import json

    from franklin_bt.bt.catalogue import catalogue, catalogue_text

    data = catalogue(config)
    if args.json:
        print(json.dumps(data, indent=2, default=str))
    else:
        sys.stdout.write(catalogue_text(data))
    return 0
