"""Which franklin nodes BehaviorTree.CPP v4 has under a name of its own, and how their
parameters become its ports.

A BT.CPP control or decorator stands for a franklin node only where the two behave the
same: BT.CPP's `Sequence` resumes at its running child and starts over after a failure,
as py_trees' Sequence with memory does, while `ReactiveSequence` re-checks every child on
each tick, as memory: false does. Nodes with no such twin keep their franklin names
(Recovery, BumperGuard, every leaf), and so do their parameters, as ports.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Port:
    """One BT.CPP port carrying one franklin parameter, in BT.CPP's unit."""

    name: str
    param: str
    to_port: Callable[[Any], str] = str
    from_port: Callable[[str], Any] = str
    type: str = "std::string"
    doc: str = ""
    converts: bool = False  # to another unit: the port takes a value, not a {reference}


@dataclass(frozen=True)
class Builtin:
    """A BT.CPP node that is a franklin node with some parameters fixed."""

    btcpp: str
    kind: str  # franklin node type
    fixed: dict[str, Any] = field(default_factory=dict)  # franklin parameters it has fixed
    ports: tuple[Port, ...] = ()
    fixed_ports: dict[str, str] = field(default_factory=dict)  # BT.CPP ports at those values


def _count(text: str) -> int:
    return int(text)


def _milliseconds(seconds: float) -> str:
    msec = float(seconds) * 1000.0
    if abs(msec - round(msec)) > 1e-6:
        raise ValueError(f"{seconds!r} s is not a whole number of milliseconds")
    return str(round(msec))


def _seconds(msec: str) -> float:
    return int(msec) / 1000.0


_COUNT = {"to_port": str, "from_port": _count, "type": "int"}

BUILTINS = (
    Builtin("Sequence", "Sequence", {"memory": True}),
    Builtin("ReactiveSequence", "Sequence", {"memory": False}),
    Builtin("Fallback", "Selector", {"memory": True}),
    Builtin("ReactiveFallback", "Selector", {"memory": False}),
    # success_count -1: every child must succeed; a failure fails the parallel at once.
    Builtin("Parallel", "Parallel", {"policy": "success_on_all", "synchronise": True},
            fixed_ports={"success_count": "-1", "failure_count": "1"}),
    Builtin("Parallel", "Parallel", {"policy": "success_on_one"},
            fixed_ports={"success_count": "1", "failure_count": "1"}),
    Builtin("RetryUntilSuccessful", "Retry", {},
            (Port("num_attempts", "num_failures", **_COUNT, doc="attempts before failing"),)),
    Builtin("Timeout", "Timeout", {},
            (Port("msec", "duration", _milliseconds, _seconds, "unsigned int",
                  "mission time the child may run, in ms", converts=True),)),
    Builtin("Repeat", "Repeat", {},
            (Port("num_cycles", "num_success", **_COUNT, doc="successes needed (-1: forever)"),)),
    Builtin("Inverter", "Inverter"),
    Builtin("ForceSuccess", "FailureIsSuccess"),
    Builtin("ForceFailure", "SuccessIsFailure"),
    Builtin("KeepRunningUntilFailure", "SuccessIsRunning"),
    Builtin("RunOnce", "OneShot", {"policy": "on_completion"},
            fixed_ports={"then_skip": "false"}),
)

BTCPP_IDS = frozenset(b.btcpp for b in BUILTINS)
# Franklin's own names for nodes that BT.CPP always names otherwise: an XML file uses
# BT.CPP's. (OneShot is not among them: with policy on_successful_completion it is ours.)
RENAMED = frozenset({"Selector", "Retry", "FailureIsSuccess", "SuccessIsFailure",
                     "SuccessIsRunning"})

# BT.CPP's port types for franklin parameter types.
PORT_TYPES = {float: "double", int: "int", bool: "bool", str: "std::string"}


def builtin_for(kind: str, params: dict[str, Any]) -> Builtin | None:
    """The BT.CPP node that is this franklin node with these (resolved) parameters."""
    for builtin in BUILTINS:
        if builtin.kind == kind and all(params.get(k) == v for k, v in builtin.fixed.items()):
            return builtin
    return None


def builtin_named(btcpp: str, attributes: dict[str, str]) -> Builtin | None:
    """The BT.CPP node of this name, its fixed ports told apart by their values."""
    candidates = [b for b in BUILTINS if b.btcpp == btcpp]
    for builtin in candidates:
        if all(attributes.get(k, v) == v for k, v in builtin.fixed_ports.items()):
            return builtin
    return candidates[0] if candidates else None
