"""A picture of the mission's map, in the style of the write-up's figures."""

from __future__ import annotations

import math
from collections.abc import Sequence

import cv2
import numpy as np

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.mapping import Grid, WorldMap
from franklin_bt.viz.arena_drawing import BGR


def draw_map(world_map: WorldMap, grid: Grid, robot: Pose2D,
             garage: GarageEstimate | None = None,
             goal: tuple[float, float] | None = None,
             path: np.ndarray | None = None,
             trail: Sequence[tuple[float, float]] = (), scale: int = 1) -> np.ndarray:
    """The grid (forbidden cells grey, ground the camera has not looked at tinted) with
    obstacles, garage, robot, goal and path; world y points up in the picture."""
    image = np.full((*grid.free.shape, 3), 255, dtype=np.uint8)
    image[~world_map.viewed_cells(grid)] = BGR["unviewed"]
    image[~grid.free] = (215, 215, 215)

    def px(x: float, y: float) -> tuple[int, int]:
        i, j = grid.cell(x, y)
        return j, i

    if garage is not None:
        for name, rect in world_map.garage_shape.parts(garage.pose).items():
            pts = np.array([px(x, y) for x, y in rect.corners()], dtype=np.int32)
            cv2.fillConvexPoly(image, pts, BGR["violet" if name.startswith("pillar")
                                              else "yellow"])
    for lm in world_map.obstacles:
        r = max(2, int(world_map.obstacle_radius / grid.resolution))
        cv2.circle(image, px(lm.x, lm.y), r, BGR.get(lm.colour, (0, 0, 0)), -1)
    if len(trail) > 1:
        cv2.polylines(image, [np.array([px(x, y) for x, y in trail], np.int32)], False,
                      BGR["trajectory"], 1)
    if path is not None and len(path) > 1:
        cv2.polylines(image, [np.array([px(x, y) for x, y in path], np.int32)], False,
                      BGR["path"], 2)
    centre = px(robot.x, robot.y)
    radius = int(world_map.robot_radius / grid.resolution)
    cv2.circle(image, centre, radius, BGR["robot"], 2)
    tip = px(robot.x + world_map.robot_radius * math.cos(robot.yaw),
             robot.y + world_map.robot_radius * math.sin(robot.yaw))
    cv2.line(image, centre, tip, BGR["robot"], 2)
    if goal is not None:
        g = px(*goal)
        cv2.drawMarker(image, g, (0, 0, 200), cv2.MARKER_CROSS, 14, 2)
    image = np.ascontiguousarray(image[::-1])  # row 0 is the smallest y: flip so y is up
    if scale != 1:
        image = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
    return image
