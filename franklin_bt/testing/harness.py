"""One behaviour at a time, on a scripted robot and blackboard.

The robot integrates the commanded velocity exactly (no noise, no limits), the clock
advances one tick per tick, and the test decides what the camera "sees" through a
function of the pose that produces Detections. Nodes are built by name through the same
parameter checks as a tree file's (`node`), so a test cannot give a leaf a value that a
tree could not.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import py_trees
from py_trees.common import Access, Status

from franklin_bt.bt import blackboard
from franklin_bt.bt.registry import load_plugins
from franklin_bt.bt.tree_file import TreeLoader
from franklin_bt.core.config import Config, load_config
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.perception import Detections
from franklin_bt.testing.doubles import ScriptedClock, ScriptedRobot

ORIGIN = Pose2D(0.0, 0.0, 0.0)


def node(name: str, params: dict[str, Any] | None = None, config: Config | None = None):
    """A node by its registered name, its parameters checked and defaulted as in a tree
    file (an `InputError` names a bad one)."""
    loader = TreeLoader(config or load_config())
    return loader.build_node(name, dict(params or {}), f"<node {name}>")


class Harness:
    """Ticks one node (a leaf, or a small tree) as the runner would: `cmd_vel` reset before
    each tick, the pose moved by what it commanded, the clock one tick on.

    `writer` may write every declared key, franklin's and the plugins'; `view(pose)` is
    what the camera shows from a pose; `gate`: the estimate Perceive would publish once
    both pillars are in view."""

    def __init__(self, behaviour: py_trees.behaviour.Behaviour, config: Config,
                 pose: Pose2D = ORIGIN, tick: float = 0.1,
                 view: Callable[[Pose2D], Detections] | None = None,
                 gate: GarageEstimate | None = None) -> None:
        load_plugins()
        self.board = blackboard.reset()
        self.writer = py_trees.blackboard.Client(name="test")
        for key in blackboard.KEYS:
            self.writer.register_key(key=key, access=Access.WRITE)
        self.robot = ScriptedRobot()
        self.clock = ScriptedClock()
        self.config = config
        self.dt = tick
        self.view = view
        self.gate = gate
        self.writer.pose = pose
        self.writer.velocity = (0.0, 0.0)
        self.writer.detections = view(pose) if view else Detections()
        self.writer.detections_time = 0.0
        self.behaviour = behaviour
        self.tree = py_trees.trees.BehaviourTree(behaviour)
        self.tree.setup(robot=self.robot, clock=self.clock, config=config)
        self.statuses: list[Status] = []

    @property
    def pose(self) -> Pose2D:
        return self.writer.pose

    def tick(self, count: int = 1) -> Status:
        for _ in range(count):
            self.writer.cmd_vel = (0.0, 0.0)
            self.tree.tick()
            self._hand_reports_to_the_map()
            linear, angular = self.writer.cmd_vel
            self.writer.velocity = (linear, angular)
            p = self.writer.pose
            mid = p.yaw + angular * self.dt / 2
            self.writer.pose = Pose2D(p.x + linear * self.dt * math.cos(mid),
                                      p.y + linear * self.dt * math.sin(mid),
                                      wrap_angle(p.yaw + angular * self.dt))
            self.clock.t += self.dt
            self._look_with_the_camera()
            if self.view is not None:
                self.writer.detections = self.view(self.writer.pose)
                self.writer.detections_time = self.clock.t
                if self.gate is not None and len(self.writer.detections.pillars) >= 2:
                    self.writer.garage = self.gate
            self.statuses.append(self.behaviour.status)
        return self.behaviour.status

    def _hand_reports_to_the_map(self) -> None:
        """As Perceive does: hazards and looks other leaves reported go into the map."""
        storage = py_trees.blackboard.Blackboard.storage
        world_map = storage.get("/map")
        if world_map is not None:
            world_map.take_reports(storage.get("/hazards") or (), storage.get("/looks") or ())

    def _look_with_the_camera(self) -> None:
        """As Perceive does with each frame: the map's viewed area grows by the view."""
        world_map = py_trees.blackboard.Blackboard.storage.get("/map")
        if world_map is not None:
            world_map.viewed.add_view(self.writer.pose)

    def run(self, max_ticks: int = 600) -> Status:
        """Ticks until the node ends, at most `max_ticks` times."""
        for _ in range(max_ticks):
            status = self.tick()
            if status != Status.RUNNING:
                return status
        return Status.RUNNING

    @property
    def command(self) -> tuple[float, float]:
        return self.writer.cmd_vel

    def read(self, key: str, default: Any = None) -> Any:
        """A key's value now (`default` while unwritten)."""
        return py_trees.blackboard.Blackboard.storage.get(f"/{key}", default)

    def halt(self) -> None:
        self.behaviour.stop(Status.INVALID)


def check(name: str, config: Config, params: dict[str, Any] | None = None,
          **board: Any) -> Status:
    """One tick of a node with the given blackboard values: for conditions."""
    h = Harness(node(name, params, config), config)
    for key, value in board.items():
        setattr(h.writer, key, value)
    return h.tick()
