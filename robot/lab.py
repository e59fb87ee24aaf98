"""The lab's TurtleBot through `robolab_turtlebot`, behind the same interface as the
simulator, with the safety the real base needs.

`robolab_turtlebot` lives in the lab's Singularity image (ROS Noetic), not on PyPI: it is
imported only when this adapter is built. On top of passing calls through, the adapter
limits speed and acceleration to the config's, stops the base at once on a bumper press,
runs a watchdog that stops the base when the control loop is late, and converts what
ROS hands over to the interface's types (float arrays, frozen events).

Camera frames are read from the library's newest messages (`rgb_msg`, `pc_msg`) with
numpy (`ros_messages`), once per message: every reader of one message (perception, the
emergency stop, the recorder) gets the same read-only array, and its stamp. The
library's own conversions (a Python loop over 307,200 points for a cloud) are used only
where a message attribute is missing.
"""

from __future__ import annotations

import importlib
import math
import threading
from collections.abc import Callable
from types import ModuleType
from typing import Any

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.robot.interface import (
    PRESSED,
    BumperEvent,
    ButtonEvent,
    Clock,
    Stamp,
    Turtlebot,
)
from franklin_bt.robot.ros_messages import cloud_array, image_array, stamp_of
from franklin_bt.robot.watchdog import Watchdog

MODULE = "robolab_turtlebot"
_ABSENT = object()  # a library without the message attribute


class RobotUnavailable(InputError):
    """The lab robot cannot be reached from here: said in one line, exit code 2."""

    def __init__(self, problem: str) -> None:
        super().__init__("--robot turtlebot", "", problem)


def import_robolab() -> ModuleType:
    try:
        return importlib.import_module(MODULE)
    except ImportError as exc:
        raise RobotUnavailable(
            f"cannot import {MODULE} ({exc}); it is in the lab's Singularity image, not on "
            "PyPI: run inside the image, after `roslaunch robolab_turtlebot "
            "bringup_realsense_D435.launch`, or use the simulator (--robot sim)") from None


class RosClock(Clock):
    """The robot's own time (ROS time), and a sleep that really waits."""

    def __init__(self, module: ModuleType) -> None:
        self._get_time = module.get_time
        self._sleep = module.sleep

    def now(self) -> float:
        return float(self._get_time())

    def sleep(self, seconds: float) -> None:
        if seconds > 0:
            self._sleep(seconds)


