"""The mission's blackboard keys: each declared once with its type, writer and meaning.

Behaviours and decorators register the keys they read and write through py_trees'
blackboard clients (`declare`, with the tree file's remapping); `KEYS` is the single list
they come from, so an unknown key is an error at load time. A key has one writer, named
in `owner`; those that say "the active leaf" (`cmd_vel`, `path`, `looks`,
`failure_reason`) are written by whichever leaf the tree is running, so one at a time
(`tests/test_architecture.py` holds every node to its keys). A reader never
changes what it reads: what a leaf has to tell the owner of a value (a hazard for the
map, a look for the viewed area) goes on a key of its own, which the owner folds in.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import py_trees


@dataclass(frozen=True)
class Key:
    type: str
    owner: str  # the behaviour (or the runner) that writes it
    meaning: str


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
    for key in ("cmd_vel", "cmd_sent", "bumper", "button", "failure_reason"):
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
            writes: tuple[str, ...], remap: dict[str, str] | None = None) -> None:
    """Registers a node's keys on its client, under the tree file's remapping."""
    remap = remap or {}
    for key in (*reads, *writes):
        if key not in KEYS:
            raise KeyError(f"{owner} uses undeclared blackboard key {key!r}")
    for key in reads:
        client.register_key(key=key, access=py_trees.common.Access.READ,
                            remap_to=remap.get(key))
    for key in writes:
        client.register_key(key=key, access=py_trees.common.Access.WRITE,
                            remap_to=remap.get(key))


def values() -> dict[str, object]:
    """Every declared key's value now (None where unwritten): what a run leaves behind."""
    storage = py_trees.blackboard.Blackboard.storage
    return {key: storage.get(f"/{key}") for key in KEYS}
