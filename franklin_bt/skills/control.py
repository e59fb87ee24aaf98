"""Controllers as step functions `(pose, time) -> (linear, angular, done)`: nothing blocks.

PathFollower is the write-up's PI heading controller (every n-th path point a sub-goal)
with the angle error wrapped, a finish that cannot circle the goal, and a speed profile.
TurnInPlace turns to a heading within a tolerance; StraightTo drives a short straight line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, wrap_angle


@dataclass(frozen=True)
class Command:
    linear: float
    angular: float
    done: bool


STOP_DONE = Command(0.0, 0.0, True)


class PathFollower:
    """Follows a path of world points. With `slow_from` set, points from that index on are
    the final approach, driven at the final speed; before it the approach speed holds."""

    def __init__(self, path: np.ndarray, config: Config, slow_from: int | None = None) -> None:
        self.c = config.control
        self.path = np.asarray(path, dtype=float)
        step = max(1, int(self.c.subgoal_step))
        picks = [*list(range(step, len(self.path) - 1, step)), len(self.path) - 1]
        self.subgoals = self.path[picks] if len(self.path) > 1 else self.path[-1:]
        self.index = 0
        self.slow_from = slow_from
        self._integral = 0.0
        self._last_time: float | None = None
        self._last_segment = self._final_segment()

    def _final_segment(self) -> tuple[np.ndarray, float] | None:
        """The direction of the path's end (from `subgoal_step` points before the goal) and
        its length; None for a path with no direction at its end."""
        if len(self.path) < 2:
            return None
        before = self.path[max(0, len(self.path) - 1 - int(self.c.subgoal_step))]
        direction = self.path[-1] - before
        norm = float(np.hypot(*direction))
        return None if norm < 1e-9 else (direction, norm)

    @property
    def goal(self) -> np.ndarray:
        return self.path[-1]

    def step(self, pose: Pose2D, time: float) -> Command:
        c = self.c
        dt = 0.0 if self._last_time is None else max(0.0, time - self._last_time)
        self._last_time = time
        if self._finished(pose):
            return STOP_DONE
        last = len(self.subgoals) - 1
        while self.index < last and self._distance(pose, self.subgoals[self.index]) < \
                c.switch_radius:
            self.index += 1
        target = self._aim(self.subgoals[self.index], last)
        error = wrap_angle(math.atan2(target[1] - pose.y, target[0] - pose.x) - pose.yaw)
        self._integral += error * dt
        if abs(self._integral) > c.integral_limit:
            self._integral = 0.0
        angular = c.heading_p * error + c.heading_i * self._integral
        angular = max(-c.max_turn_rate, min(c.max_turn_rate, angular))
        if abs(error) > math.radians(c.turn_first):
            return Command(0.0, angular, False)
        return Command(self._speed(pose, error), angular, False)

    def _aim(self, subgoal: np.ndarray, last: int) -> np.ndarray:
        """On the final approach the last sub-goal is aimed at `aim_beyond` past the goal
        along the last segment: the heading then settles on the segment's, instead of
        swinging onto the point as the robot closes in on it."""
        if self.slow_from is None or self.index < last or self._last_segment is None:
            return subgoal
        direction, norm = self._last_segment
        return self.goal + direction / norm * self.c.aim_beyond

    def _distance(self, pose: Pose2D, point: np.ndarray) -> float:
        return math.hypot(point[0] - pose.x, point[1] - pose.y)

    def _finished(self, pose: Pose2D) -> bool:
        """Within tolerance of the goal, or past it along the last path segment."""
        goal = self.goal
        if self._distance(pose, goal) <= self.c.path_end_tolerance:
            return True
        if self._last_segment is None or self.index < len(self.subgoals) - 1:
            return False
        direction, norm = self._last_segment
        along = ((pose.x - goal[0]) * direction[0] + (pose.y - goal[1]) * direction[1]) / norm
        return along >= 0.0

    def _speed(self, pose: Pose2D, error: float) -> float:
        c = self.c
        if self.slow_from is not None:
            nearest = int(np.argmin(np.hypot(self.path[:, 0] - pose.x, self.path[:, 1] - pose.y)))
            if nearest >= self.slow_from:
                return c.final_speed * max(0.0, math.cos(error))
            to_slow = float(np.hypot(*(self.path[self.slow_from] - (pose.x, pose.y))))
            speed = min(c.approach_speed,
                        max(c.final_speed, math.sqrt(2.0 * c.decel * to_slow) + c.final_speed))
            return speed * max(0.0, math.cos(error)) ** 2
        speed = c.fast_speed if self._straight_ahead(pose) else c.cruise_speed
        remaining = self._distance(pose, self.goal)
        speed = min(speed, max(c.min_speed, math.sqrt(2.0 * c.decel * remaining)))
        return speed * max(0.0, math.cos(error)) ** 2

    def _straight_ahead(self, pose: Pose2D) -> bool:
        """The path over the lookahead stays within tolerance of its chord."""
        d = np.hypot(self.path[:, 0] - pose.x, self.path[:, 1] - pose.y)
        start = int(np.argmin(d))
        seg = np.cumsum(np.r_[0.0, np.hypot(*np.diff(self.path[start:], axis=0).T)])
        ahead = self.path[start:][seg <= self.c.straight_lookahead]
        if len(ahead) < 2 or seg[-1] < self.c.straight_lookahead:
            return False
        a, b = ahead[0], ahead[-1]
        chord = b - a
        length = float(np.hypot(*chord))
        if length < 1e-9:
            return False
        off = np.abs(chord[0] * (ahead[:, 1] - a[1]) - chord[1] * (ahead[:, 0] - a[0])) / length
        return float(off.max()) <= self.c.straight_tolerance


class TurnInPlace:
    """Turns to an absolute heading (radians) in the pose's frame."""

    def __init__(self, heading: float, config: Config, tolerance: float | None = None) -> None:
        self.c = config.control
        self.max_accel = config.robot.max_angular_accel
        self.heading = heading
        self.tolerance = math.radians(self.c.turn_tolerance) if tolerance is None else tolerance

    def error(self, pose: Pose2D) -> float:
        return wrap_angle(self.heading - pose.yaw)

    def step(self, pose: Pose2D, time: float) -> Command:
        error = self.error(pose)
        if abs(error) <= self.tolerance:
            return STOP_DONE
        rate = min(self.c.turn_max_rate, self.c.turn_p * abs(error),
                   math.sqrt(self.max_accel * abs(error)))  # stoppable within the error
        rate = max(self.c.turn_min_rate, rate)
        return Command(0.0, math.copysign(rate, error), False)


