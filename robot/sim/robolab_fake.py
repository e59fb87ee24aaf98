"""A stand-in for the lab's `robolab_turtlebot` that behaves as the real one does.

It keeps the newest ROS message of each topic (`rgb_msg`, `pc_msg`, `odom`) and converts
it anew on every call, as the library does: `get_rgb_image()` returns a new array each
time, `get_point_cloud()` unpacks every point in Python (and costs what the real one
costs). Topics publish at their own rates with their latency: the stamp is the capture
time, the message arrives later.

Two sources feed it:
- scripted (tests): the test sets `image`, `cloud` and `odometry`, and the topics
  republish them at the camera's and the base's rates;
- a simulated robot (`franklin perf lab`, mission tests): the messages carry the
  simulator's frames and odometry, stamps included, and commands drive it. With
  `charge_compute`, the fake's ROS time also runs while the program computes, as a real
  robot's clock does: a slow tick is late, and the watchdog sees it. Its own work
  (building messages) is not charged.

An object of `FakeRobolab` stands where the module would: `Turtlebot`, `get_time`,
`sleep` and `Rate` are its attributes.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from types import SimpleNamespace
from typing import Any

import numpy as np

from franklin_bt.core.config import Config, load_config
from franklin_bt.robot import ros_messages as ros
from franklin_bt.robot.interface import Stamp
from franklin_bt.robot.sim.sensor_stream import SensorStream
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

EPOCH = 1_700_000_000.0  # ROS time is the epoch's, not zero at launch


class FakeRobolab:
    def __init__(self, config: Config | None = None, sim: SimulatedTurtlebot | None = None,
                 *, charge_compute: bool = False) -> None:
        self.config = config or load_config()
        self.sim = sim
        self.charge_compute = charge_compute
        self.instances: list[FakeTurtlebot] = []
        self._seconds = 0.0  # scripted time since launch
        self._owed = 0.0  # charged seconds not yet stepped (the simulator steps whole steps)
        self._mark = time.perf_counter()
        self._own = 0.0  # wall seconds of the fake's own work since the mark
        self.own_seconds = 0.0  # wall seconds of its own work since launch, in all
        self._main = threading.main_thread()
        self.lock = threading.RLock()
        self.Turtlebot = type("Turtlebot", (FakeTurtlebot,), {"fake": self})

    # -- the module's functions --------------------------------------------------------

    def get_time(self) -> float:
        return EPOCH + self.seconds()

    def sleep(self, duration: float) -> None:
        with self.lock:
            self._charge()
            self._step(max(0.0, float(duration)))
        for bot in self.instances:
            bot.on_time()

    def Rate(self, hz: float) -> SimpleNamespace:
        return SimpleNamespace(sleep=lambda: self.sleep(1.0 / hz))

    # -- time ----------------------------------------------------------------------------

    def seconds(self) -> float:
        """Seconds since launch; with charge_compute, the program's computing counts."""
        if self.sim is None:
            return self._seconds
        if not self.charge_compute:
            return self.sim.time
        if threading.current_thread() is self._main:
            with self.lock:
                self._charge()
                return self.sim.time + self._owed
        return self.sim.time + self._owed + max(0.0, time.perf_counter() - self._mark -
                                                 self._own)

    def _charge(self) -> None:
        if self.sim is None or not self.charge_compute:
            return
        now = time.perf_counter()
        spent = max(0.0, now - self._mark - self._own)
        self._mark, self._own = now, 0.0
        self._step(spent)

    def _step(self, seconds: float) -> None:
        if self.sim is None:
            self._seconds += seconds
            return
        self._owed += seconds
        steps = math.floor(self._owed / self.sim.dt + 1e-9)
        if steps > 0:
            self._owed -= steps * self.sim.dt
            with self.own_work():
                self.sim.advance(steps * self.sim.dt)

    @contextmanager
    def own_work(self) -> Iterator[None]:
        """Wall time spent here is the fake's (or the simulator's), not the program's."""
        start = time.perf_counter()
        try:
            yield
        finally:
            spent = time.perf_counter() - start
            self._own += spent
            self.own_seconds += spent


