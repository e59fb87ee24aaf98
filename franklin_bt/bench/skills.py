"""Figures of the skills library: perception time and accuracy, the garage alignment's
accuracy and cost, planning time and the speed-up over the same A* run as plain Python.
Printed by `franklin perf skills`."""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.robot.sim.generator import WorldGenerator
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.robot.sim.world import World
from franklin_bt.skills.danger_zone import DangerZone
from franklin_bt.skills.garage_alignment import align_to_walls
from franklin_bt.skills.goals import staging_point
from franklin_bt.skills.mapping import Landmark, WorldMap
from franklin_bt.skills.obstacle_layer import ObstacleLayer
from franklin_bt.skills.perception import Perception
from franklin_bt.skills.planning import HEURISTICS, astar_cells, plan_on_grid, proximity_penalty
from franklin_bt.skills.pose_history import PoseHistory
from franklin_bt.skills.unseen_motion import UnseenMotion
from franklin_bt.skills.viewed_area import ViewedArea


@dataclass
class AccuracyFigures:
    views: int
    errors: dict[str, list[float]]  # by range band
    times_ms: list[float]
    stop_check_ms: list[float]  # the emergency stop's corridor check at top speed
    view_mark_ms: list[float]  # the viewed area's update with one frame
    view_check_ms: list[float]  # the navigator's check for unviewed ground ahead
    motion_check_ms: list[float]  # the unseen-motion check of one frame against the last
    layer_update_ms: list[float]  # the obstacle layer's update with one frame's cloud


def random_view(world: World, rng: np.random.Generator, sim: SimulatedTurtlebot) -> Pose2D | None:
    """A free robot pose looking roughly at the garage, 0.7-3.5 m from it."""
    g = world.garage_pose
    for _ in range(50):
        d = float(rng.uniform(0.7, 3.5))
        bearing = float(rng.uniform(-math.pi, math.pi))
        x, y = g.x + d * math.cos(bearing), g.y + d * math.sin(bearing)
        if world.room is not None and not world.room.contains_disc(x, y, 0.2):
            continue
        if sim.geometry.touches(x, y, 0.01):
            continue
        yaw = math.atan2(g.y - y, g.x - x) + float(rng.uniform(-0.4, 0.4))
        return Pose2D(x, y, yaw)
    return None


def perception_accuracy(config: Config, views: int, seed: int) -> AccuracyFigures:
    perception = Perception(config)
    zone = DangerZone(config, perception.camera)
    stop_times: list[float] = []
    generator = WorldGenerator(3, seed, config)
    rng = np.random.default_rng(seed)
    errors: dict[str, list[float]] = {"<= 2 m": [], "2-3.5 m": []}
    times: list[float] = []
    mark_times: list[float] = []
    check_times: list[float] = []
    motion_times: list[float] = []
    layer_times: list[float] = []
    unseen = UnseenMotion(config, perception.camera)
    history = PoseHistory(config.estimation.pose_history)
    done = 0
    index = 0
    while done < views:
        world = generator.generate(index)
        index += 1
        sim = SimulatedTurtlebot(world, config)
        layer = ObstacleLayer(config, perception.camera)  # one per world, as per mission
        truth = [("violet", *p) for p in world.garage.pillar_centres(world.garage_pose)]
        truth += [(o.colour, o.x, o.y) for o in world.obstacles]
        for _ in range(10):
            pose = random_view(world, rng, sim)
            if pose is None:
                continue
            frame = sim.renderer.render(pose, done + 1)
            t0 = time.perf_counter()
            detections = perception.detect(frame.bgr, frame.cloud())
            times.append(1000 * (time.perf_counter() - t0))
            t0 = time.perf_counter()
            zone.check(frame.cloud(), config.robot.max_linear_speed)
            stop_times.append(1000 * (time.perf_counter() - t0))
            viewed = ViewedArea(config)  # a fresh one per world view, as at a start
            t0 = time.perf_counter()
            viewed.add_view(pose, [pose.transform(p.x, p.y) for p in detections.obstacles
                                   if p.placed])
            mark_times.append(1000 * (time.perf_counter() - t0))
            along = np.linspace(0.0, 1.5, 151)
            ahead = np.column_stack((pose.x + along * math.cos(pose.yaw),
                                     pose.y + along * math.sin(pose.yaw)))
            t0 = time.perf_counter()
            viewed.first_unviewed(ahead, pose)
            check_times.append(1000 * (time.perf_counter() - t0))
            captured = 0.1 * (done + 1)  # one view a tick, as Perceive sees them
            history.add(captured, pose)
            bands = perception.colour_bands(frame.bgr)  # timed within perception's figure
            t0 = time.perf_counter()
            unseen.check(bands, captured, history)
            motion_times.append(1000 * (time.perf_counter() - t0))
            t0 = time.perf_counter()
            layer.add_view(frame.cloud(), pose, float(done))
            layer_times.append(1000 * (time.perf_counter() - t0))
            done += 1
            found = [("violet", p) for p in detections.pillars] + \
                [(p.colour, p) for p in detections.obstacles]
            for colour, p in found:
                if not p.placed:
                    continue
                x, y = pose.transform(p.x, p.y)
                same = [(math.hypot(x - tx, y - ty), tx, ty) for c, tx, ty in truth
                        if c == colour]
                if not same:
                    continue
                err, tx, ty = min(same)
                if err > 0.3:  # not this object: a mismatch, not an error to measure
                    continue
                rng_m = math.hypot(*pose.inverse_transform(tx, ty))
                if rng_m <= 2.0:
                    errors["<= 2 m"].append(err)
                elif rng_m <= 3.5:
                    errors["2-3.5 m"].append(err)
            if done >= views:
                break
    return AccuracyFigures(done, errors, times, stop_times, mark_times, check_times,
                           motion_times, layer_times)


