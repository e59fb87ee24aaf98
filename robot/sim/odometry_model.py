"""Wheel odometry as the Kobuki reports it: integrated with a scale error and yaw drift."""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.robot.sim.world import OdometryNoise


class OdometryModel:
    """Integrates true motion increments into the robot's (wrong) belief of its motion.

    The error e and the drift's sign are drawn once per run, so the same seed gives the
    same odometry. A reset is asynchronous, as on the real robot: it is applied when the
    next sample is published.
    """

    def __init__(self, noise: OdometryNoise, rng: np.random.Generator) -> None:
        self.scale = 1.0 + float(rng.uniform(-noise.scale_error, noise.scale_error))
        sign = 1.0 if rng.random() < 0.5 else -1.0
        self.drift_per_metre = sign * math.radians(noise.yaw_drift)
        self._pose = Pose2D(0.0, 0.0, 0.0)
        self._origin = Pose2D(0.0, 0.0, 0.0)
        self._reset_pending = False

    def integrate(self, distance: float, turn: float) -> None:
        """One step of true motion: signed distance along the heading, and turn."""
        d = distance * self.scale
        dyaw = turn + self.drift_per_metre * abs(distance)
        mid = self._pose.yaw + dyaw / 2.0
        self._pose = Pose2D(self._pose.x + d * math.cos(mid), self._pose.y + d * math.sin(mid),
                            wrap_angle(self._pose.yaw + dyaw))

    def jump(self, dx: float, dy: float, dyaw: float) -> None:
        """An encoder glitch: the reading jumps by an offset in the robot's frame."""
        x, y = self._pose.transform(dx, dy)
        self._pose = Pose2D(x, y, wrap_angle(self._pose.yaw + dyaw))

    def request_reset(self) -> None:
        self._reset_pending = True

    def sample(self) -> np.ndarray:
        """The published reading [x, y, yaw] relative to the last reset."""
        if self._reset_pending:
            self._origin = self._pose
            self._reset_pending = False
        return self._pose.relative_to(self._origin).as_array()
