"""One fault of a given kind added to a generated world, for the benchmark's fault suite.

Timed faults start at a time drawn from `bench.fault_window`. An appearing obstacle is
put in the robot's way: on the straight line from its start to the staging point in
front of the entrance, appearing when the robot comes near with the place in the camera's
view (in its way, not dropped into its blind spot, where a forward camera cannot see it);
only where the world stays solvable (a fault should test the robot, not make the task
impossible).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from franklin_bt.core.config import Config, world_defaults
from franklin_bt.core.yamlfile import load_yaml_text
from franklin_bt.robot.sim.faults import KINDS, Fault, parse_faults
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import Obstacle, World
from franklin_bt.robot.sim.world_reader import COLOURS, Reader
from franklin_bt.skills.goals import staging_point


def with_fault(world: World, kind: str, rng: np.random.Generator, config: Config) -> World:
    if kind not in KINDS:
        raise ValueError(f"unknown fault kind {kind!r}")
    if kind == "obstacle":
        fault = _obstacle_in_the_way(world, rng, config)
        if fault is None:  # nowhere on the way keeps it solvable: fall back to a timed one
            fault = _defaults_for(kind, {"at": _time(rng, config)})
    else:
        fault = _defaults_for(kind, {"at": _time(rng, config)})
    return replace(world, faults=(*world.faults, fault))


def _time(rng: np.random.Generator, config: Config) -> float:
    lo, hi = config.bench.fault_window
    return round(float(rng.uniform(lo, hi)), 2)


def _defaults_for(kind: str, fields: dict) -> Fault:
    """A fault as a world file would give it, settings at the format's defaults."""
    doc = load_yaml_text("[]", "<fault suite>")
    return parse_faults(Reader(doc), [{"kind": kind, **fields}], world_defaults().faults)[0]


def _obstacle_in_the_way(world: World, rng: np.random.Generator, config: Config) -> Fault | None:
    b = config.bench
    sx, sy = staging_point(world.garage_pose, world.garage, config)
    rx, ry = world.robot_pose.x, world.robot_pose.y
    defaults = world_defaults().obstacle
    colour = COLOURS[int(rng.integers(len(COLOURS)))]
    lo, hi = b.fault_obstacle_fraction
    for _ in range(20):
        f = float(rng.uniform(lo, hi))
        side = float(rng.uniform(-0.1, 0.1))  # m off the line, either side
        length = math.hypot(sx - rx, sy - ry)
        if length < 0.8:
            return None
        ux, uy = (sx - rx) / length, (sy - ry) / length
        x, y = rx + f * (sx - rx) - side * uy, ry + f * (sy - ry) + side * ux
        obstacle = Obstacle(x, y, colour, defaults.radius, defaults.height)
        if not _clear(world, obstacle, config):
            continue
        if is_solvable(replace(world, obstacles=(*world.obstacles, obstacle)), config):
            return _defaults_for("obstacle", {
                "near": [round(x, 4), round(y, 4), b.fault_obstacle_trigger],
                "position": [round(x, 4), round(y, 4)], "colour": colour, "in_view": True})
    return None


def _clear(world: World, obstacle: Obstacle, config: Config) -> bool:
    """Not on the robot's start, the garage or another obstacle."""
    r = config.robot.radius
    p = world.robot_pose
    if math.hypot(obstacle.x - p.x, obstacle.y - p.y) < obstacle.radius + r + 0.3:
        return False
    if world.garage.footprint(world.garage_pose).distance(obstacle.x, obstacle.y) < 0.3:
        return False
    return all(math.hypot(obstacle.x - o.x, obstacle.y - o.y) > obstacle.radius + o.radius + 0.05
               for o in world.obstacles)
