"""Where to drive next, by the task's rules (task.md, "Goal").

Two pillars: the staging point on the garage axis in front of the entrance. One pillar:
short of it on the line from the robot. None: short of the nearest garage point. A goal
in a forbidden cell moves to the nearest free one.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.config import Config
from franklin_bt.garage_model import GarageShape
from franklin_bt.geometry import Pose2D
from franklin_bt.mapping import Grid


def staging_point(garage: Pose2D, shape: GarageShape, config: Config) -> tuple[float, float]:
    return garage.transform(shape.outer_depth / 2 + config.goals.staging_distance, 0.0)


def short_of(robot: Pose2D, target: tuple[float, float], distance: float) -> tuple[float, float]:
    dx, dy = target[0] - robot.x, target[1] - robot.y
    d = math.hypot(dx, dy)
    if d <= distance:
        return robot.x, robot.y
    k = (d - distance) / d
    return robot.x + k * dx, robot.y + k * dy


def approach_goal(robot: Pose2D, config: Config, shape: GarageShape,
                  gate: Pose2D | None = None, pillars: list[tuple[float, float]] = (),
                  garage_points: np.ndarray | None = None) -> tuple[float, float] | None:
    """`gate`: the garage pose once the pillars have shown where the entrance is."""
    g = config.goals
    if gate is not None:
        return staging_point(gate, shape, config)
    if len(pillars) == 1:
        return short_of(robot, pillars[0], g.short_of_pillar)
    if garage_points is not None and len(garage_points):
        d = np.hypot(garage_points[:, 0] - robot.x, garage_points[:, 1] - robot.y)
        nearest = garage_points[int(np.argmin(d))]
        return short_of(robot, (float(nearest[0]), float(nearest[1])), g.short_of_garage)
    return None


def free_goal(goal: tuple[float, float], grid: Grid, config: Config) -> tuple[float, float] | None:
    """The goal, or the nearest free cell to it; None if nothing is free nearby."""
    return grid.nearest_free(goal[0], goal[1], config.mapping.goal_search)


def parking_approach(garage: Pose2D, shape: GarageShape, config: Config) -> np.ndarray:
    """Points from the staging point along the axis to the interior centre (write-up)."""
    start = np.array(staging_point(garage, shape, config))
    end = np.array(shape.interior_centre(garage))
    n = int(config.goals.approach_points) + 2
    return np.linspace(start, end, n)
