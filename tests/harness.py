"""A scripted robot and blackboard for testing one behaviour at a time.

The robot integrates the commanded velocity exactly (no noise, no limits), the clock
advances one tick per tick, and the test decides what the camera "sees" through a
function of the pose that produces Detections.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import py_trees
from py_trees.common import Access, Status

from franklin_bt.bt import blackboard
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.perception import Blob, Detections, Placed


class ScriptedClock:
    def __init__(self) -> None:
        self.t = 0.0

    def now(self) -> float:
        return self.t

    def sleep(self, seconds: float) -> None:
        raise AssertionError("a behaviour must never sleep")


class ScriptedRobot:
    """Only what behaviours call on the robot directly."""

    def __init__(self) -> None:
        self.sounds: list[int] = []
        self.commands: list[tuple[float, float]] = []

    def play_sound(self, sound_id: int = 0) -> None:
        self.sounds.append(sound_id)

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        self.commands.append((linear, angular))

    def get_rgb_K(self):
        return None


def blob(u: float = 320.0, area: float = 1000.0) -> Blob:
    return Blob(u, 200.0, area, (int(u) - 10, 150, int(u) + 10, 250))


def seen(garage: bool = True, pillars: tuple = (), yellow_u: float | None = 320.0,
         obstacles: tuple = ()) -> Detections:
    """Detections with placed pillars at robot-frame (x, y) and obstacles (colour, x, y)."""
    return Detections(garage_seen=garage, yellow_area=5000.0 if garage else 0.0,
                      yellow_u=yellow_u if garage else None,
                      pillars=[Placed(blob(), x, y, "violet") for x, y in pillars],
                      obstacles=[Placed(blob(), x, y, c) for c, x, y in obstacles])


ORIGIN = Pose2D(0.0, 0.0, 0.0)


class Harness:
    def __init__(self, behaviour: py_trees.behaviour.Behaviour, config,
                 pose: Pose2D = ORIGIN, tick: float = 0.1,
                 view: Callable[[Pose2D], Detections] | None = None,
                 gate: GarageEstimate | None = None) -> None:
        """`gate`: the estimate Perceive would publish once both pillars are in view."""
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
        try:
            world_map = self.writer.map
        except KeyError:
            return
        if world_map is not None:
            world_map.viewed.add_view(self.writer.pose)

    def run(self, max_ticks: int = 600) -> Status:
        for _ in range(max_ticks):
            status = self.tick()
            if status != Status.RUNNING:
                return status
        return Status.RUNNING

    @property
    def command(self) -> tuple[float, float]:
        return self.writer.cmd_vel

    def halt(self) -> None:
        self.behaviour.stop(Status.INVALID)


def pillars_in_view(pose: Pose2D, world_points: list[tuple[float, float]],
                    half_fov: float = math.radians(27.0)) -> list[tuple[float, float]]:
    """Robot-frame positions of the world points the camera would see from `pose`."""
    out = []
    for x, y in world_points:
        lx, ly = pose.inverse_transform(x, y)
        if lx > 0.2 and abs(math.atan2(ly, lx)) < half_fov:
            out.append((lx, ly))
    return out


def node(name: str, params: dict | None = None):
    """A behaviour by its registered name, with its parameter defaults from the config."""
    from franklin_bt.bt.node_spec import parameter_default
    from franklin_bt.bt.registry import lookup
    from franklin_bt.core.config import load_config

    spec = lookup(name)
    config = load_config()
    values = {p.name: (params or {}).get(p.name, parameter_default(p, config))
              for p in spec.params}
    return spec.factory(name, params=values)


def with_map(h: Harness, obstacles=()):
    """A WorldMap on the harness's blackboard holding the given (colour, x, y)."""
    from franklin_bt.skills.mapping import Landmark, WorldMap

    m = WorldMap(h.config)
    m.obstacles = [Landmark(c, x, y) for c, x, y in obstacles]
    h.writer.map = m
    return m


def check(name: str, config, params: dict | None = None, **board) -> Status:
    """One tick of a node with the given blackboard values: for conditions."""
    h = Harness(node(name, params), config)
    for key, value in board.items():
        setattr(h.writer, key, value)
    return h.tick()


__all__ = ["Harness", "check", "node", "np", "pillars_in_view", "seen", "with_map"]
