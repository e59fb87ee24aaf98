"""The Kobuki base's motion: velocity smoothing, speed limits and the command timeout."""

from __future__ import annotations

import math
from dataclasses import dataclass

from franklin_bt.core.config import Config


@dataclass(frozen=True)
class BaseLimits:
    max_linear_speed: float
    max_angular_speed: float
    max_linear_accel: float
    max_angular_accel: float
    command_timeout: float

    @classmethod
    def from_config(cls, config: Config) -> BaseLimits:
        r = config.robot
        return cls(r.max_linear_speed, r.max_angular_speed, r.max_linear_accel,
                   r.max_angular_accel, r.command_timeout)


def _clamp(value: float, limit: float) -> float:
    return max(-limit, min(limit, value))


class BaseDynamics:
    """Tracks the commanded velocity within the limits; targets zero after the timeout."""

    def __init__(self, limits: BaseLimits) -> None:
        self.limits = limits
        self.linear = 0.0
        self.angular = 0.0
        self._command = (0.0, 0.0)
        self._command_time = -math.inf

    def command(self, linear: float, angular: float, now: float) -> None:
        if not (math.isfinite(linear) and math.isfinite(angular)):
            linear, angular = 0.0, 0.0
        self._command = (_clamp(linear, self.limits.max_linear_speed),
                         _clamp(angular, self.limits.max_angular_speed))
        self._command_time = now

    def step(self, now: float, dt: float) -> tuple[float, float]:
        """Velocities over the next `dt`."""
        target = self._command if now - self._command_time <= self.limits.command_timeout \
            else (0.0, 0.0)
        self.linear += _clamp(target[0] - self.linear, self.limits.max_linear_accel * dt)
        self.angular += _clamp(target[1] - self.angular, self.limits.max_angular_accel * dt)
        return self.linear, self.angular

    def halt(self) -> None:
        """Blocked by contact: the wheels stop turning forward into the obstacle."""
        self.linear = 0.0
