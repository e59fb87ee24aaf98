"""Top-down pictures of an arena: the world, the robot, what it drove and planned."""

from __future__ import annotations

import math
from collections.abc import Sequence

import cv2
import numpy as np

from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.world import World

BGR = {"red": (40, 40, 220), "green": (60, 170, 60), "blue": (200, 90, 30),
       "yellow": (40, 200, 230), "violet": (150, 50, 110), "robot": (90, 90, 90),
       "room": (120, 120, 120), "trajectory": (200, 120, 0), "path": (0, 140, 255),
       "fov": (180, 180, 180), "grid": (235, 235, 235), "unviewed": (242, 228, 218),
       "clutter": (175, 190, 200), "clutter_above": (120, 140, 150),
       "layer": (77, 77, 77)}
# Clutter whose bottom is higher than this is drawn as an outline (a seat, a table top):
# the floor under it is free.
RAISED = 0.1  # m


class TopDownCanvas:
    """World-to-pixel mapping over the arena, x right and y up as in the world frame."""

    def __init__(self, world: World, pixels_per_metre: float = 120.0, margin: float = 0.3,
                 extra_points: Sequence[tuple[float, float]] = ()) -> None:
        if world.room is not None:
            r = world.room
            xs = [r.centre_x - r.size_x / 2, r.centre_x + r.size_x / 2]
            ys = [r.centre_y - r.size_y / 2, r.centre_y + r.size_y / 2]
        else:
            corners = world.garage.footprint(world.garage_pose).corners()
            xs = [world.robot_pose.x, *corners[:, 0], *(o.x for o in world.obstacles)]
            ys = [world.robot_pose.y, *corners[:, 1], *(o.y for o in world.obstacles)]
        xs += [c.pose.x for c in world.clutter]
        ys += [c.pose.y for c in world.clutter]
        xs += [p[0] for p in extra_points]
        ys += [p[1] for p in extra_points]
        self.x0, self.y1 = min(xs) - margin, max(ys) + margin
        self.scale = pixels_per_metre
        w = int((max(xs) + margin - self.x0) * self.scale)
        h = int((self.y1 - (min(ys) - margin)) * self.scale)
        self.image = np.full((h, w, 3), 255, dtype=np.uint8)
        self.world = world

    def px(self, x: float, y: float) -> tuple[int, int]:
        return round((x - self.x0) * self.scale), round((self.y1 - y) * self.scale)

    def polygon(self, points: np.ndarray, colour, filled: bool = True) -> None:
        pts = np.array([self.px(x, y) for x, y in points], dtype=np.int32)
        if filled:
            cv2.fillPoly(self.image, [pts], colour, cv2.LINE_AA)
        else:
            cv2.polylines(self.image, [pts], True, colour, 1, cv2.LINE_AA)

    def polyline(self, points: Sequence[tuple[float, float]], colour, thickness: int = 2) -> None:
        if len(points) < 2:
            return
        pts = np.array([self.px(x, y) for x, y in points], dtype=np.int32)
        cv2.polylines(self.image, [pts], False, colour, thickness, cv2.LINE_AA)

    def draw_grid(self, step: float = 0.5) -> None:
        h, w = self.image.shape[:2]
        x = math.ceil(self.x0 / step) * step
        while (self.px(x, 0)[0]) < w:
            cv2.line(self.image, (self.px(x, 0)[0], 0), (self.px(x, 0)[0], h), BGR["grid"], 1)
            x += step
        y = math.floor(self.y1 / step) * step
        while self.px(0, y)[1] < h:
            cv2.line(self.image, (0, self.px(0, y)[1]), (w, self.px(0, y)[1]), BGR["grid"], 1)
            y -= step

    def draw_world(self) -> None:
        self.draw_grid()
        world = self.world
        if world.room is not None:
            r = world.room
            self.polygon(np.array([[r.centre_x + sx * r.size_x / 2, r.centre_y + sy * r.size_y / 2]
                                   for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))]),
                         BGR["room"], filled=False)
        self.draw_clutter()
        for name, rect in world.garage_parts().items():
            self.polygon(rect.corners(), BGR["violet" if name.startswith("pillar") else "yellow"])
        for ob in world.obstacles:
            cv2.circle(self.image, self.px(ob.x, ob.y), max(2, int(ob.radius * self.scale)),
                       BGR[ob.colour], -1, cv2.LINE_AA)

    def draw_clutter(self) -> None:
        """Every item's solids from above: those on the floor filled, raised ones outlined."""
        solids = [s for item in self.world.clutter for s in item.solids()]
        for s in sorted(solids, key=lambda s: -s.z0):
            filled = s.z0 <= RAISED
            colour = BGR["clutter"] if filled else BGR["clutter_above"]
            if s.shape == "cylinder":
                cv2.circle(self.image, self.px(s.frame.x, s.frame.y),
                           max(1, int(s.half_x * self.scale)), colour, -1 if filled else 1,
                           cv2.LINE_AA)
            else:
                self.polygon(s.rectangle().corners(), colour, filled=filled)

    def draw_robot(self, pose: Pose2D, radius: float, colour=BGR["robot"],
                   fov: float | None = None) -> None:
        centre = self.px(pose.x, pose.y)
        if fov is not None:
            reach = 1.0
            left = (pose.x + reach * math.cos(pose.yaw + fov / 2),
                    pose.y + reach * math.sin(pose.yaw + fov / 2))
            right = (pose.x + reach * math.cos(pose.yaw - fov / 2),
                     pose.y + reach * math.sin(pose.yaw - fov / 2))
            self.polyline([left, (pose.x, pose.y), right], BGR["fov"], 1)
        cv2.circle(self.image, centre, int(radius * self.scale), colour, 2, cv2.LINE_AA)
        tip = self.px(pose.x + radius * math.cos(pose.yaw), pose.y + radius * math.sin(pose.yaw))
        cv2.line(self.image, centre, tip, colour, 2, cv2.LINE_AA)

    def label(self, text: str, row: int = 0) -> None:
        cv2.putText(self.image, text, (8, 20 + 18 * row), cv2.FONT_HERSHEY_SIMPLEX, 0.5,
                    (30, 30, 30), 1, cv2.LINE_AA)


def side_by_side(left: np.ndarray, right: np.ndarray, height: int = 480) -> np.ndarray:
    """Two images scaled to one height, next to each other."""
    def fit(img: np.ndarray) -> np.ndarray:
        scale = height / img.shape[0]
        return cv2.resize(img, (max(1, int(img.shape[1] * scale)), height),
                          interpolation=cv2.INTER_AREA)
    gap = np.full((height, 8, 3), 255, dtype=np.uint8)
    return np.hstack([fit(left), gap, fit(right)])
