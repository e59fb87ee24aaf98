"""The robot a tree drives: `robolab_turtlebot.Turtlebot` call for call, plus a clock.

The simulated TurtleBot, the lab adapter and the replay robot all implement this, so a
tree cannot tell which one it drives except through the data.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

BUMPER_LEFT, BUMPER_CENTRE, BUMPER_RIGHT = 0, 1, 2
RELEASED, PRESSED = 0, 1
SOUND_ON, SOUND_OFF, SOUND_RECHARGE, SOUND_BUTTON, SOUND_ERROR, SOUND_CLEANING_START, \
    SOUND_CLEANING_END = range(7)


@dataclass(frozen=True)
class BumperEvent:
    """Same fields as kobuki_msgs/BumperEvent: bumper 0 left, 1 centre, 2 right."""

    bumper: int
    state: int


@dataclass(frozen=True)
class Stamp:
    """When a message's content was captured (`header.stamp`, s on the robot's clock) and
    its place in its stream (`header.seq`): a reading with the same stamp as the last one
    is the same message again, not a new one."""

    time: float
    seq: int


@dataclass(frozen=True)
class ButtonEvent:
    """Same fields as kobuki_msgs/ButtonEvent: button 0..2."""

    button: int
    state: int


class Clock(ABC):
    """Where behaviours get time from: simulated time, or the robot's wall clock."""

    @abstractmethod
    def now(self) -> float:
        """Seconds."""

    @abstractmethod
    def sleep(self, seconds: float) -> None:
        """Let `seconds` pass (the simulator steps its world meanwhile)."""


class Turtlebot(ABC):
    """The lab robot's interface, call for call."""

    clock: Clock

    @abstractmethod
    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        """m/s and rad/s; the base stops by itself if this is not resent within 0.5 s."""

    @abstractmethod
    def get_odometry(self) -> np.ndarray | None:
        """[x, y, yaw] from the last reset (m, rad); None before the first message."""

    @abstractmethod
    def reset_odometry(self) -> None:
        """Asynchronous: readings from the next message on are relative to the pose then."""

    @abstractmethod
    def get_rgb_image(self) -> np.ndarray | None:
        """480x640x3 uint8 BGR, the newest frame."""

    @abstractmethod
    def get_point_cloud(self) -> np.ndarray | None:
        """480x640x3 float32 in the optical frame (x right, y down, z forward), NaN holes."""

    @abstractmethod
    def get_odometry_stamp(self) -> Stamp | None:
        """The stamp of the reading `get_odometry` returned last; None if unknown."""

    @abstractmethod
    def get_rgb_stamp(self) -> Stamp | None:
        """The stamp of the frame `get_rgb_image` returned last: its capture time, earlier
        than the present by the camera's latency; None if unknown. Read it right after
        the frame: on the lab robot a new message may arrive at any moment."""

    @abstractmethod
    def get_point_cloud_stamp(self) -> Stamp | None:
        """The stamp of the cloud `get_point_cloud` returned last; None if unknown."""

    @abstractmethod
    def get_depth_image(self) -> np.ndarray | None:
        """480x640 uint16 depth in millimetres."""

    @abstractmethod
    def get_rgb_K(self) -> np.ndarray:
        """3x3 colour intrinsics."""

    @abstractmethod
    def get_depth_K(self) -> np.ndarray:
        """3x3 depth intrinsics."""

    @abstractmethod
    def register_bumper_event_cb(self, cb: Callable[[BumperEvent], None]) -> None: ...

    @abstractmethod
    def register_button_event_cb(self, cb: Callable[[ButtonEvent], None]) -> None: ...

    @abstractmethod
    def play_sound(self, sound_id: int = 0) -> None: ...

    @abstractmethod
    def is_shutting_down(self) -> bool: ...

    def wait_for_odometry(self) -> np.ndarray:
        """Block until odometry exists (the lab's version polls every 0.5 s)."""
        while (odometry := self.get_odometry()) is None:
            self.clock.sleep(0.5)
        return odometry

    def wait_for_rgb_image(self) -> np.ndarray:
        while (image := self.get_rgb_image()) is None:
            self.clock.sleep(0.5)
        return image

    def wait_for_point_cloud(self) -> np.ndarray:
        while (cloud := self.get_point_cloud()) is None:
            self.clock.sleep(0.5)
        return cloud
