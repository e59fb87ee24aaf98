"""The corridor the robot will sweep before it can stop, checked in the raw cloud.

Independent of perception and the map: any point above the floor and below the robot's
top, inside the disc's width, and nearer than the stopping distance at the commanded
speed is in the way, whatever its colour. The corridor follows the commanded arc: driving
and turning at once, the disc sweeps a curved band, and a straight one misses what
stands beside the robot on the inside of the turn. The stopping distance is what the robot covers
during the latency (frame age, a tick, the base's response, and the clouds that confirm
an object, `safety.confirm_clouds`) plus its braking distance, plus a margin in front of
the bumper.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D


@dataclass(frozen=True)
class Danger:
    """The nearest part of what is in the way, in the robot frame (m)."""

    x: float
    y: float
    gap: float  # from the bumper's edge to it
    points: int


class DangerZone:
    def __init__(self, config: Config, camera: CameraModel) -> None:
        self.s = config.safety
        self.radius = config.robot.radius
        self.camera = camera
        self.stride = int(self.s.cloud_stride)
        # Waiting for the clouds that confirm an object is driving too.
        self.latency = float(self.s.latency) + (int(self.s.confirm_clouds) - 1) / float(
            config.camera.cloud_rate)

    def reach(self, speed: float) -> float:
        """How far past the bumper the robot may still travel at `speed` (m/s)."""
        v = max(0.0, speed)
        return v * self.latency + v * v / (2.0 * self.s.deceleration) + self.s.front_margin

    def check(self, cloud: np.ndarray, speed: float,
              garage: tuple[Pose2D, GarageShape] | None = None,
              moved: Pose2D | None = None, curvature: float = 0.0) -> Danger | None:
        """`garage`: where the garage is believed to be, in the robot frame, with its shape:
        its walls are what parking drives toward, so points on them do not count.
        `moved`: the pose the cloud was captured from, in the robot frame now: the points
        are carried into the present before the corridor is checked. `curvature`: of the
        commanded arc (1/m, left positive), no sharper than a turn about the disc's edge."""
        if cloud is None or speed <= 0.0:
            return None
        k = self.stride
        reach = self.reach(speed)
        sample = cloud[::k, ::k]
        xo, yo, zo = sample[..., 0], sample[..., 1], sample[..., 2]
        cam = self.camera
        sp, cp = math.sin(cam.pitch), math.cos(cam.pitch)
        with np.errstate(invalid="ignore"):
            forward = cp * zo - sp * yo + cam.mount_x
            left = cam.mount_y - xo
            up = cam.mount_z - sp * zo - cp * yo
            if moved is not None:
                forward, left = moved.transform(forward, left)
            half_width = self.radius + self.s.side_margin
            # An arc is no shorter than its chord, so a point in the corridor lies within
            # its length plus its half width of the robot: only those are put on the arc.
            # (The centimetre covers rounding at that bound.)
            bound = self.radius + reach + half_width + 0.01
            height_ok = (up > self.s.floor_clearance) & (up < self.s.top)
            candidates = height_ok & (forward * forward + left * left < bound * bound)
            forward, left = forward[candidates], left[candidates]
            along, across = _on_arc(forward, left, curvature, self.radius)
            # Nearest possible candidates first: a cheap box before the disc's front edge.
            near = (along > 0.0) & (along < self.radius + reach) & (np.abs(across) < half_width)
        if np.count_nonzero(near) < self.s.min_points:
            return None
        fx, lx = forward[near].astype(float), left[near].astype(float)
        ax, cx = along[near].astype(float), across[near].astype(float)
        if garage is not None:
            pose, shape = garage
            gx, gy = pose.inverse_transform_points(np.column_stack((fx, lx))).T
            margin = self.s.garage_margin
            off = (np.abs(gx) > shape.outer_depth / 2 + margin) | \
                (np.abs(gy) > shape.outer_width / 2 + margin)
            fx, lx, ax, cx = fx[off], lx[off], ax[off], cx[off]
        edge = np.sqrt(np.maximum(self.radius ** 2 - np.minimum(cx * cx, self.radius ** 2), 0))
        gap = ax - edge
        inside = gap < reach
        if np.count_nonzero(inside) < self.s.min_points:
            return None
        nearest = int(np.argmin(np.where(inside, gap, np.inf)))
        return Danger(float(fx[nearest]), float(lx[nearest]), float(gap[nearest]),
                      int(np.count_nonzero(inside)))


def _on_arc(forward: np.ndarray, left: np.ndarray, curvature: float,
            disc_radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Robot-frame points as (distance along the arc, offset across it, left positive)."""
    limit = 1.0 / disc_radius
    curvature = max(-limit, min(limit, curvature))
    if abs(curvature) < 1e-6:
        return forward, left
    radius = 1.0 / curvature  # signed: the turn's centre is at (0, radius)
    dy = left - radius
    across = math.copysign(1.0, radius) * (abs(radius) - np.hypot(forward, dy))
    along = abs(radius) * np.arctan2(forward, -dy * math.copysign(1.0, radius))
    return along, across
