"""The D435's pinhole model and its mount on the robot: rays out, points in.

Optical frame: x right, y down, z forward. Robot frame: x forward, y left, z up. The
camera sits at the mount offset, pitched down; its yaw is the robot's. A ray through
pixel (u, v) is `(xn(u), yn(v), 1)` in the optical frame, so the ray parameter at a hit
is the depth z of the hit: the renderer's z-buffer is the depth image itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config


@dataclass(frozen=True)
class CameraModel:
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    mount_x: float
    mount_y: float
    mount_z: float
    pitch: float  # radians, positive down

    @classmethod
    def from_config(cls, config: Config, K: np.ndarray | None = None) -> CameraModel:
        c = config.camera
        fx, fy, cx, cy = (c.fx, c.fy, c.cx, c.cy) if K is None else (
            float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2]))
        return cls(int(c.width), int(c.height), fx, fy, cx, cy, c.mount_x, c.mount_y,
                   c.mount_z, math.radians(c.pitch))

    @property
    def K(self) -> np.ndarray:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def normalised_columns(self) -> np.ndarray:
        return ((np.arange(self.width) - self.cx) / self.fx).astype(np.float32)

    def normalised_rows(self) -> np.ndarray:
        return ((np.arange(self.height) - self.cy) / self.fy).astype(np.float32)

    def optical_to_level(self, points: np.ndarray) -> np.ndarray:
        """Optical-frame points (..., 3) to the camera's level frame (x fwd, y left, z up)."""
        s, c = math.sin(self.pitch), math.cos(self.pitch)
        xo, yo, zo = points[..., 0], points[..., 1], points[..., 2]
        return np.stack((c * zo - s * yo, -xo, -s * zo - c * yo), axis=-1)

    def optical_to_robot(self, points: np.ndarray) -> np.ndarray:
        """Optical-frame points to the robot frame on the floor (z up from the floor)."""
        level = self.optical_to_level(points)
        return level + np.array([self.mount_x, self.mount_y, self.mount_z], dtype=level.dtype)

    def robot_to_optical(self, points: np.ndarray) -> np.ndarray:
        s, c = math.sin(self.pitch), math.cos(self.pitch)
        p = points - np.array([self.mount_x, self.mount_y, self.mount_z])
        x, y, z = p[..., 0], p[..., 1], p[..., 2]
        return np.stack((-y, -(s * x + c * z), c * x - s * z), axis=-1)

    def project(self, optical: np.ndarray) -> np.ndarray:
        """Optical-frame points (N, 3) to pixel (u, v); points behind give NaN."""
        z = optical[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.where(z > 1e-6, self.cx + self.fx * optical[:, 0] / z, np.nan)
            v = np.where(z > 1e-6, self.cy + self.fy * optical[:, 1] / z, np.nan)
        return np.stack((u, v), axis=1)
