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
    """The grid (forbidden cells grey, ground the camera has not looked at tinted,
    the obstacle layer's cells dark) with obstacles, garage, robot, goal and path; world y
    points up in the picture."""
    image = np.full((*grid.free.shape, 3), 255, dtype=np.uint8)
    image[~world_map.viewed_cells(grid)] = BGR["unviewed"]
    image[~grid.free] = (215, 215, 215)
    cells = world_map.layer_points(garage.pose if garage is not None else None)
    if len(cells):
        image[cell_squares(cells, world_map.layer.res, (grid.x0, grid.y0), grid.resolution,
                           grid.free.shape)] = BGR["layer"]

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


def cell_squares(centres: np.ndarray, cell: float, origin: tuple[float, float],
                  resolution: float, shape: tuple[int, int]) -> np.ndarray:
    """A mask of the picture's pixels inside squares `cell` wide about `centres`."""
    mask = np.zeros(shape, dtype=bool)
    half = max(0, int(round(cell / resolution / 2 - 0.5)))
    j = np.round((centres[:, 0] - origin[0]) / resolution).astype(np.int64)
    i = np.round((centres[:, 1] - origin[1]) / resolution).astype(np.int64)
    for di in range(-half, half + 1):
        for dj in range(-half, half + 1):
            ii, jj = i + di, j + dj
            ok = (ii >= 0) & (ii < shape[0]) & (jj >= 0) & (jj < shape[1])
            mask[ii[ok], jj[ok]] = True
    return mask
