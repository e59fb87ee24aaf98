"""The simulated TurtleBot: the lab robot's interface over a world file.

Time advances only when the simulation steps (`clock.sleep`, `advance`), so a mission runs
as fast as the computer allows. Odometry, colour and cloud are streams of their own, each
captured at its rate and arriving after its latency and jitter (`sensor_stream`): a frame
shows the world as it was at its capture, from the pose the robot had then, and carries
that time in its stamp. Frames are rendered only when read; callbacks fire inside the
step where their event happens, as ROS would deliver them.
"""

from __future__ import annotations

import bisect
import math
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from franklin_bt.core.config import Config, load_config, world_defaults
from franklin_bt.core.errors import InputError
from franklin_bt.core.geometry import Pose2D, half_view_angle, wrap_angle
from franklin_bt.robot.interface import (
    PRESSED,
    RELEASED,
    BumperEvent,
    ButtonEvent,
    Clock,
    Stamp,
    Turtlebot,
)
from franklin_bt.robot.sim.clutter import Solid, reachable
from franklin_bt.robot.sim.contacts import ContactGeometry, bumper_for
from franklin_bt.robot.sim.dynamics import BaseDynamics, BaseLimits
from franklin_bt.robot.sim.faults import FaultSchedule
from franklin_bt.robot.sim.odometry_model import OdometryModel
from franklin_bt.robot.sim.people import Crowd, Stance
from franklin_bt.robot.sim.rendering import Frame, Renderer
from franklin_bt.robot.sim.scoring import garage_offset, is_parked
from franklin_bt.robot.sim.sensor_stream import SensorStream
from franklin_bt.robot.sim.world import Obstacle, World


@dataclass(frozen=True)
class ContactRecord:
    t: float
    object: str  # kind, as result.json names it
    name: str


@dataclass
class CameraTopic:
    """What one camera topic hands out now: its newest message's frame and sequence."""

    stream: SensorStream
    frame: Frame | None = None
    seq: int = 0
    frozen: Frame | None = None  # the picture a frozen camera keeps sending

    @property
    def stamp(self) -> Stamp | None:
        return None if self.frame is None else Stamp(self.frame.time, self.seq)


class SimClock(Clock):
    def __init__(self, sim: SimulatedTurtlebot) -> None:
        self._sim = sim

    def now(self) -> float:
        return self._sim.time

    def sleep(self, seconds: float) -> None:
        self._sim.advance(seconds)


