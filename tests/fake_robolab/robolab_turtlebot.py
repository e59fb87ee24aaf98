"""A stand-in for the lab's `robolab_turtlebot` (ROS 1), with its API, shapes and units
(as robot/interface.py describes it), for testing the adapter where there is no robot.

Time is fake ROS time: `sleep` advances it at once, so runs are instant and repeatable.
What the adapter did is kept on the instance (`commands`, `sounds`, `flags`) and the
test drives what the robot reports (`odometry`, `image`, `cloud`, `press_bumper`, ...).
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

_time = [1_700_000_000.0]  # ROS time is the epoch's, not zero at launch
instances: list[Turtlebot] = []


def get_time() -> float:
    return _time[0]


def sleep(duration: float) -> None:
    _time[0] += float(duration)
    for bot in instances:
        bot.on_time()


class Rate:
    def __init__(self, hz: float) -> None:
        self.period = 1.0 / hz

    def sleep(self) -> None:
        sleep(self.period)


class Turtlebot:
    def __init__(self, rgb: bool = False, depth: bool = False, pc: bool = False) -> None:
        self.flags = {"rgb": rgb, "depth": depth, "pc": pc}
        self.commands: list[tuple[float, float, float]] = []  # (time, linear, angular)
        self.sounds: list[int] = []
        self.odometry: np.ndarray | None = np.array([0.0, 0.0, 0.0])
        self.image: np.ndarray | None = np.zeros((480, 640, 3), np.uint8)
        cloud = np.full((480, 640, 3), np.nan)  # float64, as ROS's conversion gives
        cloud[240:, :, 2] = 1.5
        self.cloud: np.ndarray | None = cloud
        self.K = np.array([[610.0, 0.0, 318.0], [0.0, 611.0, 243.0], [0.0, 0.0, 1.0]])
        self.shutting_down = False
        self.resets = 0
        self._bumper_cbs: list = []
        self._button_cbs: list = []
        self.fail_on: dict[str, BaseException] = {}  # method name -> exception to raise
        self.scripted: list[tuple[float, callable]] = []  # (time, action) run by sleep
        instances.append(self)

    def on_time(self) -> None:
        while self.scripted and self.scripted[0][0] <= get_time():
            self.scripted.pop(0)[1]()

    def _maybe_fail(self, name: str) -> None:
        if name in self.fail_on:
            raise self.fail_on.pop(name)

    def cmd_velocity(self, linear: float = 0, angular: float = 0) -> None:
        self.commands.append((get_time(), linear, angular))

    def get_odometry(self):
        self._maybe_fail("get_odometry")
        return None if self.odometry is None else self.odometry.copy()

    def reset_odometry(self) -> None:
        self.resets += 1

    def get_rgb_image(self):
        self._maybe_fail("get_rgb_image")
        return self.image

    def get_point_cloud(self):
        return self.cloud

    def get_depth_image(self):
        return np.zeros((480, 640), np.uint16)

    def get_rgb_K(self):
        return self.K

    def get_depth_K(self):
        return self.K

    def register_bumper_event_cb(self, cb) -> None:
        self._bumper_cbs.append(cb)

    def register_button_event_cb(self, cb) -> None:
        self._button_cbs.append(cb)

    def press_bumper(self, bumper: int, state: int = 1) -> None:
        for cb in self._bumper_cbs:
            cb(SimpleNamespace(bumper=bumper, state=state))

    def press_button(self, button: int = 0, state: int = 1) -> None:
        for cb in self._button_cbs:
            cb(SimpleNamespace(button=button, state=state))

    def play_sound(self, sound_id: int = 0) -> None:
        self.sounds.append(sound_id)

    def is_shutting_down(self) -> bool:
        return self.shutting_down

    def wait_for_odometry(self) -> None:
        raise AssertionError("polls every 0.5 s: a control loop must not call it")

    def wait_for_rgb_image(self) -> None:
        raise AssertionError("polls every 0.5 s: a control loop must not call it")

    def wait_for_point_cloud(self) -> None:
        raise AssertionError("polls every 0.5 s: a control loop must not call it")
