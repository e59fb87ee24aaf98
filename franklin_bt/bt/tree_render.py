"""Drawing a tree for documentation: ascii, dot, and svg or png through Graphviz.

Drawn from the tree itself, not from py_trees' display: the picture carries the tree's
name as its title, an included subtree is a labelled group, a name used twice is shown
as written (no asterisks), a node whose name is not its type shows its type, and a node
with children of our own (Recovery) is drawn as the composite it is. A node's parameters
are shown under it as Groot2 shows ports: those the file set (`params="set"`, the
default), all of them with their defaults (`"all"`), or none. The picture comes from the
Graphviz `dot` command if the machine has one, else from graphviz-pure, a dot-compatible
renderer installed from PyPI with this package, so drawing works after a plain pip
set-up.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import py_trees

from franklin_bt.bt.node_spec import shown_value
from franklin_bt.core.schema import UNITLESS

_SEQUENCE, _SELECTOR, _PARALLEL, _DECORATOR, _LEAF, _OTHER = range(6)
_ASCII = {_SEQUENCE: "{-}", _SELECTOR: "{o}", _PARALLEL: "/_/", _DECORATOR: "-^-",
          _LEAF: "-->", _OTHER: "{*}"}
_SHAPES = {_SEQUENCE: ("box", "#ff9900"), _SELECTOR: ("octagon", "#00ccff"),
           _PARALLEL: ("parallelogram", "#ffcc00"), _DECORATOR: ("ellipse", "#dddddd"),
           _LEAF: ("ellipse", "#99e699"), _OTHER: ("box", "#ffcc99")}


def _kind(node: py_trees.behaviour.Behaviour) -> int:
    if isinstance(node, py_trees.composites.Sequence):
        return _SEQUENCE
    if isinstance(node, py_trees.composites.Selector):
        return _SELECTOR
    if isinstance(node, py_trees.composites.Parallel):
        return _PARALLEL
    if isinstance(node, py_trees.decorators.Decorator):
        return _DECORATOR
    return _OTHER if node.children else _LEAF


def _label(node: py_trees.behaviour.Behaviour) -> str:
    """The name as written; the type where the name does not say it, and (M) for a
    composite with memory."""
    kind = _kind(node)
    extra = []
    written = getattr(node, "tree_type", type(node).__name__)
    if node.name != written:
        extra.append(written)
    if getattr(node, "memory", False) and kind in (_SEQUENCE, _SELECTOR):
        extra.append("M")
    return node.name + (f" ({', '.join(extra)})" if extra else "")


def parameter_lines(node: py_trees.behaviour.Behaviour, shown: str = "set") -> list[str]:
    """`name: value unit` for the node's parameters: those its file set, or all."""
    built = getattr(node, "tree_params", None)
    if built is None or shown == "none":
        return []
    lines = []
    for p in built.spec.params:
        if p.type is dict or p.name == "memory" or (shown == "set" and p.name not in built.given):
            continue  # a condition is a node; memory is the label's (M)
        unit = f" {p.unit}" if p.unit not in UNITLESS else ""
        lines.append(f"{p.name}: {shown_value(built.values.get(p.name))}{unit}")
    return lines


def tree_rows(root: py_trees.behaviour.Behaviour, files: bool = True, params: str = "none"):
    """(depth, line, node) for every node, depth first: the line is the node's symbol,
    label, its parameters (`params`) and, for an included subtree, its file (unless
    `files` is False)."""
    def walk(node, depth: int):
        group = getattr(node, "included_from", None) if files else None
        note = f"   [{group}]" if group else ""
        ports = parameter_lines(node, params)
        given = f"  {{{', '.join(ports)}}}" if ports else ""
        yield depth, f"{_ASCII[_kind(node)]} {_label(node)}{given}{note}", node
        for child in node.children:
            yield from walk(child, depth + 1)

    yield from walk(root, 0)


def ascii_tree(root: py_trees.behaviour.Behaviour, title: str = "", params: str = "set") -> str:
    lines = [title] if title else []
    lines += [f"{'    ' * depth}{line}" for depth, line, _ in tree_rows(root, params=params)]
    return "\n".join(lines) + "\n"


def dot_source(root: py_trees.behaviour.Behaviour, title: str = "", params: str = "set") -> str:
    """Graphviz text: one dot node a tree node (by id, so repeated names stay apart),
    each included subtree a cluster labelled with its file."""
    out = ["digraph tree {", f'  label="{_quoted(title)}"; labelloc=t; fontsize=20;',
           '  graph [fontname="Helvetica", ordering=out]; node [fontname="Helvetica", '
           'style=filled];',
           "  edge [arrowhead=none];"]
    edges: list[str] = []
    clusters = 0

    def walk(node, indent: str) -> None:
        nonlocal clusters
        group = getattr(node, "included_from", None)
        if group:
            clusters += 1
            out.append(f"{indent}subgraph cluster_{clusters} {{")
            out.append(f'{indent}  label="{_quoted(group)}"; style=rounded; color="#888888";')
            indent += "  "
        shape, colour = _SHAPES[_kind(node)]
        label = "\\n".join(_quoted(line) for line in (_label(node),
                                                        *parameter_lines(node, params)))
        out.append(f'{indent}"{node.id}" [label="{label}", shape={shape}, '
                   f'fillcolor="{colour}"];')
        for child in node.children:
            edges.append(f'  "{node.id}" -> "{child.id}";')
            walk(child, indent)
        if group:
            out.append(f"{indent[:-2]}}}")

    walk(root, "  ")
    return "\n".join([*out, *edges, "}"]) + "\n"


def _quoted(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"', '\\"')


def renderer() -> str | None:
    for name in ("dot", "graphviz-pure"):
        found = shutil.which(name) or shutil.which(name, path=str(Path(sys.executable).parent))
        if found:
            return found
    return None


def render(root: py_trees.behaviour.Behaviour, fmt: str, title: str = "",
           params: str = "set") -> bytes:
    if fmt == "ascii":
        return ascii_tree(root, title, params).encode("utf-8")
    source = dot_source(root, title, params)
    if fmt == "dot":
        return source.encode("utf-8")
    program = renderer()
    if program is None:
        raise RuntimeError("no Graphviz renderer found: install the package's dependencies "
                           "(graphviz-pure) or Graphviz's dot")
    done = subprocess.run([program, f"-T{fmt}"], input=source.encode("utf-8"),
                          capture_output=True, check=False, timeout=120)
    if done.returncode != 0:
        raise RuntimeError(f"{Path(program).name} failed: "
                           f"{done.stderr.decode(errors='replace').strip()[:200]}")
    return done.stdout