class SimulatedTurtlebot(Turtlebot):
    """A TurtleBot 2 in a world; `seed` overrides the world's own seed."""

    def __init__(self, world: World, config: Config | None = None, seed: int | None = None
                 ) -> None:
        self.config = config or load_config()
        self.world = world
        self.seed = seed if seed is not None else (world.seed if world.seed is not None else 0)
        sim = self.config.simulator
        self.dt = 1.0 / sim.physics_rate
        robot, cam = self.config.robot, self.config.camera
        self._steps_per_odometry = max(1, round(sim.physics_rate / robot.odometry_rate))
        self._frame_rate = cam.frame_rate
        captures_per_cloud = cam.frame_rate / cam.cloud_rate
        if abs(captures_per_cloud - round(captures_per_cloud)) > 1e-9:
            raise InputError("config", "camera.cloud_rate", "expected a whole fraction of "
                             f"camera.frame_rate ({cam.frame_rate:g} Hz): a cloud is made "
                             "from one capture")
        self.radius = robot.radius
        self.clock = SimClock(self)

        self.step_index = 0
        self.pose = world.robot_pose
        self.distance = 0.0
        self.dynamics = BaseDynamics(BaseLimits.from_config(self.config))
        self.geometry = ContactGeometry(world, self.radius, self.config)
        self.odometry_model = OdometryModel(world.odometry, np.random.default_rng([self.seed, 0]))
        self.renderer = Renderer(world, self.config, self.seed)
        self.faults = FaultSchedule(world.faults, half_view_angle(self.config.camera))
        self._fault_rng = np.random.default_rng([self.seed, 6])
        self._glitch_release: dict[int, int] = {}  # bumper -> step of its release

        def stream(rate: float, latency: float, jitter: float, n: int) -> SensorStream:
            return SensorStream(1.0 / rate, latency, jitter,
                                np.random.default_rng([self.seed, 7, n]))

        self._odometry_stream = stream(1.0 / (self._steps_per_odometry * self.dt),
                                       sim.odometry_latency, sim.odometry_latency_jitter, 0)
        self._odometry_sent: deque[np.ndarray] = deque()  # captured, not yet arrived
        self._odometry: np.ndarray | None = None
        self._odometry_stamp: Stamp | None = None
        self.colour_topic = CameraTopic(stream(cam.frame_rate, sim.colour_latency,
                                               sim.colour_latency_jitter, 1))
        self.cloud_topic = CameraTopic(stream(cam.cloud_rate, sim.cloud_latency,
                                              sim.cloud_latency_jitter, 2))
        oldest = max(t.stream.reach for t in (self.colour_topic, self.cloud_topic))
        self._poses: deque[Pose2D] = deque([self.pose], maxlen=math.ceil(oldest / self.dt) + 2)
        self.crowd = Crowd(world.people, self.config)
        self.started_at: float | None = None  # the first press of the start button
        self._stances: deque[tuple[Stance, ...]] = deque([self.crowd.stances()],
                                                         maxlen=self._poses.maxlen)
        self.walks: list[tuple[float, tuple[Stance, ...]]] = []  # as the trajectory's rows
        self._captures: dict[int, Frame] = {}  # rendered captures, by capture number
        self._captures_kept = math.ceil(oldest * cam.frame_rate) + 1  # all a topic may need
        self._bumper_cbs: list[Callable[[BumperEvent], None]] = []
        self._button_cbs: list[Callable[[ButtonEvent], None]] = []
        self._touching: dict[str, int | None] = {}
        self._contacts_checked: tuple | None = None  # (x, y, geometry) of the last check
        self._contact_tolerance = float(sim.contact_tolerance)
        self._bumper_arc = math.radians(robot.bumper_arc)
        self._bumper_centre_arc = math.radians(robot.bumper_centre_arc)
        self._pressed: dict[int, int] = {}
        self._button_release_at: dict[int, int] = {}
        self._shutting_down = False
        self.contacts: list[ContactRecord] = []
        self.sounds: list[tuple[float, int]] = []
        self.commands: list[tuple[float, float, float]] = []
        self.trajectory: list[tuple[float, float, float, float]] = [self._trajectory_row()]

    # -- time ----------------------------------------------------------------------

    @property
    def time(self) -> float:
        return self.step_index * self.dt

    def advance(self, seconds: float) -> None:
        target = self.step_index + max(0, round(seconds / self.dt))
        while self.step_index < target:
            self.step()

    def step(self) -> None:
        now = self.time
        linear, angular = self.dynamics.step(now, self.dt)
        self._move(linear, angular)
        self.step_index += 1
        if self.crowd.motions:
            self._walk(now)
        self._update_contacts()
        self._release_buttons()
        self._inject_faults()
        self._poses.append(self.pose)
        self._publish_odometry()
        for topic in (self.colour_topic, self.cloud_topic):
            topic.stream.advance(self.time)
        if self.step_index % 5 == 0:
            self.trajectory.append(self._trajectory_row())
            if self.crowd.motions:
                self.walks.append((self.time, self._stances[-1]))

    def _walk(self, now: float) -> None:
        """The walkers' step from `now`, on the start button's clock; their legs where the
        robot can touch them now."""
        if self.started_at is not None:
            self.crowd.step(now - self.started_at, self.dt, self.pose, self.radius)
        stances = self.crowd.stances()
        self._stances.append(stances)
        self.geometry.walkers = [(solid, f"walker {i}") for solid, i in
                                 self.crowd.solids(stances)
                                 if reachable([solid], self.config)]

    def stances_at(self, t: float) -> tuple[Stance, ...]:
        """The walkers at time `t` of the last moments, as `pose_at`."""
        back = self.step_index - round(t / self.dt)
        return self._stances[-1 - min(max(back, 0), len(self._stances) - 1)]

    def walkers_in_history(self, t: float) -> list[Solid]:
        """The walkers' solids at any past time `t`, to the trajectory's spacing (scoring)."""
        if not self.walks:
            return []
        k = min(bisect.bisect_left([row[0] for row in self.walks], t), len(self.walks) - 1)
        return [solid for solid, _ in self.crowd.solids(self.walks[k][1])]

    def _publish_odometry(self) -> None:
        if self.step_index % self._steps_per_odometry == 0:
            self._odometry_sent.append(self.odometry_model.sample())
        stream = self._odometry_stream
        before = stream.newest or 0
        if stream.advance(self.time):
            for _ in range(stream.newest - before):
                self._odometry = self._odometry_sent.popleft()
            self._odometry_stamp = Stamp(stream.capture_time(stream.newest), stream.newest)

    def pose_at(self, t: float) -> Pose2D:
        """The true pose at time `t` of the last moments (the oldest kept, if older)."""
        back = self.step_index - round(t / self.dt)
        return self._poses[-1 - min(max(back, 0), len(self._poses) - 1)]

    def pose_in_trajectory(self, t: float) -> Pose2D:
        """The true pose at any past time `t`, interpolated between the trajectory's rows
        (kept every few physics steps: a turn at 1 rad/s moves the yaw a few degrees
        between them, and interpolation follows it to a small fraction of that)."""
        times = [row[0] for row in self.trajectory]
        k = bisect.bisect_right(times, t)
        if k == 0 or k == len(times):
            _, x, y, yaw = self.trajectory[min(k, len(times) - 1)]
            return Pose2D(x, y, yaw)
        (t0, x0, y0, a0), (t1, x1, y1, a1) = self.trajectory[k - 1], self.trajectory[k]
        f = (t - t0) / (t1 - t0)
        return Pose2D(x0 + f * (x1 - x0), y0 + f * (y1 - y0),
                      wrap_angle(a0 + f * wrap_angle(a1 - a0)))

    def _trajectory_row(self) -> tuple[float, float, float, float]:
        return (self.time, self.pose.x, self.pose.y, self.pose.yaw)

    def _pose_after(self, fraction: float, linear: float, yaw: float) -> tuple[float, float]:
        d = linear * self.dt * fraction
        return self.pose.x + d * math.cos(yaw), self.pose.y + d * math.sin(yaw)

    def _move(self, linear: float, angular: float) -> None:
        mid_yaw = self.pose.yaw + angular * self.dt / 2.0
        new_yaw = wrap_angle(self.pose.yaw + angular * self.dt)
        fraction = 1.0
        x, y = self._pose_after(1.0, linear, mid_yaw)
        if linear != 0.0 and self.geometry.penetrates(x, y):
            lo, hi = 0.0, 1.0
            for _ in range(int(self.config.simulator.contact_bisections)):
                mid = (lo + hi) / 2.0
                if self.geometry.penetrates(*self._pose_after(mid, linear, mid_yaw)):
                    hi = mid
                else:
                    lo = mid
            fraction = lo
            x, y = self._pose_after(lo, linear, mid_yaw)
            self.dynamics.halt()
        travelled = linear * self.dt * fraction
        slip = self.faults.holding("odometry_slip", self.time)
        reported = travelled * (slip.settings["factor"] if slip else 1.0)
        self.odometry_model.integrate(reported, wrap_angle(new_yaw - self.pose.yaw))
        self.distance += abs(travelled)
        self.pose = Pose2D(x, y, new_yaw)

    def _update_contacts(self) -> None:
        """Touches begun and ended since the last step; none where the disc has not moved
        and the world not changed since (standing still, turning in place)."""
        checked = (self.pose.x, self.pose.y, self.geometry, self._stances[-1])
        if checked == self._contacts_checked:
            return
        self._contacts_checked = checked
        tol, arc, centre = self._contact_tolerance, self._bumper_arc, self._bumper_centre_arc
        now_touching: dict[str, int | None] = {}
        for touch in self.geometry.touches(self.pose.x, self.pose.y, tol):
            if touch.name in self._touching:
                now_touching[touch.name] = self._touching[touch.name]
                continue
            bumper = bumper_for(self.pose.x, self.pose.y, self.pose.yaw, touch.point, arc, centre)
            now_touching[touch.name] = bumper
            self.contacts.append(ContactRecord(self.time, touch.kind, touch.name))
            if bumper is not None:
                self._pressed[bumper] = self._pressed.get(bumper, 0) + 1
                if self._pressed[bumper] == 1:
                    self._emit_bumper(bumper, PRESSED)
        for name, bumper in self._touching.items():
            if name not in now_touching and bumper is not None:
                self._pressed[bumper] -= 1
                if self._pressed[bumper] == 0:
                    self._emit_bumper(bumper, RELEASED)
        self._touching = now_touching

    def _emit_bumper(self, bumper: int, state: int) -> None:
        event = BumperEvent(bumper, state)
        for cb in list(self._bumper_cbs):
            cb(event)

    def _release_buttons(self) -> None:
        for button, step in list(self._button_release_at.items()):
            if self.step_index >= step:
                del self._button_release_at[button]
                for cb in list(self._button_cbs):
                    cb(ButtonEvent(button, RELEASED))

    # -- the lab robot's interface -------------------------------------------------

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        self.dynamics.command(float(linear), float(angular), self.time)
        self.commands.append((self.time, float(linear), float(angular)))

    def get_odometry(self) -> np.ndarray | None:
        return None if self._odometry is None else self._odometry.copy()

    def get_odometry_stamp(self) -> Stamp | None:
        return self._odometry_stamp

    def reset_odometry(self) -> None:
        self.odometry_model.request_reset()

    def newest(self, topic: CameraTopic) -> Frame | None:
        """The topic's newest arrived frame (rendered on first read), None before the
        first; the camera faults holding now decide what the new message carries."""
        k = topic.stream.newest
        if k is None or (topic.frame is not None and topic.seq == k):
            return topic.frame
        now = self.time
        if self.faults.holding("camera_drop", now) and topic.frame is not None:
            return topic.frame  # no new message: the last one stays the newest
        t = topic.stream.capture_time(k)
        if self.faults.holding("camera_freeze", now) and topic.frame is not None:
            topic.frozen = topic.frozen or topic.frame
            topic.frame, topic.seq = topic.frozen.repeated(self._capture_number(t), t), k
            return topic.frame
        topic.frozen = None
        topic.frame, topic.seq = self._capture(t, now), k
        return topic.frame

    def current_frame(self) -> Frame | None:
        """The newest colour frame."""
        return self.newest(self.colour_topic)

    def _capture_number(self, t: float) -> int:
        return round(t * self._frame_rate)

    def _capture(self, t: float, now: float) -> Frame:
        """The camera's capture at `t`, rendered once for both topics that may carry it."""
        number = self._capture_number(t)
        frame = self._captures.get(number)
        if frame is None:
            moving = tuple(solid for solid, _ in self.crowd.solids(self.stances_at(t))) \
                if self.crowd.motions else ()
            frame = self._degraded(self.renderer.render(self.pose_at(t), number, t, moving),
                                   now)
            self._captures[number] = frame
            for old in sorted(self._captures)[:-self._captures_kept]:
                del self._captures[old]
        return frame

    def _degraded(self, frame: Frame, now: float) -> Frame:
        """The lighting and depth faults holding now, applied to a fresh frame."""
        light = self.faults.holding("lighting", now)
        if light:
            frame = frame.with_brightness(light.settings["brightness"])
        holes = self.faults.holding("depth_holes", now)
        if holes:
            frame = frame.with_holes(self._fault_rng.random(frame.depth.shape)
                                     < holes.settings["fraction"])
        return frame

    # -- faults --------------------------------------------------------------------

    def _inject_faults(self) -> None:
        for bumper, step in list(self._glitch_release.items()):
            if self.step_index >= step:
                del self._glitch_release[bumper]
                self._emit_bumper(bumper, RELEASED)
        for fault in self.faults.trigger(self.time, self.pose):
            if fault.kind == "bumper_glitch":
                bumper = fault.settings["bumper"]
                self._emit_bumper(bumper, PRESSED)
                self._glitch_release[bumper] = self.step_index + max(
                    1, round(fault.duration / self.dt))
            elif fault.kind == "odometry_jump":
                self.odometry_model.jump(*fault.settings["offset"])
            elif fault.kind == "push":
                self._push(*fault.settings["offset"])
            elif fault.kind == "obstacle":
                self._add_obstacle(fault.settings)

    def _push(self, dx: float, dy: float, dyaw: float) -> None:
        """Moved in its own frame without the wheels knowing; only as far as is free."""
        for share in (1.0, 0.5, 0.25):
            x, y = self.pose.transform(dx * share, dy * share)
            if not self.geometry.penetrates(x, y):
                self.pose = Pose2D(x, y, wrap_angle(self.pose.yaw + dyaw * share))
                return

    def _add_obstacle(self, settings: dict) -> None:
        if "position" in settings:
            x, y = settings["position"]
        else:
            x, y = self.pose.transform(settings["ahead"], 0.0)
        defaults = world_defaults().obstacle
        radius = settings.get("radius", defaults.radius)
        height = settings.get("height", defaults.height)
        obstacle = Obstacle(x, y, settings["colour"], radius, height)
        if math.hypot(x - self.pose.x, y - self.pose.y) < radius + self.radius or \
                self.world.garage.footprint(self.world.garage_pose).distance(x, y) < radius:
            return  # it would stand inside the robot or the garage: it does not appear
        self.world = replace(self.world, obstacles=(*self.world.obstacles, obstacle))
        walkers = self.geometry.walkers
        self.geometry = ContactGeometry(self.world, self.radius, self.config)
        self.geometry.walkers = walkers
        self.renderer.set_world(self.world)
        self._captures.clear()

    # Frame arrays are shared between reads of the same frame and read-only: writing into
    # one raises at once instead of corrupting what the next reader sees.
    def get_rgb_image(self) -> np.ndarray | None:
        frame = self.newest(self.colour_topic)
        return None if frame is None else frame.bgr

    def get_rgb_stamp(self) -> Stamp | None:
        self.newest(self.colour_topic)
        return self.colour_topic.stamp

    def get_point_cloud(self) -> np.ndarray | None:
        frame = self.newest(self.cloud_topic)
        return None if frame is None else frame.cloud()

    def get_point_cloud_stamp(self) -> Stamp | None:
        self.newest(self.cloud_topic)
        return self.cloud_topic.stamp

    def get_depth_image(self) -> np.ndarray | None:
        frame = self.newest(self.cloud_topic)
        return None if frame is None else frame.depth_image()

    def get_rgb_K(self) -> np.ndarray:
        return self.renderer.camera.K

    def get_depth_K(self) -> np.ndarray:
        return self.renderer.camera.K

    def register_bumper_event_cb(self, cb: Callable[[BumperEvent], None]) -> None:
        self._bumper_cbs.append(cb)

    def register_button_event_cb(self, cb: Callable[[ButtonEvent], None]) -> None:
        self._button_cbs.append(cb)

    def play_sound(self, sound_id: int = 0) -> None:
        if not 0 <= int(sound_id) <= 6:
            raise ValueError(f"sound_id must be 0..6, got {sound_id}")
        self.sounds.append((self.time, int(sound_id)))

    def is_shutting_down(self) -> bool:
        return self._shutting_down

    # -- what only a simulator offers ----------------------------------------------

    def press_button(self, button: int = 0, hold: float = 0.1) -> None:
        """Press a button now; it is released `hold` seconds later. The first press of
        button 0 starts the walkers' clock."""
        if button == 0 and self.started_at is None:
            self.started_at = self.time
        for cb in list(self._button_cbs):
            cb(ButtonEvent(button, PRESSED))
        self._button_release_at[button] = self.step_index + max(1, round(hold / self.dt))

    def shutdown(self) -> None:
        self._shutting_down = True

    @property
    def speed(self) -> float:
        return self.dynamics.linear

    def is_parked(self) -> bool:
        sim = self.config.simulator
        moving = max(abs(self.dynamics.linear),
                     abs(self.dynamics.angular) * self.radius)
        return is_parked(self.world, self.pose, moving, (c.object for c in self.contacts),
                         self.radius, sim.parked_speed, sim.back_wall_tolerance)

    def garage_offset(self):
        return garage_offset(self.world, self.pose)
