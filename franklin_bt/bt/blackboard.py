"""The mission's blackboard keys: each declared once with its type, writer and meaning.

Behaviours and decorators register the keys they read and write through py_trees'
blackboard clients (`declare`, with the tree file's remapping); `KEYS` is the single list
they come from, so an unknown key is an error at load time. franklin's own keys are
below; a plugin declares its own the same way, with `declare_keys` in the module its
entry point names, and a name already taken is refused. A key has one writer, named in
`owner`; those that say "the active leaf" (`cmd_vel`, `path`, `looks`, `failure_reason`)
are written by whichever leaf the tree is running, so one at a time (the registry and
`tests/test_architecture.py` hold every node to its keys). A reader never changes what
it reads: what a leaf has to tell the owner of a value (a hazard for the map, a look for
the viewed area) goes on a key of its own, which the owner folds in.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import py_trees

SHARED_OWNER = "the active leaf"  # an owner starting so: any leaf the tree is running


class KeyClash(ValueError):
    """A key another package declared already, or a key name that is not a name."""


@dataclass(frozen=True)
class Key:
    type: str
    owner: str  # the behaviour (or the runner) that writes it
    meaning: str
    package: str = "franklin_bt"  # who declared it: the top-level module of its declarer

    def written_by(self, node: str) -> bool:
        """May `node` write this key: its owner, or any leaf for a shared key."""
        return self.owner.startswith(SHARED_OWNER) or node in _owner_names(self.owner)


def _owner_names(owner: str) -> set[str]:
    """The node names an owner text mentions ("Localise", "the active leaf (GoToGoal,
    Park)", "the active leaf; EmergencyStop vetoes it")."""
    return {word.strip("(),;") for word in owner.split()}


KEYS: dict[str, Key] = {
    "pose": Key("Pose2D", "Localise", "filtered pose in the odometry frame (Kalman filter)"),
    "velocity": Key("tuple[float, float]", "Localise",
                    "filtered speed (m/s) and turn rate (rad/s)"),
    "pose_history": Key("PoseHistory", "Localise",
                        "the filtered poses of the last moments, by odometry stamp"),
    "cmd_vel": Key("tuple[float, float]", "the active leaf; EmergencyStop vetoes it",
                   "velocity to send this tick; the runner resets it to (0, 0) before every tick"),
    "cmd_sent": Key("tuple[float, float]", "runner", "the velocity the runner sent last tick"),
    "detections": Key("Detections", "Perceive", "what the newest frame shows"),
    "detections_time": Key("float", "Perceive",
                           "capture time (s) of the frame behind `detections`"),
    "map": Key("WorldMap", "Perceive", "obstacles remembered over the mission, the depth "
               "layer and the area the camera has looked at; changed in place (its and the "
               "layer's `version` count)"),
    "hazards": Key("tuple[tuple[float, float], ...]", "EmergencyStop",
                   "where the emergency stop found something in the way (odometry frame): "
                   "Perceive puts them in the map's depth layer"),
    "looks": Key("tuple[Pose2D, ...]", "the active leaf (GoToGoal, DriveAroundGarage)",
                 "poses at rest after a turn to look: Perceive marks them in the viewed area"),
    "frames": Key("FrameCounts", "Perceive", "new colour frames so far: fresh, repeated, and "
                  "judged frozen (frozen_camera), for result.json; changed in place"),
    "placement": Key("Placement | None", "Perceive",
                     "the pillars and garage points (odometry frame) of the newest frame "
                     "that placed any, with its capture time"),
    "garage": Key("GarageEstimate | None", "Perceive", "fused garage pose, odometry frame"),
    "garage_heading": Key("float | None", "Perceive",
                          "heading (rad, odometry frame) to the garage's yellow, last seen"),
    "goal": Key("tuple[float, float] | None", "SetApproachGoal", "where GoToGoal drives"),
    "path": Key("ndarray | None", "the active leaf (GoToGoal, Park)",
                "the path being followed, world metres"),
    "bumper": Key("BumperState", "runner", "bumper presses from the robot's callback"),
    "button": Key("ButtonState", "runner", "button presses from the robot's callback"),
    "failure_reason": Key("str", "the active leaf", "why the mission failed, for result.json"),
}

