"""The mission's blackboard keys: each declared once with its type, writer and meaning.

Behaviours register the keys they read and write through py_trees' blackboard clients;
`KEYS` is the single list they come from, so an unknown key is an error at load time.
"""

from __future__ import annotations

from dataclasses import dataclass, field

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
    "cmd_vel": Key("tuple[float, float]", "any moving behaviour",
                   "velocity to send this tick; the runner resets it to (0, 0) before every tick"),
    "cmd_sent": Key("tuple[float, float]", "runner", "the velocity the runner sent last tick"),
    "detections": Key("Detections", "Perceive", "what the newest frame shows"),
    "detections_time": Key("float", "Perceive",
                           "capture time (s) of the frame behind `detections`"),
    "map": Key("WorldMap", "Perceive", "obstacles remembered over the mission"),
    "garage": Key("GarageEstimate | None", "Perceive", "fused garage pose, odometry frame"),
    "garage_heading": Key("float | None", "Perceive",
                          "heading (rad, odometry frame) to the garage's yellow, last seen"),
    "goal": Key("tuple[float, float] | None", "SetApproachGoal", "where GoToGoal drives"),
    "path": Key("ndarray | None", "GoToGoal, Park", "the path being followed, world metres"),
    "bumper": Key("BumperState", "runner", "bumper presses from the robot's callback"),
    "button": Key("ButtonState", "runner", "button presses from the robot's callback"),
    "mission_status": Key("str", "runner", "running, parked, failed"),
    "failure_reason": Key("str", "any behaviour", "why the mission failed, for result.json"),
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
    for key in ("cmd_vel", "cmd_sent", "bumper", "button", "mission_status", "failure_reason"):
        writer.register_key(key=key, access=py_trees.common.Access.WRITE)
    writer.cmd_vel = (0.0, 0.0)
    writer.cmd_sent = (0.0, 0.0)
    writer.bumper = BumperState()
    writer.button = ButtonState()
    writer.mission_status = "running"
    writer.failure_reason = ""
    return writer