class LabTurtlebot(Turtlebot):
    def __init__(self, config: Config, module: ModuleType | None = None) -> None:
        module = module or import_robolab()
        self.config = config
        self.clock = RosClock(module)
        self._ros = module.Turtlebot(rgb=True, depth=False, pc=True)
        robot, lab = config.robot, config.lab
        self.max_linear, self.max_angular = robot.max_linear_speed, robot.max_angular_speed
        self.linear_accel, self.angular_accel = robot.max_linear_accel, robot.max_angular_accel
        self.period = 1.0 / config.runner.tick_rate
        self._stop_repeats = int(lab.stop_repeats)
        self._sent = (0.0, 0.0)  # the base starts at rest: the first command ramps from 0
        self._sent_at = self.clock.now()
        self._lock = threading.Lock()  # the loop, the watchdog and bumper callbacks all send
        self._converted: dict[str, tuple[Any, Stamp | None, np.ndarray | None]] = {}
        self._odometry_stamp: Stamp | None = None
        self.watchdog = Watchdog(self.clock.now, self.stop, self.period, lab.watchdog_late,
                                 lab.watchdog_poll)
        self._wait_for_driver(lab.startup_timeout)
        self.watchdog.start()

    def _wait_for_driver(self, timeout: float) -> None:
        """Odometry and a camera frame must arrive, or the driver is not running."""
        start = self.clock.now()
        while self._ros.get_odometry() is None or self.get_rgb_image() is None:
            if self.clock.now() - start > timeout:
                missing = "odometry" if self._ros.get_odometry() is None else "camera frames"
                raise RobotUnavailable(
                    f"no {missing} from the robot within {timeout:g} s: is `roslaunch "
                    "robolab_turtlebot bringup_realsense_D435.launch` running?")
            self.clock.sleep(0.1)

    # -- motion, with the real base's safety --------------------------------------

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        """Within the speed limits, and within the acceleration limits from the last
        command; a stop (0, 0) is sent as it is: braking is never delayed."""
        linear, angular = float(linear), float(angular)
        if not (math.isfinite(linear) and math.isfinite(angular)):
            linear, angular = 0.0, 0.0
        linear = max(-self.max_linear, min(self.max_linear, linear))
        angular = max(-self.max_angular, min(self.max_angular, angular))
        with self._lock:
            now = self.clock.now()
            if (linear, angular) != (0.0, 0.0):
                dt = min(max(now - self._sent_at, 0.0), self.period)
                linear = _towards(self._sent[0], linear, self.linear_accel * dt)
                angular = _towards(self._sent[1], angular, self.angular_accel * dt)
            self._ros.cmd_velocity(linear=linear, angular=angular)
            self._sent, self._sent_at = (linear, angular), now
        self.watchdog.feed()

    def stop(self) -> None:
        """Zero velocity, repeated so one lost message cannot leave the base driving."""
        with self._lock:
            for _ in range(self._stop_repeats):
                self._ros.cmd_velocity(linear=0.0, angular=0.0)
            self._sent, self._sent_at = (0.0, 0.0), self.clock.now()

    def close(self) -> None:
        self.watchdog.close()
        self.stop()

    # -- sensing -------------------------------------------------------------------

    def get_odometry(self) -> np.ndarray | None:
        odometry = self._ros.get_odometry()
        self._odometry_stamp = stamp_of(getattr(self._ros, "odom", None))
        return None if odometry is None else np.asarray(odometry, dtype=float).copy()

    def get_odometry_stamp(self) -> Stamp | None:
        return self._odometry_stamp

    def reset_odometry(self) -> None:
        self._ros.reset_odometry()

    def get_rgb_image(self) -> np.ndarray | None:
        return self._newest("rgb_msg", image_array, self._ros.get_rgb_image, np.uint8)

    def get_rgb_stamp(self) -> Stamp | None:
        return self._converted.get("rgb_msg", (None, None, None))[1]

    def get_point_cloud(self) -> np.ndarray | None:
        return self._newest("pc_msg", cloud_array, self._ros.get_point_cloud, np.float32)

    def get_point_cloud_stamp(self) -> Stamp | None:
        return self._converted.get("pc_msg", (None, None, None))[1]

    def _newest(self, topic: str, convert: Callable[[Any], np.ndarray],
                library_call: Callable[[], Any], dtype: type) -> np.ndarray | None:
        """The newest message of `topic` as an array, converted once per message (the same
        message object, or one with the same stamp, is not converted again)."""
        msg = getattr(self._ros, topic, _ABSENT)
        if msg is _ABSENT:  # an older library: its own conversion, no stamp
            array = library_call()
            return None if array is None else np.asarray(array, dtype=dtype)
        if msg is None:
            return None
        last_msg, last_stamp, last_array = self._converted.get(topic, (None, None, None))
        stamp = stamp_of(msg)
        if msg is last_msg or (stamp is not None and stamp == last_stamp):
            return last_array
        try:
            array = convert(msg)
        except ValueError as exc:
            raise RobotUnavailable(f"{topic}: {exc}") from None
        self._converted[topic] = (msg, stamp, array)
        return array

    def get_depth_image(self) -> np.ndarray | None:
        return self._ros.get_depth_image()

    def get_rgb_K(self) -> np.ndarray | None:
        return _matrix(self._ros.get_rgb_K())

    def get_depth_K(self) -> np.ndarray | None:
        return _matrix(self._ros.get_depth_K())

    # -- events --------------------------------------------------------------------

    def register_bumper_event_cb(self, cb: Callable[[BumperEvent], None]) -> None:
        def on_bumper(msg: Any) -> None:
            event = BumperEvent(int(msg.bumper), int(msg.state))
            if event.state == PRESSED:
                self.stop()  # before the tree hears of it: its next tick is up to 0.1 s away
            cb(event)

        self._ros.register_bumper_event_cb(on_bumper)

    def register_button_event_cb(self, cb: Callable[[ButtonEvent], None]) -> None:
        self._ros.register_button_event_cb(lambda msg: cb(ButtonEvent(int(msg.button),
                                                                      int(msg.state))))

    def play_sound(self, sound_id: int = 0) -> None:
        if not 0 <= int(sound_id) <= 6:
            raise ValueError(f"sound_id must be 0..6, got {sound_id}")
        self._ros.play_sound(sound_id=int(sound_id))

    def is_shutting_down(self) -> bool:
        return bool(self._ros.is_shutting_down())


def _towards(current: float, target: float, step: float) -> float:
    return current + max(-step, min(step, target - current))


def _matrix(K: Any) -> np.ndarray | None:
    return None if K is None else np.asarray(K, dtype=float).reshape(3, 3)