class FakeTurtlebot:
    """`robolab_turtlebot.Turtlebot`: what the adapter did is kept (`commands`, `sounds`,
    `flags`); a test drives what the robot reports (`odometry`, `image`, `cloud`,
    `press_bumper`, ...) or a simulator does."""

    fake: FakeRobolab

    def __init__(self, rgb: bool = False, depth: bool = False, pc: bool = False) -> None:
        fake = self.fake
        self.flags = {"rgb": rgb, "depth": depth, "pc": pc}
        self.commands: list[tuple[float, float, float]] = []  # (time, linear, angular)
        self.sounds: list[int] = []
        self.resets = 0
        self.shutting_down = False
        self.fail_on: dict[str, BaseException] = {}  # method name -> exception to raise
        self.scripted: list[tuple[float, Callable[[], None]]] = []  # (time, action)
        self.conversions = {"rgb": 0, "pc": 0}  # the library's own (slow) conversions
        self._bumper_cbs: list[Callable[[Any], None]] = []
        self._button_cbs: list[Callable[[Any], None]] = []
        self._messages: dict[str, Any] = {"rgb_msg": None, "pc_msg": None, "odom": None}
        self._published: dict[str, Stamp | None] = {}
        # Scripted content, republished at the topics' rates:
        self.odometry: np.ndarray | None = np.array([0.0, 0.0, 0.0])
        self.image: np.ndarray | None = np.zeros((480, 640, 3), np.uint8)
        cloud = np.full((480, 640, 3), np.nan, dtype=np.float32)
        cloud[240:, :, 2] = 1.5
        self.cloud: np.ndarray | None = cloud
        self.K = np.array([[610.0, 0.0, 318.0], [0.0, 611.0, 243.0], [0.0, 0.0, 1.0]])
        c, r, s = fake.config.camera, fake.config.robot, fake.config.simulator
        self._streams = {
            "rgb_msg": SensorStream(1.0 / c.frame_rate, s.colour_latency, 0.0, None),
            "pc_msg": SensorStream(1.0 / c.cloud_rate, s.cloud_latency, 0.0, None),
            "odom": SensorStream(1.0 / r.odometry_rate, s.odometry_latency, 0.0, None)}
        if fake.sim is not None:
            fake.sim.register_bumper_event_cb(
                lambda e: self._emit(self._bumper_cbs, bumper=e.bumper, state=e.state))
            fake.sim.register_button_event_cb(
                lambda e: self._emit(self._button_cbs, button=e.button, state=e.state))
        fake.instances.append(self)
        self.on_time()

    # -- the newest messages, as the library keeps them -------------------------------

    @property
    def rgb_msg(self) -> ros.Image | None:
        return self._newest("rgb_msg")

    @property
    def pc_msg(self) -> ros.PointCloud2 | None:
        return self._newest("pc_msg")

    @property
    def odom(self) -> ros.Odometry | None:
        return self._newest("odom")

    def _newest(self, topic: str) -> Any:
        self._maybe_fail(topic)
        if self.fake.sim is not None:
            with self.fake.lock, self.fake.own_work():
                self._publish_from_sim(topic)
        return self._messages[topic]

    def on_time(self) -> None:
        """Scripted actions that are due, and the scripted topics' new messages."""
        fake = self.fake
        while self.scripted and self.scripted[0][0] <= fake.get_time():
            self.scripted.pop(0)[1]()
        if fake.sim is None:
            now = fake.seconds()
            for topic, stream in self._streams.items():
                if stream.advance(now):
                    self._publish_scripted(topic, stream.capture_time(stream.newest),
                                           stream.newest)

    def _publish_scripted(self, topic: str, t: float, seq: int) -> None:
        stamp = EPOCH + t
        if topic == "rgb_msg":
            msg = None if self.image is None else ros.image_message(self.image, stamp, seq)
        elif topic == "pc_msg":
            msg = None if self.cloud is None else ros.cloud_message(self.cloud, stamp, seq)
        else:
            msg = None if self.odometry is None else ros.odometry_message(*self.odometry,
                                                                          stamp, seq)
        self._messages[topic] = msg

    def _publish_from_sim(self, topic: str) -> None:
        sim = self.fake.sim
        if topic == "rgb_msg":
            array, stamp = sim.get_rgb_image(), sim.get_rgb_stamp()
        elif topic == "pc_msg":
            array, stamp = sim.get_point_cloud(), sim.get_point_cloud_stamp()
        else:
            array, stamp = sim.get_odometry(), sim.get_odometry_stamp()
        if stamp is None or stamp == self._published.get(topic):
            return
        self._published[topic] = stamp
        t = EPOCH + stamp.time
        build = {"rgb_msg": ros.image_message, "pc_msg": ros.cloud_message}.get(topic)
        self._messages[topic] = build(array, t, stamp.seq) if build else \
            ros.odometry_message(*array, t, stamp.seq)

    # -- the library's calls --------------------------------------------------------------

    def _maybe_fail(self, name: str) -> None:
        if name in self.fail_on:
            raise self.fail_on.pop(name)

    def cmd_velocity(self, linear: float = 0, angular: float = 0) -> None:
        with self.fake.lock:
            self.commands.append((self.fake.get_time(), linear, angular))
            if self.fake.sim is not None:
                self.fake.sim.cmd_velocity(linear, angular)

    def get_odometry(self) -> np.ndarray | None:
        self._maybe_fail("get_odometry")
        msg = self.odom
        if msg is None:
            return None
        p = msg.pose.pose
        return np.array([p.position.x, p.position.y, ros.yaw_of(p.orientation)])

    def reset_odometry(self) -> None:
        self.resets += 1
        if self.fake.sim is not None:
            self.fake.sim.reset_odometry()

    def get_rgb_image(self) -> np.ndarray | None:
        """A new array on every call, as cv_bridge gives."""
        self._maybe_fail("get_rgb_image")
        msg = self.rgb_msg
        if msg is None:
            return None
        self.conversions["rgb"] += 1
        return np.array(ros.image_array(msg))

    def get_point_cloud(self) -> np.ndarray | None:
        """Every point unpacked in Python, then shaped as the camera's image."""
        msg = self.pc_msg
        if msg is None:
            return None
        self.conversions["pc"] += 1
        return ros.robolab_cloud(msg)

    def get_depth_image(self) -> np.ndarray:
        return np.zeros((480, 640), np.uint16)

    def get_rgb_K(self) -> np.ndarray:
        return self.fake.sim.get_rgb_K() if self.fake.sim is not None else self.K

    def get_depth_K(self) -> np.ndarray:
        return self.get_rgb_K()

    def register_bumper_event_cb(self, cb: Callable[[Any], None]) -> None:
        self._bumper_cbs.append(cb)

    def register_button_event_cb(self, cb: Callable[[Any], None]) -> None:
        self._button_cbs.append(cb)

    @staticmethod
    def _emit(callbacks: list[Callable[[Any], None]], **fields: int) -> None:
        for cb in list(callbacks):
            cb(SimpleNamespace(**fields))

    def press_bumper(self, bumper: int, state: int = 1) -> None:
        self._emit(self._bumper_cbs, bumper=bumper, state=state)

    def press_button(self, button: int = 0, state: int = 1) -> None:
        self._emit(self._button_cbs, button=button, state=state)

    def play_sound(self, sound_id: int = 0) -> None:
        self.sounds.append(sound_id)

    def is_shutting_down(self) -> bool:
        sim = self.fake.sim
        return self.shutting_down or (sim is not None and sim.is_shutting_down())

    def wait_for_odometry(self) -> None:
        raise AssertionError("polls every 0.5 s: a control loop must not call it")

    def wait_for_rgb_image(self) -> None:
        raise AssertionError("polls every 0.5 s: a control loop must not call it")

    def wait_for_point_cloud(self) -> None:
        raise AssertionError("polls every 0.5 s: a control loop must not call it")