class StraightTo:
    """Drives a straight line to a point, nose or tail first, whichever needs less turning:
    the shortest way out of a keep-out disc, which a path follower (aiming 7 points on)
    would cut across. Turns in place first, then holds the heading it turned to."""

    def __init__(self, pose: Pose2D, target: tuple[float, float], speed: float,
                 config: Config) -> None:
        self.start = (pose.x, pose.y)
        self.target = target
        self.length = math.hypot(target[0] - pose.x, target[1] - pose.y)
        heading = math.atan2(target[1] - pose.y, target[0] - pose.x)
        self.reverse = abs(wrap_angle(heading - pose.yaw)) > math.pi / 2
        self.turn = TurnInPlace(wrap_angle(heading + math.pi) if self.reverse else heading, config)
        self.speed = speed
        self.turned = False

    def step(self, pose: Pose2D, time: float) -> Command:
        if not self.turned:
            cmd = self.turn.step(pose, time)
            if not cmd.done:
                return cmd
            self.turned = True
        dx, dy = self.target[0] - self.start[0], self.target[1] - self.start[1]
        along = ((pose.x - self.start[0]) * dx + (pose.y - self.start[1]) * dy) / \
            max(self.length, 1e-9)
        if along >= self.length:
            return STOP_DONE
        return Command(-self.speed if self.reverse else self.speed, 0.0, False)
