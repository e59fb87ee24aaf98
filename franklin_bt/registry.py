"""Which node names a tree file may use, with their typed parameters.

Our behaviours register themselves here; another package adds its own through the entry
point group `franklin_bt.behaviours` (each entry point names a module whose import
registers its classes with `@register`).
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from importlib import import_module
from importlib.metadata import entry_points
from typing import Any

ENTRY_POINT_GROUP = "franklin_bt.behaviours"


@dataclass(frozen=True)
class Param:
    """One parameter of a node: its type, unit and default (a config name or a value)."""

    name: str
    type: type | tuple[type, ...]
    unit: str
    doc: str
    default: Any = None  # a value, or "config:section.name"
    minimum: float | None = None
    maximum: float | None = None
    choices: tuple[str, ...] = ()
    required: bool = False


@dataclass(frozen=True)
class NodeSpec:
    name: str
    kind: str  # "behaviour", "condition", "decorator", "composite"
    factory: Any
    params: tuple[Param, ...]
    doc: str
    reads: tuple[str, ...] = ()
    writes: tuple[str, ...] = ()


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
    import_module("franklin_bt.behaviours.library")
    import_module("franklin_bt.tree_nodes")
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        import_module(ep.value.split(":")[0])


def nodes() -> dict[str, NodeSpec]:
    _load()
    return dict(_NODES)


def lookup(name: str) -> NodeSpec | None:
    _load()
    return _NODES.get(name)


def closest(name: str) -> list[str]:
    _load()
    return difflib.get_close_matches(name, list(_NODES), n=3, cutoff=0.4)