# What the runner writes before the first tick, so that any tree may read them.
RUNNER_KEYS = ("cmd_vel", "cmd_sent", "bumper", "button", "failure_reason")


def declare_keys(keys: Mapping[str, Key]) -> None:
    """Adds a package's own keys to `KEYS`: each with its type, its writer (a node of the
    package) and its meaning. The package is the declaring module's top-level name; a key
    another package declared is refused (`KeyClash`), naming both."""
    caller = sys._getframe(1).f_globals.get("__name__", "")
    package = caller.split(".")[0] or "unknown"
    for name, key in keys.items():
        if not name.isidentifier():
            raise KeyClash(f"{package}: blackboard key {name!r} is not a name")
        key = replace(key, package=package)
        known = KEYS.get(name)
        if known is not None and known != key:
            raise KeyClash(f"blackboard key {name!r} of {package} is already declared by "
                           f"{known.package} (owner {known.owner}): name it differently")
        KEYS[name] = key


@dataclass
class BumperState:
    """Counts presses so a press and release between two ticks is not lost."""

    pressed: set[int] = field(default_factory=set)
    presses: int = 0

    def event(self, bumper: int, state: int) -> None:
        if state:
            self.pressed.add(bumper)
            self.presses += 1
        else:
            self.pressed.discard(bumper)


@dataclass
class ButtonState:
    presses: int = 0

    def event(self, button: int, state: int) -> None:
        if state:
            self.presses += 1


def reset() -> py_trees.blackboard.Client:
    """A clean blackboard for a new mission (py_trees keeps one per process)."""
    py_trees.blackboard.Blackboard.clear()
    py_trees.blackboard.Blackboard.disable_activity_stream()
    writer = py_trees.blackboard.Client(name="runner")
    for key in RUNNER_KEYS:
        writer.register_key(key=key, access=py_trees.common.Access.WRITE)
    writer.cmd_vel = (0.0, 0.0)
    writer.cmd_sent = (0.0, 0.0)
    writer.bumper = BumperState()
    writer.button = ButtonState()
    writer.failure_reason = ""
    writer.register_key(key="path", access=py_trees.common.Access.READ)  # for RunOutcome.paths
    return writer


def read_or(bb: py_trees.blackboard.Client, key: str, default: Any = None) -> Any:
    """A key's value, or `default` while nobody has written it yet."""
    try:
        return getattr(bb, key)
    except KeyError:
        return default


def declare(client: py_trees.blackboard.Client, owner: str, reads: tuple[str, ...],
            writes: tuple[str, ...], remap: dict[str, str] | None = None,
            optional: tuple[str, ...] = ()) -> None:
    """Registers a node's keys on its client, under the tree file's remapping. `reads` are
    required (py_trees' `required`: the tree must have a writer of each, which the tree
    loader checks); `optional` are read only where some node writes them."""
    remap = remap or {}
    for key in (*reads, *optional, *writes):
        if key not in KEYS:
            raise KeyError(f"{owner} uses undeclared blackboard key {key!r} (declare it "
                           "with franklin_bt.bt.blackboard.declare_keys)")
    for key in (*reads, *optional):
        client.register_key(key=key, access=py_trees.common.Access.READ,
                            required=key in reads, remap_to=remap.get(key))
    for key in writes:
        client.register_key(key=key, access=py_trees.common.Access.WRITE,
                            remap_to=remap.get(key))


def values() -> dict[str, object]:
    """Every declared key's value now (None where unwritten): what a run leaves behind."""
    storage = py_trees.blackboard.Blackboard.storage
    return {key: storage.get(f"/{key}") for key in KEYS}
