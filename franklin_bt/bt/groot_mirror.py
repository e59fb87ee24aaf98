"""The running py_trees tree mirrored onto a BehaviorTree.CPP tree of the same shape, so
that BT.CPP's own Groot2Publisher (`franklin run --groot`) and FileLogger2 (`--btlog`)
show it to Groot2 (the `groot` extra: behaviortreepy, the BT.CPP v4 bindings).

One BT.CPP node per py_trees node, in the same order. After each tick of the mission's
tree the mirror is ticked once: its leaves and franklin's decorators return what their
twins returned in that tick (SKIPPED for a twin that was not ticked), and its controls
are BT.CPP's own of the same behaviour (tree_xml's names), so they come to the same
statuses. The bindings register actions, conditions and decorators only: a control of
franklin's own (Recovery) is mirrored by the BT.CPP control nearest to it (Fallback: the
task, then its recovery), and no node shows its parameters, which the bindings' nodes
cannot declare as ports. Where BT.CPP's node differs from franklin's, the mirror can show
another status for the tick in which they differ: the tick a recovery succeeds (Fallback
reports SUCCESS, Recovery RUNNING), and the tick a Timeout expires on the mission clock
(BT.CPP's counts wall time).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import ParallelPolicy, Status

from franklin_bt.bt.btcpp_nodes import BTCPP_IDS, BUILTINS, builtin_for
from franklin_bt.bt.registry import lookup
from franklin_bt.bt.tree_nodes import ClockTimeout, RecoveryNode
from franklin_bt.core.errors import InputError

# Decorators whose BT.CPP node only maps statuses, as franklin's does: BT.CPP's own stands
# for them in the mirror (the others, which keep state, report their twins' statuses).
_STATUS_MAPS = {b.kind: b.btcpp for b in BUILTINS if not b.fixed and not b.ports}


def require_bindings():
    """behaviortreepy, or a one-line error saying how to install it."""
    try:
        import behaviortreepy
    except ImportError:
        raise InputError("--groot/--btlog", "", "needs BehaviorTree.CPP's bindings: pip "
                         "install 'franklin_bt[groot]'") from None
    return behaviortreepy


def preorder(root: py_trees.behaviour.Behaviour) -> list[py_trees.behaviour.Behaviour]:
    """Every node, parent before children: BT.CPP's order of node uids."""
    out = [root]
    for child in root.children:
        out.extend(preorder(child))
    return out


def mirror_element(node: py_trees.behaviour.Behaviour) -> tuple[str, dict[str, str]]:
    """The BT.CPP node standing for `node`: its ID and ports."""
    if isinstance(node, py_trees.composites.Sequence | py_trees.composites.Selector):
        return builtin_for(_own_id(node), {"memory": node.memory}).btcpp, {}
    if isinstance(node, py_trees.composites.Parallel):
        one = isinstance(node.policy, ParallelPolicy.SuccessOnOne)
        return "Parallel", {"success_count": "1" if one else "-1", "failure_count": "1"}
    if isinstance(node, RecoveryNode):
        return "Fallback", {}
    if isinstance(node, ClockTimeout):
        return "Timeout", {"msec": str(round(node.duration * 1000.0))}
    return _STATUS_MAPS.get(_own_id(node), _own_id(node)), {}


def _own_id(node: py_trees.behaviour.Behaviour) -> str:
    return getattr(node, "tree_type", type(node).__name__)


def mirror_xml(root: py_trees.behaviour.Behaviour, tree_id: str) -> str:
    def element(node) -> ET.Element:
        tag, ports = mirror_element(node)
        out = ET.Element(tag, {"name": node.name, **ports})
        for child in node.children:
            out.append(element(child))
        return out

    doc = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": tree_id})
    ET.SubElement(doc, "BehaviorTree", {"ID": tree_id}).append(element(root))
    return ET.tostring(doc, "unicode")


class _Visited(py_trees.visitors.VisitorBase):
    """What each node returned in the tick (the last status it yielded)."""

    def __init__(self) -> None:
        super().__init__(full=False)
        self.statuses: dict[Any, Status] = {}

    def initialise(self) -> None:
        self.statuses = {}

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        self.statuses[behaviour.id] = behaviour.status


class GrootMirror:
    """A BT.CPP twin of a py_trees tree, published to Groot2 and/or logged to a .btlog."""

    def __init__(self, root: py_trees.behaviour.Behaviour, tree_id: str, *,
                 port: int | None = None, btlog: Path | None = None) -> None:
        bt = require_bindings()
        self._bt = bt
        self.nodes = preorder(root)
        self.visitor = _Visited()
        self._codes = {Status.SUCCESS: bt.NodeStatus.SUCCESS,
                       Status.FAILURE: bt.NodeStatus.FAILURE,
                       Status.RUNNING: bt.NodeStatus.RUNNING}
        factory = bt.BehaviorTreeFactory()
        registered: set[str] = set()
        for node in self.nodes:
            tag, _ = mirror_element(node)
            if isinstance(node, py_trees.composites.Composite) or tag in BTCPP_IDS or \
                    tag in registered:
                continue
            registered.add(tag)
            spec = lookup(tag)
            kind = spec.kind if spec is not None else "behaviour"
            if kind == "condition":
                factory.register_simple_condition(tag, self._status)
            elif kind == "decorator":
                factory.register_simple_decorator(tag, lambda _child, n: self._status(n))
            else:
                factory.register_simple_stateful_action(tag, self._status, self._status,
                                                        lambda _n: None)
        self.xml = mirror_xml(root, tree_id)
        self._factory = factory  # its callbacks stay alive as long as the tree
        self.tree = factory.create_tree_from_text(self.xml)
        self._first_uid = self.tree.root_node().uid()
        try:
            self.publisher = bt.Groot2Publisher(self.tree, port) if port is not None else None
        except RuntimeError as exc:
            raise InputError(f"--groot {port}", "", "BT.CPP cannot publish there: "
                             f"{str(exc).splitlines()[0]}") from None
        try:
            self.logger = bt.FileLogger(self.tree, str(btlog)) if btlog is not None else None
        except RuntimeError as exc:
            raise InputError(str(btlog), "--btlog", str(exc).splitlines()[0]) from None

    def _status(self, node) -> Any:
        twin = self.nodes[node.uid() - self._first_uid]
        if twin.name != node.name():
            raise RuntimeError(f"mirror out of step: BT.CPP node {node.name()!r} is twin of "
                               f"{twin.name!r}")
        return self._codes.get(self.visitor.statuses.get(twin.id), self._bt.NodeStatus.SKIPPED)

    def after_tick(self) -> None:
        self.tree.tick_exactly_once()

    def close(self) -> None:
        if self.logger is not None:
            self.logger.flush()
        self.tree.halt_tree()
        self.logger = self.publisher = None



def open_mirror(tree, port: int | None, btlog: Path | None) -> GrootMirror | None:
    """The mirror a run asked for (None for neither --groot nor --btlog), made before the
    robot moves, so that a port in use is refused with nothing run."""
    if port is None and btlog is None:
        return None
    return GrootMirror(tree.root, tree.name, port=port, btlog=btlog)
