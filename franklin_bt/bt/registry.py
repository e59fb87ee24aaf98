"""Which node names a tree file may use, with their typed parameters.

py_trees' composites and decorators are here from the start (`tree_nodes`). Leaves come
from packages, franklin's own among them: each names, in the entry point group
`franklin_bt.behaviours` of its metadata, a module whose import registers its classes
with `@register` and declares its blackboard keys (`blackboard.declare_keys`).
franklin's is `franklin_bt.behaviours.library`, in pyproject.toml, and loads first; the
others follow in the order of their distribution's name. The registry names no module of
theirs, so the layers below the leaves never import them.

A plugin that cannot load is set aside whole, never half-registered: its module fails
to import, a node name or a key it declares is another package's, or a node of it
writes a key another node owns. `broken()` says which and why; trees that do not use it
still load, and a tree that names a node it would have brought says so.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points

from franklin_bt.bt import blackboard
from franklin_bt.bt.node_spec import NodeSpec
from franklin_bt.bt.tree_nodes import SPECS

ENTRY_POINT_GROUP = "franklin_bt.behaviours"
OWN_MODULE = "franklin_bt.behaviours.library"  # franklin's own entry point


class PluginError(ValueError):
    """A plugin's declaration that cannot be taken as it is."""


@dataclass(frozen=True)
class BrokenPlugin:
    package: str  # the distribution that names the entry point
    entry_point: str  # its name = module
    reason: str  # one line

    def line(self) -> str:
        return f"plugin {self.package} ({self.entry_point}) is not loaded: {self.reason}"


_NODES: dict[str, NodeSpec] = {}
_BROKEN: list[BrokenPlugin] = []
_loaded = False


def register(cls):
    """Class decorator for a behaviour: reads NAME (default: class name), PARAMS, KIND,
    READS, OPTIONAL_READS and WRITES from the class. A name another class holds is
    refused (`PluginError`), naming both."""
    name = getattr(cls, "NAME", cls.__name__)
    doc = summary(cls.__doc__ or "")
    add(NodeSpec(name, getattr(cls, "KIND", "behaviour"), cls,
                 tuple(getattr(cls, "PARAMS", ())), doc,
                 tuple(getattr(cls, "READS", ())), tuple(getattr(cls, "WRITES", ())),
                 tuple(getattr(cls, "OPTIONAL_READS", ())),
                 package=cls.__module__.split(".")[0]))
    return cls


def summary(doc: str) -> str:
    """A docstring's first sentence, on one line: the catalogue's one-line doc."""
    paragraph = " ".join(doc.strip().split("\n\n")[0].split())
    end = paragraph.find(". ")
    return paragraph if end < 0 else paragraph[:end + 1]


def add(spec: NodeSpec) -> None:
    known = _NODES.get(spec.name)
    if known is not None and known.source != spec.source:
        raise PluginError(f"node name {spec.name!r} of {spec.package} ({spec.source}) is "
                          f"already {known.package}'s ({known.source}): give one of them "
                          "another NAME")
    _NODES[spec.name] = spec


def _check_writes(spec: NodeSpec) -> None:
    """One writer a key: a node writes only keys it owns, or those of the active leaf."""
    for key in spec.writes:
        declared = blackboard.KEYS.get(key)
        if declared is not None and not declared.written_by(spec.name):
            raise PluginError(f"{spec.name} of {spec.package} writes {key!r}, which "
                              f"{declared.owner} ({declared.package}) owns: a key has one "
                              "writer")


def _ordered(points) -> list[EntryPoint]:
    """franklin's own first, then by distribution and entry point name."""
    def order(ep: EntryPoint):
        dist = ep.dist.name if ep.dist is not None else ""
        return (ep.value != OWN_MODULE, dist.lower(), ep.name)
    return sorted(points, key=order)


def _load_plugin(ep: EntryPoint) -> None:
    """Imports one entry point's module; on any failure takes back all it registered."""
    nodes_before, keys_before = dict(_NODES), dict(blackboard.KEYS)
    try:
        ep.load()
        for spec in _NODES.values():
            if spec.name not in nodes_before:
                _check_writes(spec)
    except Exception as exc:  # a plugin's bug is its own: set it aside, say why
        _NODES.clear()
        _NODES.update(nodes_before)
        blackboard.KEYS.clear()
        blackboard.KEYS.update(keys_before)
        reason = str(exc) if isinstance(exc, PluginError | blackboard.KeyClash) \
            else f"{type(exc).__name__}: {exc}"
        package = ep.dist.name if ep.dist is not None else ep.value.split(".")[0]
        _BROKEN.append(BrokenPlugin(package, f"{ep.name} = {ep.value}",
                                    " ".join(reason.split())))


def load_plugins() -> None:
    """Registers franklin's nodes and every plugin's, once per process."""
    global _loaded
    if _loaded:
        return
    _loaded = True
    _BROKEN.clear()
    for spec in SPECS:
        add(spec)
    for ep in _ordered(entry_points(group=ENTRY_POINT_GROUP)):
        if ep.value == OWN_MODULE:
            ep.load()  # franklin's own: a failure here is a bug of ours, not a plugin's
            for spec in _NODES.values():
                _check_writes(spec)
        else:
            _load_plugin(ep)


def nodes() -> dict[str, NodeSpec]:
    load_plugins()
    return dict(_NODES)


def lookup(name: str) -> NodeSpec | None:
    load_plugins()
    return _NODES.get(name)


def broken() -> list[BrokenPlugin]:
    """The plugins set aside, each with its reason."""
    load_plugins()
    return list(_BROKEN)


def writers(key: str) -> list[str]:
    """The registered nodes that write `key`."""
    return sorted(name for name, spec in nodes().items() if key in spec.writes)


def closest(name: str) -> list[str]:
    load_plugins()
    return difflib.get_close_matches(name, list(_NODES), n=3, cutoff=0.4)
