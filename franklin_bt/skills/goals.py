"""Where to drive next, by the task's rules (task.md, "Goal").

Two pillars: the staging point on the garage axis in front of the entrance, as far out as
the map lets the robot reach it and drive in from it along the axis (an obstacle may
stand 0.5 m in front of the entrance). One pillar: short of it on the line from the robot.
None: short of the nearest garage point. A goal in a forbidden cell moves to the nearest
free one.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.mapping import Grid, WorldMap
from franklin_bt.skills.planning import densify


def staging_point(garage: Pose2D, shape: GarageShape, config: Config,
                  distance: float | None = None) -> tuple[float, float]:
    """The point on the garage axis `distance` in front of the entrance (by default
    `goals.staging_distance`, from where both pillars are in view)."""
    if distance is None:
        distance = config.goals.staging_distance
    return garage.transform(shape.outer_depth / 2 + distance, 0.0)


def way_in(garage: Pose2D, shape: GarageShape, config: Config, grid: Grid,
           world_map: WorldMap, robot: tuple[float, float]) -> tuple[float, float] | None:
    """The staging point for the gate at `garage`: the farthest point on the axis, from
    `goals.staging_distance` in to `goals.nearest_staging`, that the robot can reach on
    `grid` and from which the axis into the garage passes no mapped obstacle's keep-out
    disc, nor a cell of the depth layer (a chair's legs before the gate). An obstacle
    standing 0.5 m in front of the entrance leaves such a point between it and the gate,
    reached from the side. None: the map shows no way into the garage."""
    g, res = config.goals, config.mapping.resolution
    reached = grid.reachable_from(robot[0], robot[1], config.mapping.goal_search)
    inside = np.array(shape.interior_centre(garage))
    for distance in np.arange(g.staging_distance, g.nearest_staging - res / 2, -res):
        point = staging_point(garage, shape, config, float(distance))
        i, j = grid.cell(*point)
        if not (0 <= i < reached.shape[0] and 0 <= j < reached.shape[1] and reached[i, j]):
            continue
        axis = densify(np.array([point, inside]), res)
        if world_map.obstacle_on(axis, config.mapping.obstacle_margin) is None and \
                not world_map.path_blocked(axis, garage):
            return point
    return None


def short_of(robot: Pose2D, target: tuple[float, float], distance: float) -> tuple[float, float]:
    dx, dy = target[0] - robot.x, target[1] - robot.y
    d = math.hypot(dx, dy)
    if d <= distance:
        return robot.x, robot.y
    k = (d - distance) / d
    return robot.x + k * dx, robot.y + k * dy


def approach_goal(robot: Pose2D, config: Config, pillars: list[tuple[float, float]] = (),
                  garage_points: np.ndarray | None = None) -> tuple[float, float] | None:
    """Before the gate is known: short of the one pillar seen, else of the nearest garage
    point (once it is known, `way_in` gives the staging point)."""
    g = config.goals
    if len(pillars) == 1:
        return short_of(robot, pillars[0], g.short_of_pillar)
    if garage_points is not None and len(garage_points):
        d = np.hypot(garage_points[:, 0] - robot.x, garage_points[:, 1] - robot.y)
        nearest = garage_points[int(np.argmin(d))]
        return short_of(robot, (float(nearest[0]), float(nearest[1])), g.short_of_garage)
    return None


def free_goal(goal: tuple[float, float], grid: Grid, config: Config,
              among: np.ndarray | None = None) -> tuple[float, float] | None:
    """The goal, or the nearest free cell to it (of `among`, where given); None if
    nothing is free nearby."""
    return grid.nearest_free(goal[0], goal[1], config.mapping.goal_search, among)


def parking_approach(garage: Pose2D, shape: GarageShape, config: Config) -> np.ndarray:
    """Points from the staging point along the axis to the interior centre (write-up)."""
    start = np.array(staging_point(garage, shape, config))
    end = np.array(shape.interior_centre(garage))
    n = int(config.goals.approach_points) + 2
    return np.linspace(start, end, n)


def park_path(robot: Pose2D, garage: Pose2D, shape: GarageShape, config: Config) -> np.ndarray:
    """The way Park drives: from the robot it joins the axis at its first point ahead,
    then follows it into the garage (a point behind would turn the robot back toward
    what stands off the gate); points every map cell."""
    axis = parking_approach(garage, shape, config)
    along = (axis - axis[0]) @ (axis[-1] - axis[0])
    robot_along = (np.array([robot.x, robot.y]) - axis[0]) @ (axis[-1] - axis[0])
    start = min(int(np.searchsorted(along, robot_along)), len(axis) - 1)
    return densify(np.vstack(([robot.x, robot.y], axis[start:])), config.mapping.resolution)