@dataclass
class AlignmentFigures:
    views: int
    before_cm: list[float]  # the estimate's error handed to the alignment
    after_cm: list[float]
    after_deg: list[float]
    times_ms: list[float]


def alignment_figures(config: Config, views: int, seed: int) -> AlignmentFigures:
    """In front of the entrance, 0.45-1.2 m from the garage centre, an estimate off by up
    to 6 cm and 5 deg (a slip or a push the odometry missed): one frame's alignment."""
    g = config.garage_model
    perception = Perception(config)
    generator = WorldGenerator(1, seed, config)
    rng = np.random.default_rng(seed)
    figures = AlignmentFigures(0, [], [], [], [])
    for index in range(views):
        world = generator.generate(index)
        sim = SimulatedTurtlebot(world, config)
        truth = world.garage_pose
        x, y = truth.transform(float(rng.uniform(0.45, 1.2)), float(rng.uniform(-0.04, 0.04)))
        pose = Pose2D(x, y, wrap_angle(truth.yaw + math.pi + float(rng.normal(0, 0.05))))
        frame = sim.renderer.render(pose, index + 1)
        _, points = perception.detect(frame.bgr, frame.cloud()).placed_in(pose)
        off = rng.uniform(-1, 1, 3) * (0.06, 0.06, math.radians(5))
        start = truth.compose(Pose2D(*off))
        t0 = time.perf_counter()
        aligned = align_to_walls(start, g.pillar_sigma[0], math.radians(g.pillar_sigma[1]),
                                 points, world.garage, g.align_gate, g.align_face_sigma,
                                 int(g.align_min_points), int(g.align_iterations))
        figures.times_ms.append(1000 * (time.perf_counter() - t0))
        if aligned is None:
            continue
        figures.views += 1
        figures.before_cm.append(100 * math.hypot(off[0], off[1]))
        figures.after_cm.append(100 * math.hypot(aligned.pose.x - truth.x,
                                                 aligned.pose.y - truth.y))
        figures.after_deg.append(abs(math.degrees(wrap_angle(aligned.pose.yaw - truth.yaw))))
    return figures


def planning_maps(config: Config, count: int, seed: int):
    """5 x 5 m, 1 cm maps of variant-3 worlds: start at the robot, goal at the staging
    point, obstacles and garage as the mission's map would hold them."""
    generator = WorldGenerator(3, seed, config)
    for i in range(count):
        world = generator.generate(i)
        wm = WorldMap(config, world.garage)
        wm.obstacles = [Landmark(o.colour, o.x, o.y) for o in world.obstacles]
        goal = staging_point(world.garage_pose, world.garage, config)
        cx = (world.robot_pose.x + world.garage_pose.x) / 2
        cy = (world.robot_pose.y + world.garage_pose.y) / 2
        corners = tuple((cx + sx * 2.5, cy + sy * 2.5) for sx in (-1, 1) for sy in (-1, 1))
        grid = wm.grid(world.robot_pose, world.garage_pose, extra_points=(goal, *corners))
        # The 5 x 5 m window centred between robot and garage.
        half = round(2.5 / grid.resolution)
        ci, cj = grid.cell(cx, cy)
        i0, j0 = ci - half, cj - half
        free = grid.free[i0:ci + half, j0:cj + half]
        start = grid.cell(world.robot_pose.x, world.robot_pose.y)
        target = grid.cell(*goal)
        yield free, (start[0] - i0, start[1] - j0), (target[0] - i0, target[1] - j0)


def planning_figures(config: Config, count: int, reference_count: int, seed: int):
    p = config.planning
    maps = list(planning_maps(config, count, seed))
    plan_on_grid(*maps[0], p.heuristic)  # compile (or load the cached machine code) first
    fast, slow, penalties, found = [], [], [], 0
    for k, (free, start, goal) in enumerate(maps):
        t0 = time.perf_counter()
        penalty = proximity_penalty(free, config.mapping.resolution, p.comfort_distance,
                                    p.proximity_cost)
        penalties.append(1000 * (time.perf_counter() - t0))
        t0 = time.perf_counter()
        cells, _ = plan_on_grid(free, start, goal, p.heuristic, penalty)
        fast.append(1000 * (time.perf_counter() - t0))
        found += cells is not None
        if k < reference_count:
            t0 = time.perf_counter()
            astar_cells.py_func(free, penalty, start[0], start[1], goal[0], goal[1],
                                HEURISTICS[p.heuristic])
            slow.append(1000 * (time.perf_counter() - t0))
    ratio = statistics.median(slow) / statistics.median(fast[:reference_count])
    return fast, slow, penalties, found, ratio, maps[0][0].shape
