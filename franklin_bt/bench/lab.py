"""Figures of the lab robot's timing: missions through the lab adapter and a robolab that
behaves like the real one (`robot.robolab_fake`), and what sensor latency costs the map.

Printed by `franklin perf lab` and `franklin perf latency`. The missions run on the
fake's ROS time, which also runs while the program computes: a slow tick is late there
as it is on the robot, and the watchdog trips on it.
"""

from __future__ import annotations

import math
import statistics
import time
from collections import Counter
from dataclasses import dataclass, field

import numpy as np
import py_trees
from py_trees.common import Access

from franklin_bt.behaviours.sensing import Localise, Perceive
from franklin_bt.bench.runs import percentile, rounded
from franklin_bt.bt import blackboard
from franklin_bt.bt.runner import MissionRunner
from franklin_bt.bt.tree_file import load_tree
from franklin_bt.bt.tree_paths import resolve_tree
from franklin_bt.core.config import Config
from franklin_bt.core.lazy_jit import compiled_signatures, declared_signatures
from franklin_bt.robot import ros_messages
from franklin_bt.robot.lab import LabTurtlebot
from franklin_bt.robot.sim.generator import WorldGenerator
from franklin_bt.robot.sim.robolab_fake import FakeRobolab
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.robot.sim.world import parse_world_text


@dataclass
class LabFigures:
    tick_s: list[float] = field(default_factory=list)  # the program's own time a tick
    cloud_convert_ms: list[float] = field(default_factory=list)  # the adapter's, 480x640
    robolab_convert_ms: list[float] = field(default_factory=list)  # the library's own
    watchdog_trips: int = 0
    frames_processed: int = 0
    frames_processed_twice: int = 0
    sim_time_s: float = 0.0
    outcomes: Counter = field(default_factory=Counter)
    slowest: list[tuple[float, str]] = field(default_factory=list)  # per mission
    cold: bool = False  # run with an empty numba cache (perf lab --cold)
    compiled_in_ticks: list[str] = field(default_factory=list)  # kernel signatures

    def as_json(self) -> dict:
        return {"cold": self.cold,
                "tick_median_s": rounded(statistics.median(self.tick_s)),
                "tick_p99_s": rounded(percentile(self.tick_s, 0.99)),
                "slowest_tick_s": rounded(max(self.tick_s)),
                "ticks": len(self.tick_s),
                "cloud_convert_ms": rounded(statistics.median(self.cloud_convert_ms)),
                "robolab_cloud_convert_ms": rounded(statistics.median(self.robolab_convert_ms)),
                "watchdog_trips": self.watchdog_trips,
                "kernels_compiled_in_ticks": self.compiled_in_ticks,
                "frames_processed": self.frames_processed,
                "frames_processed_twice": self.frames_processed_twice,
                "sim_time_s": round(self.sim_time_s, 1),
                "outcomes": dict(self.outcomes),
                "slowest_ticks": [[round(s, 4), leaf] for s, leaf in
                                  sorted(self.slowest, reverse=True)[:5]]}


def conversion_times(config: Config, figures: LabFigures, repeats: int,
                     robolab_repeats: int) -> None:
    """One simulated 480x640 cloud as the driver sends it, read by the adapter (numpy) and
    by the library's own per-point conversion, in the same process."""
    sim = SimulatedTurtlebot(WorldGenerator(3, 1, config).generate(0), config)
    while sim.get_point_cloud() is None:
        sim.advance(0.05)
    msg = ros_messages.cloud_message(np.asarray(sim.get_point_cloud()), 0.0, 1)
    for _ in range(repeats):
        t0 = time.perf_counter()
        ros_messages.cloud_array(msg)
        figures.cloud_convert_ms.append(1000.0 * (time.perf_counter() - t0))
    for _ in range(robolab_repeats):
        t0 = time.perf_counter()
        ros_messages.robolab_cloud(msg)
        figures.robolab_convert_ms.append(1000.0 * (time.perf_counter() - t0))


def lab_missions(config: Config, tree_name: str, seconds: float, seed: int,
                 figures: LabFigures) -> None:
    """Variant-3 missions through the adapter, whole ones, one after another, until
    `seconds` of the fake's ROS time have passed."""
    generator = WorldGenerator(3, seed, config)
    index = 0
    while figures.sim_time_s < seconds:
        world = generator.generate(index)
        index += 1
        sim = SimulatedTurtlebot(world, config)
        fake = FakeRobolab(config, sim, charge_compute=True)
        tree = load_tree(resolve_tree(tree_name), config)
        lab = LabTurtlebot(config, module=fake)
        try:
            watch = MissionWatch(lab, fake, sim, config, tree)
            runner = MissionRunner(tree, lab, config, out=None, before_tick=watch.before,
                                   after_tick=watch.after, warm_up_first=True)
            outcome = runner.run()
        finally:
            lab.close()
        figures.tick_s.extend(watch.tick_s)
        figures.slowest.extend(watch.slowest)
        figures.frames_processed += sum(watch.processed.values())
        figures.frames_processed_twice += sum(n - 1 for n in watch.processed.values() if n > 1)
        figures.watchdog_trips += lab.watchdog.trips
        figures.sim_time_s += outcome.sim_time_s
        figures.outcomes[outcome.reason] += 1
    figures.compiled_in_ticks = undeclared_signatures()


def undeclared_signatures() -> list[str]:
    """Kernel signatures compiled beyond those the warm-up compiles: the runner waited for
    the warm-up, so each of these was compiled inside a tick."""
    declared, compiled = declared_signatures(), compiled_signatures()
    return sorted(f"{name}{signature}" for name, signatures in declared.items()
                  for signature in compiled.get(name, set()) - signatures)


