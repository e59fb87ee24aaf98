"""Where the camera has looked: the map places obstacles only there.

The D435 sees 55 deg ahead, so the ground beside the robot is unknown until it turns
toward it. An obstacle there is not in the map, the planner routes through it, and the
emergency stop, watching ahead, cannot see it either. The navigator asks `first_unviewed`
before it drives and turns to look where the answer is not None.

A boolean grid in the odometry frame, centred on where the mission started. A view marks
the wedge the camera covers between `view_near` and `view_far`, except the shadow behind
each obstacle it placed, and the robot's own disc (whatever stands there touches it),
grown by the tracking margin and half a cell.
A look, a view taken at rest after turning on purpose, marks its whole wedge but the
shadows of the obstacles that view placed: what the camera cannot place from there because
it is too near for depth it never will, and so every look makes progress; what stands in a
shadow (another cylinder hidden behind the one in front) is seen once the robot has moved,
and until it has, no second look is asked for at it. Outside the grid everything counts as
viewed: the grid is larger than any arena.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, half_view_angle, wrap_angles


class ViewedArea:
    def __init__(self, config: Config) -> None:
        m = config.mapping
        self.res = float(m.view_resolution)
        n = int(math.ceil(m.view_extent / self.res))
        self.half = n * self.res / 2.0
        self.viewed = np.zeros((n, n), dtype=bool)
        self.near, self.far = float(m.view_near), float(m.view_far)
        c = config.camera
        self.half_fov = half_view_angle(c) - math.radians(m.view_fov_margin)
        self.mount_x = float(c.mount_x)
        self.obstacle_radius = float(config.perception.obstacle_radius)
        # Where an obstacle's centre would touch the robot, plus the robot's tracking error.
        self.reach = config.robot.radius + self.obstacle_radius + m.view_tracking_margin
        # The cells that touch that disc go with the robot: a cell is 5 cm, the margin 2.
        self.own = self.reach + self.res / math.sqrt(2.0)
        self.lookahead = float(m.view_lookahead)
        self.views = 0  # frames marked so far: a look is done once one arrives after it
        self._last_placed: list[tuple[float, float]] = []  # by the newest view
        self._looked_from: tuple[float, float] | None = None  # where the last look was
        self._shadowed = np.zeros_like(self.viewed)  # what it left in shadow

    def add_view(self, pose: Pose2D, obstacles: Iterable[tuple[float, float]] = ()) -> None:
        """A frame taken at `pose`; `obstacles` are the centres it placed (odometry frame)."""
        self.views += 1
        self._last_placed = list(obstacles)
        self._mark_disc(pose.x, pose.y)
        self._mark_wedge(pose, self.near, self._last_placed)

    def add_look(self, pose: Pose2D) -> None:
        """The camera has looked from `pose` at rest: its whole wedge counts as viewed, but
        for the shadows of what the last view placed; those are not worth another look
        from here."""
        rows, cols, whole = self._wedge(pose, 0.0, ())
        self._mark_wedge(pose, 0.0, self._last_placed)
        self._shadowed = np.zeros_like(self.viewed)
        self._shadowed[rows, cols] = whole & ~self.viewed[rows, cols]
        self._looked_from = (pose.x, pose.y)

    def is_viewed(self, x: float, y: float) -> bool:
        return bool(self.viewed_at(np.array([x]), np.array([y]))[0])

    def viewed_at(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Whether each point is viewed; outside the grid, every point is."""
        n = self.viewed.shape[0]
        i, j = self._cell(np.asarray(x), np.asarray(y))
        inside = (i >= 0) & (i < n) & (j >= 0) & (j < n)
        out = np.ones(i.shape, dtype=bool)
        out[inside] = self.viewed[i[inside], j[inside]]
        return out

    def first_unviewed(self, path: np.ndarray, pose: Pose2D) -> tuple[float, float] | None:
        """Where to look before driving on, or None if all is viewed: of the unviewed
        ground the robot would sweep first along `path` (within `view_lookahead`), the
        cell the robot turns least to face."""
        path = np.asarray(path, dtype=float)
        if len(path) == 0:
            return None
        start = int(np.argmin(np.hypot(path[:, 0] - pose.x, path[:, 1] - pose.y)))
        ahead = path[start:]
        along = np.cumsum(np.r_[0.0, np.hypot(*np.diff(ahead, axis=0).T)])
        points = ahead[along <= self.lookahead]
        # One window over all the points; per point, the cells it would newly sweep.
        lo, hi = points.min(axis=0), points.max(axis=0)
        centre, half = (lo + hi) / 2.0, float(np.max(hi - lo)) / 2.0 + self.reach
        rows, cols, xs, ys = self._window(float(centre[0]), float(centre[1]), half)
        unviewed = ~self.viewed[rows, cols] & (np.hypot(xs - pose.x, ys - pose.y) > self.own)
        if self._looked_from is not None and \
                math.dist(self._looked_from, (pose.x, pose.y)) < self.res:
            unviewed &= ~self._shadowed[rows, cols]  # looked at from here already
        if not unviewed.any():
            return None
        swept = (np.hypot(xs[None] - points[:, 0, None, None], ys[None] - points[:, 1, None, None])
                 <= self.reach) & unviewed[None]
        hits = np.flatnonzero(swept.any(axis=(1, 2)))
        if len(hits) == 0:
            return None
        i, j = np.nonzero(swept[hits[0]])
        cx, cy = xs[i, 0], ys[0, j]
        turn = np.abs(wrap_angles(np.arctan2(cy - pose.y, cx - pose.x) - pose.yaw))
        k = int(np.argmin(turn))
        return float(cx[k]), float(cy[k])

    def _cell(self, x: float | np.ndarray, y: float | np.ndarray) -> tuple[Any, Any]:
        """The grid indices of a point, or of arrays of points."""
        return np.floor((x + self.half) / self.res).astype(int), \
            np.floor((y + self.half) / self.res).astype(int)

    def _window(self, x: float, y: float, radius: float
                ) -> tuple[slice, slice, np.ndarray, np.ndarray]:
        """The grid's rows and columns within `radius` of a point, and their cell centres
        (a column and a row vector, to broadcast)."""
        n = self.viewed.shape[0]
        i0, j0 = self._cell(x - radius, y - radius)
        i1, j1 = self._cell(x + radius, y + radius)
        i0, j0, i1, j1 = max(i0, 0), max(j0, 0), min(i1 + 1, n), min(j1 + 1, n)
        xs = (np.arange(i0, i1) + 0.5) * self.res - self.half
        ys = (np.arange(j0, j1) + 0.5) * self.res - self.half
        return slice(i0, i1), slice(j0, j1), xs[:, None], ys[None, :]

    def _mark_disc(self, x: float, y: float) -> None:
        rows, cols, xs, ys = self._window(x, y, self.own)
        self.viewed[rows, cols] |= np.hypot(xs - x, ys - y) <= self.own

    def _mark_wedge(self, pose: Pose2D, near: float,
                    obstacles: Iterable[tuple[float, float]]) -> None:
        rows, cols, inside = self._wedge(pose, near, obstacles)
        self.viewed[rows, cols] |= inside

    def _wedge(self, pose: Pose2D, near: float, obstacles: Iterable[tuple[float, float]]
               ) -> tuple[Any, Any, np.ndarray]:
        """The window's cells the camera covers from `pose`, less the obstacles' shadows."""
        cx, cy = pose.transform(self.mount_x, 0.0)
        rows, cols, xs, ys = self._window(cx, cy, self.far)
        distance = np.hypot(xs - cx, ys - cy)
        bearing = np.arctan2(ys - cy, xs - cx)
        inside = (distance >= near) & (distance <= self.far) & \
            (np.abs(wrap_angles(bearing - pose.yaw)) <= self.half_fov)
        for ox, oy in obstacles:
            gap = math.hypot(ox - cx, oy - cy)
            if gap <= self.obstacle_radius:
                continue
            width = math.asin(self.obstacle_radius / gap)
            direction = math.atan2(oy - cy, ox - cx)
            inside &= ~((distance > gap) &
                        (np.abs(wrap_angles(bearing - direction)) <= width))
        return rows, cols, inside

