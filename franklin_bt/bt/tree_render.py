"""Drawing a tree for documentation: ascii, dot, and svg or png through Graphviz.

The dot text comes from py_trees itself; the picture from the Graphviz `dot` command if
the machine has one, else from graphviz-pure, a dot-compatible renderer installed from
PyPI with this package, so drawing works after a plain pip set-up.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import py_trees

FORMATS = ("ascii", "dot", "svg", "png")


def dot_source(root: py_trees.behaviour.Behaviour) -> str:
    """py_trees' graph; its memory mark (a circled M) is spelled out, since common fonts
    lack the glyph and pictures would show an empty box."""
    graph = py_trees.display.dot_tree(root, collapse_decorators=False)
    return graph.to_string().replace("\u24c2 ", "(M) ")


def renderer() -> str | None:
    for name in ("dot", "graphviz-pure"):
        found = shutil.which(name) or shutil.which(name, path=str(Path(sys.executable).parent))
        if found:
            return found
    return None


def render(root: py_trees.behaviour.Behaviour, fmt: str) -> bytes:
    if fmt == "ascii":
        return (py_trees.display.unicode_tree(root) + "\n").encode("utf-8")
    source = dot_source(root)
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