class MissionWatch:
    """Times each tick, presses the start button, and counts the colour frames perception
    processes, by their stamps. A tick's time is the program's own: the fake's building of
    the messages it reads and the simulator's rendering of them, done inside the tick as
    the adapter asks for them, are the robot's drivers' work on the real robot, in other
    processes, and are left out (as the fake's ROS time leaves them out)."""

    def __init__(self, lab: LabTurtlebot, fake: FakeRobolab, sim: SimulatedTurtlebot,
                 config: Config, tree) -> None:
        self.lab, self.fake, self.sim, self.tree = lab, fake, sim, tree
        self.button_delay = config.simulator.button_delay
        self.press_at: float | None = None  # after the first tick, as in a simulated run
        self.pressed = False
        self.tick_s: list[float] = []
        self.processed: Counter = Counter()
        self.slowest: list[tuple[float, str]] = []  # the three slowest ticks, and their leaf
        self._started = 0.0
        self._fakes_own = 0.0  # the fake's own work at the tick's start
        self._wrapped = False

    def before(self, now: float) -> None:
        if not self._wrapped:  # after setup: the leaves have their perception now
            self._wrap_perception()
        if self.press_at is None:
            self.press_at = now + self.button_delay
        if not self.pressed and now >= self.press_at:
            self.pressed = True
            self.sim.press_button(0)
        self._fakes_own = self.fake.own_seconds
        self._started = time.perf_counter()

    def after(self, tick: int, now: float, active: str, board: dict) -> None:
        spent = time.perf_counter() - self._started - (self.fake.own_seconds - self._fakes_own)
        self.tick_s.append(spent)
        self.slowest = sorted((*self.slowest, (spent, active)), reverse=True)[:3]

    def _wrap_perception(self) -> None:
        self._wrapped = True
        for node in self.tree.root.iterate():
            if isinstance(node, Perceive):
                detect = node.perception.detect

                def counted(*args, _detect=detect, **kwargs):
                    self.processed[self.lab.get_rgb_stamp()] += 1
                    return _detect(*args, **kwargs)

                node.perception.detect = counted


# -- what latency costs the map -------------------------------------------------------

TURNING_WORLD = """
version: 1
robot: {{pose: [0, 0, {start_deg}]}}
garage: {{pose: [-3.0, 0.0, 0]}}
obstacles:
  - {{position: [{distance}, 0.0], colour: red}}
sensors: {{depth_model: ideal, depth_noise: 0.0, depth_dropout: 0.0, registration_shift: [0, 0]}}
odometry: {{scale_error: 0.0, yaw_drift: 0.0}}
"""


@dataclass
class MapError:
    compensated: bool
    paired: bool  # colour and cloud from one capture, equally late
    views: int  # frames in which the obstacle was seen whole
    placed: int  # of them, those that placed it
    landmarks: int  # red landmarks in the map at the end
    error_m: float | None  # the nearest red landmark's distance from the truth


def map_error_turning(config: Config, compensated: bool, *, distance: float,
                      turn_rate: float, cloud_latency: float, seconds: float,
                      start_deg: float, paired: bool = False) -> MapError:
    """A robot turning in place at `turn_rate` past an obstacle `distance` away, starting
    `start_deg` from facing it, with the cloud `cloud_latency` late: how far from the
    truth the map puts it. `paired`: the colour frame is the cloud's own capture and as
    late (what is left is the error of placing a view from the pose of the present)."""
    values = {"perception.latency_compensation": compensated,
              "simulator.cloud_latency": cloud_latency}
    if paired:
        values.update({"simulator.colour_latency": cloud_latency,
                       "simulator.colour_latency_jitter": 0.0,
                       "simulator.cloud_latency_jitter": 0.0,
                       "camera.cloud_rate": config.camera.frame_rate})
    settings = config.with_values(values)
    world = parse_world_text(TURNING_WORLD.format(start_deg=start_deg, distance=distance),
                             "<turning past an obstacle>")
    sim = SimulatedTurtlebot(world, settings)
    board = blackboard.reset()
    perceive = Perceive("Perceive")
    root = py_trees.composites.Sequence("Sense", memory=False,
                                        children=[Localise("Localise"), perceive])
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(robot=sim, clock=sim.clock, config=settings)
    reader = py_trees.blackboard.Client(name="map error")
    for key in ("detections", "detections_time", "map"):
        reader.register_key(key=key, access=Access.READ)
    period = 1.0 / settings.runner.tick_rate
    views = placed = 0
    last_seen = None
    while sim.time < seconds:
        turning = sim.time > 0.5  # a still start: the filter and the first frames settle
        sim.cmd_velocity(0.0, turn_rate if turning else 0.0)
        board.cmd_sent = (0.0, turn_rate if turning else 0.0)
        sim.clock.sleep(period)
        tree.tick()
        if reader.detections_time == last_seen or not turning:
            continue
        last_seen = reader.detections_time
        whole = [o for o in reader.detections.obstacles if o.whole]
        views += bool(whole)
        placed += any(o.placed for o in whole)
    truth = world.obstacles[0]
    reds = [lm for lm in reader.map.obstacles if lm.colour == "red"]
    errors = [math.hypot(*(np.subtract(world.robot_pose.transform(lm.x, lm.y),
                                       (truth.x, truth.y)))) for lm in reds]
    return MapError(compensated, paired, views, placed, len(reds),
                    min(errors) if errors else None)
