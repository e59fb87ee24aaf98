"""Which node names a tree file may use, with their typed parameters.

py_trees' composites and decorators are here from the start (`tree_nodes`). Leaves come
from packages, franklin's own among them: each names, in the entry point group
`franklin_bt.behaviours` of its metadata, a module whose import registers its classes
with `@register` (franklin's is `franklin_bt.behaviours.library`, in pyproject.toml). The
registry names no module of theirs, so the layers below the leaves never import them.
"""

from __future__ import annotations

import difflib
from importlib.metadata import entry_points

from franklin_bt.bt.node_spec import NodeSpec
from franklin_bt.bt.tree_nodes import SPECS

ENTRY_POINT_GROUP = "franklin_bt.behaviours"


_NODES: dict[str, NodeSpec] = {}
_loaded = False


def register(cls):
    """Class decorator for a behaviour: reads NAME (default: class name), PARAMS, KIND,
    READS and WRITES from the class."""
    name = getattr(cls, "NAME", cls.__name__)
    doc = (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else ""
    _NODES[name] = NodeSpec(name, getattr(cls, "KIND", "behaviour"), cls,
                            tuple(getattr(cls, "PARAMS", ())), doc,
                            tuple(getattr(cls, "READS", ())), tuple(getattr(cls, "WRITES", ())))
    return cls


def add(spec: NodeSpec) -> None:
    _NODES[spec.name] = spec


def _load() -> None:
    global _loaded
    if _loaded:
        return
    _loaded = True
    for spec in SPECS:
        add(spec)
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        ep.load()


def nodes() -> dict[str, NodeSpec]:
    _load()
    return dict(_NODES)


def lookup(name: str) -> NodeSpec | None:
    _load()
    return _NODES.get(name)


def closest(name: str) -> list[str]:
    _load()
    return difflib.get_close_matches(name, list(_NODES), n=3, cutoff=0.4)
