"""Planar geometry shared by the simulator and the skills: poses, angles, rectangles."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def half_view_angle(camera) -> float:
    """Half the camera's horizontal field of view (rad), by the pinhole model from its
    image `width` and focal length `fx` (pixels): 27.5 deg for the D435's colour camera."""
    return math.atan2(camera.width / 2, camera.fx)


def wrap_angle(angle: float) -> float:
    """Angle in [-pi, pi): every controller compares headings through this."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def wrap_angles(angles: np.ndarray) -> np.ndarray:
    return (angles + np.pi) % (2.0 * np.pi) - np.pi


@dataclass(frozen=True)
class Pose2D:
    x: float
    y: float
    yaw: float

    def transform(self, local_x: float, local_y: float) -> tuple[float, float]:
        """A point given in this pose's frame, expressed in the parent frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + c * local_x - s * local_y, self.y + s * local_x + c * local_y

    def inverse_transform(self, x: float, y: float) -> tuple[float, float]:
        """A parent-frame point expressed in this pose's frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        dx, dy = x - self.x, y - self.y
        return c * dx + s * dy, -s * dx + c * dy

    def transform_points(self, points: np.ndarray) -> np.ndarray:
        """Points (N, 2) given in this pose's frame, in the parent frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        return np.column_stack((self.x + c * points[:, 0] - s * points[:, 1],
                                self.y + s * points[:, 0] + c * points[:, 1]))

    def inverse_transform_points(self, points: np.ndarray) -> np.ndarray:
        """Points (N, 2) of the parent frame, in this pose's frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        dx, dy = points[:, 0] - self.x, points[:, 1] - self.y
        return np.column_stack((c * dx + s * dy, -s * dx + c * dy))

    def compose(self, other: Pose2D) -> Pose2D:
        x, y = self.transform(other.x, other.y)
        return Pose2D(x, y, wrap_angle(self.yaw + other.yaw))

    def relative_to(self, base: Pose2D) -> Pose2D:
        """This pose seen from `base`."""
        x, y = base.inverse_transform(self.x, self.y)
        return Pose2D(x, y, wrap_angle(self.yaw - base.yaw))

    def as_array(self) -> np.ndarray:
        return np.array([self.x, self.y, self.yaw])


@dataclass(frozen=True)
class Rectangle:
    """An oriented rectangle: centre, yaw of its local x axis, half extents."""

    cx: float
    cy: float
    yaw: float
    half_x: float
    half_y: float

    def local(self, x: float, y: float) -> tuple[float, float]:
        return Pose2D(self.cx, self.cy, self.yaw).inverse_transform(x, y)

    def distance(self, x: float, y: float) -> float:
        """Distance from a point to the rectangle (0 inside)."""
        lx, ly = self.local(x, y)
        dx = max(abs(lx) - self.half_x, 0.0)
        dy = max(abs(ly) - self.half_y, 0.0)
        return math.hypot(dx, dy)

    def distances(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """`distance` for arrays of points: grids of cell centres, clouds of hits."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        lx = c * (x - self.cx) + s * (y - self.cy)
        ly = -s * (x - self.cx) + c * (y - self.cy)
        return np.hypot(np.maximum(np.abs(lx) - self.half_x, 0.0),
                        np.maximum(np.abs(ly) - self.half_y, 0.0))

    def closest_point(self, x: float, y: float) -> tuple[float, float]:
        lx, ly = self.local(x, y)
        lx = min(max(lx, -self.half_x), self.half_x)
        ly = min(max(ly, -self.half_y), self.half_y)
        return Pose2D(self.cx, self.cy, self.yaw).transform(lx, ly)

    def overlaps(self, other: Rectangle) -> bool:
        """Whether the two share area: no axis of either separates their corners."""
        mine, theirs = self.corners(), other.corners()
        for yaw in (self.yaw, other.yaw):
            for axis in ((math.cos(yaw), math.sin(yaw)), (-math.sin(yaw), math.cos(yaw))):
                a, b = mine @ axis, theirs @ axis
                if a.max() <= b.min() or b.max() <= a.min():
                    return False
        return True

    def corners(self) -> np.ndarray:
        pose = Pose2D(self.cx, self.cy, self.yaw)
        hx, hy = self.half_x, self.half_y
        return np.array([pose.transform(sx * hx, sy * hy)
                         for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))])


def rectangle_from_bounds(frame: Pose2D, x0: float, x1: float, y0: float, y1: float) -> Rectangle:
    """A rectangle given by its bounds in `frame`."""
    cx, cy = frame.transform((x0 + x1) / 2.0, (y0 + y1) / 2.0)
    return Rectangle(cx, cy, frame.yaw, (x1 - x0) / 2.0, (y1 - y0) / 2.0)
