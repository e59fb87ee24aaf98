"""Random arenas of the three task variants, each checked to be solvable."""

from __future__ import annotations

import math

import cv2
import numpy as np
from franklin_bt.robot.camera_model import CameraModel
from franklin_bt.robot.world import COLOURS, Obstacle, OdometryNoise, Room, Sensors, World

from franklin_bt.config import Config, load_config, world_defaults
from franklin_bt.garage_model import GarageShape
from franklin_bt.geometry import Pose2D, half_view_angle, wrap_angle


def free_space(world: World, config: Config) -> tuple[np.ndarray, float, float, float]:
    """Cells where the robot's centre may be: (mask, x0, y0, resolution)."""
    gen = config.generator
    res = gen.grid_resolution
    clearance = config.robot.radius + gen.clearance_margin
    if world.room is not None:
        r = world.room
        x0, y0 = r.centre_x - r.size_x / 2, r.centre_y - r.size_y / 2
        w, h = r.size_x, r.size_y
    else:
        pts = [(world.robot_pose.x, world.robot_pose.y), (world.garage_pose.x, world.garage_pose.y)]
        x0 = min(p[0] for p in pts) - 2.0
        y0 = min(p[1] for p in pts) - 2.0
        w = max(p[0] for p in pts) + 2.0 - x0
        h = max(p[1] for p in pts) + 2.0 - y0
    nx, ny = math.ceil(w / res), math.ceil(h / res)
    xs = x0 + (np.arange(nx) + 0.5) * res
    ys = y0 + (np.arange(ny) + 0.5) * res
    gx, gy = np.meshgrid(xs, ys)
    blocked = np.zeros((ny, nx), dtype=bool)
    for ob in world.obstacles:
        blocked |= np.hypot(gx - ob.x, gy - ob.y) < ob.radius + clearance
    for rect in world.garage_parts().values():
        c, s = math.cos(rect.yaw), math.sin(rect.yaw)
        lx = c * (gx - rect.cx) + s * (gy - rect.cy)
        ly = -s * (gx - rect.cx) + c * (gy - rect.cy)
        dist = np.hypot(np.maximum(np.abs(lx) - rect.half_x, 0),
                        np.maximum(np.abs(ly) - rect.half_y, 0))
        blocked |= dist < clearance
    if world.room is not None:
        blocked |= (gx - x0 < clearance) | (x0 + w - gx < clearance)
        blocked |= (gy - y0 < clearance) | (y0 + h - gy < clearance)
    return ~blocked, x0, y0, res


def staging_point(world: World, distance: float) -> tuple[float, float]:
    g = world.garage
    return world.garage_pose.transform(g.outer_depth / 2 + distance, 0.0)


def is_solvable(world: World, config: Config | None = None) -> bool:
    """A collision-free way exists for the robot's disc from its start to the staging point
    in front of the entrance and on along the garage axis into the garage."""
    config = config or load_config()
    free, x0, y0, res = free_space(world, config)

    def cell(x: float, y: float) -> tuple[int, int] | None:
        i, j = int((y - y0) / res), int((x - x0) / res)
        if 0 <= i < free.shape[0] and 0 <= j < free.shape[1] and free[i, j]:
            return i, j
        return None

    start = cell(world.robot_pose.x, world.robot_pose.y)
    if start is None:
        return False
    grid = free.astype(np.uint8)
    mask = np.zeros((grid.shape[0] + 2, grid.shape[1] + 2), dtype=np.uint8)
    cv2.floodFill(grid, mask, (start[1], start[0]), 2, flags=8)
    reached = grid == 2
    g = world.garage
    sx, sy = staging_point(world, config.goals.staging_distance)
    ix, iy = g.interior_centre(world.garage_pose)
    for k in range(21):  # staging point, then along the axis to the interior centre
        f = k / 20
        c = cell(sx + f * (ix - sx), sy + f * (iy - sy))
        if c is None or not reached[c]:
            return False
    return True


class WorldGenerator:
    """Draws worlds of one variant from a seed; the same seed gives the same worlds."""

    def __init__(self, variant: int, seed: int, config: Config | None = None) -> None:
        if variant not in (1, 2, 3):
            raise ValueError(f"variant must be 1, 2 or 3, got {variant}")
        self.variant = variant
        self.seed = seed
        self.config = config or load_config()
        self.camera = CameraModel.from_config(self.config)
        defaults = world_defaults()
        self.shape = GarageShape(**{k: p.value for k, p in defaults.garage.items()})
        self.obstacle_defaults = defaults.obstacle
        s, o = defaults.sensors, defaults.odometry
        self.sensors = Sensors(s.depth_noise, s.depth_dropout, s.depth_max,
                               tuple(s.registration_shift), s.brightness, s.colour_jitter)
        self.odometry = OdometryNoise(o.scale_error, o.yaw_drift)

    def generate(self, index: int) -> World:
        rng = np.random.default_rng([self.seed, self.variant, index])
        gen = self.config.generator
        for _ in range(int(gen.attempts)):
            world = self._draw(rng, index)
            if world is not None and is_solvable(world, self.config):
                return world
        raise RuntimeError(f"no solvable variant-{self.variant} world after {gen.attempts} draws")

    def _draw(self, rng: np.random.Generator, index: int) -> World | None:
        robot = Pose2D(0.0, 0.0, float(rng.uniform(-math.pi, math.pi)))
        garage = self._draw_v1_garage(rng, robot) if self.variant == 1 else \
            self._draw_around_garage(rng, robot)
        if garage is None:
            return None
        world = self._world(robot, garage, (), index)
        if self.variant == 3:
            obstacles = self._draw_obstacles(rng, world)
            if obstacles is None:
                return None
            world = self._world(robot, garage, obstacles, index)
        return world

    def _world(self, robot: Pose2D, garage: Pose2D, obstacles, index: int) -> World:
        """The world as its file will say it: values rounded as written (1 um, 1 udeg)."""
        garage = Pose2D(round(garage.x, 6), round(garage.y, 6),
                        math.radians(round(math.degrees(garage.yaw), 6)))
        robot = Pose2D(robot.x, robot.y, math.radians(round(math.degrees(robot.yaw), 6)))
        obstacles = [Obstacle(round(o.x, 6), round(o.y, 6), o.colour, o.radius, o.height)
                     for o in obstacles]
        margin = self.config.generator.room_margin
        corners = self.shape.footprint(garage).corners()
        xs = [robot.x, *corners[:, 0]] + [ob.x for ob in obstacles]
        ys = [robot.y, *corners[:, 1]] + [ob.y for ob in obstacles]
        room = Room(round(max(xs) - min(xs) + 2 * margin, 6),
                    round(max(ys) - min(ys) + 2 * margin, 6),
                    round((max(xs) + min(xs)) / 2, 6), round((max(ys) + min(ys)) / 2, 6))
        seed = (self.seed * 1000 + index) % 2**31
        return World(robot_pose=robot, garage_pose=garage, garage=self.shape,
                     obstacles=tuple(obstacles), room=room, sensors=self.sensors,
                     odometry=self.odometry, seed=seed,
                     name=f"variant{self.variant}-seed{self.seed}-{index:03d}",
                     source=f"<generated v{self.variant}>")

    def _draw_v1_garage(self, rng, robot: Pose2D) -> Pose2D | None:
        gen = self.config.generator
        cam = self.camera
        half_fov = half_view_angle(cam)
        distance = float(rng.uniform(*gen.v1_distance))
        bearing = robot.yaw + float(rng.uniform(-half_fov, half_fov))
        ex, ey = robot.x + distance * math.cos(bearing), robot.y + distance * math.sin(bearing)
        facing = math.atan2(robot.y - ey, robot.x - ex) + math.radians(
            float(rng.uniform(-gen.v1_facing, gen.v1_facing)))
        d2 = self.shape.outer_depth / 2
        garage = Pose2D(ex - d2 * math.cos(facing), ey - d2 * math.sin(facing), wrap_angle(facing))
        # Both pillars, top to bottom, inside the first camera view.
        for px, py in self.shape.pillar_centres(garage):
            pts = np.array([[px, py, 0.0], [px, py, self.shape.height]])
            rel = np.array([(*robot.inverse_transform(x, y), z) for x, y, z in pts])
            uv = cam.project(cam.robot_to_optical(rel))
            m = gen.v1_image_margin
            if not np.all(np.isfinite(uv)) or np.any(uv[:, 0] < m) or \
                    np.any(uv[:, 0] > cam.width - m) or np.any(uv[:, 1] > cam.height - m):
                return None
        return garage

    def _draw_around_garage(self, rng, robot: Pose2D) -> Pose2D | None:
        distance = float(rng.uniform(*self.config.generator.v2_distance))
        bearing = float(rng.uniform(-math.pi, math.pi))
        garage = Pose2D(robot.x + distance * math.cos(bearing),
                        robot.y + distance * math.sin(bearing),
                        float(rng.uniform(-math.pi, math.pi)))
        if self.shape.footprint(garage).distance(robot.x, robot.y) < \
                self.config.robot.radius + 0.15:
            return None
        return garage

    def _draw_obstacles(self, rng, world: World) -> list[Obstacle] | None:
        gen = self.config.generator
        lo, hi = gen.v3_obstacles
        count = int(rng.integers(lo, hi + 1))
        on_route = max(1, round(count * gen.obstacles_on_route))
        robot = world.robot_pose
        sx, sy = staging_point(world, self.config.goals.staging_distance)
        footprint = world.garage.footprint(world.garage_pose)
        placed: list[Obstacle] = []
        r = self.obstacle_defaults.radius
        for k in range(count):
            for _ in range(200):
                if k < on_route:
                    f = float(rng.uniform(0.25, 0.8))
                    side = float(rng.uniform(-gen.route_band, gen.route_band))
                    heading = math.atan2(sy - robot.y, sx - robot.x)
                    x = robot.x + f * (sx - robot.x) - side * math.sin(heading)
                    y = robot.y + f * (sy - robot.y) + side * math.cos(heading)
                else:
                    span = max(abs(sx - robot.x), abs(sy - robot.y)) + 1.0
                    x = float(rng.uniform(min(robot.x, sx) - 1.0, min(robot.x, sx) + span))
                    y = float(rng.uniform(min(robot.y, sy) - 1.0, min(robot.y, sy) + span))
                if footprint.distance(x, y) - r < gen.obstacle_garage_gap:
                    continue
                if math.hypot(x - robot.x, y - robot.y) < gen.obstacle_robot_gap:
                    continue
                if any(math.hypot(x - o.x, y - o.y) < gen.obstacle_spacing for o in placed):
                    continue
                colour = COLOURS[int(rng.integers(len(COLOURS)))]
                placed.append(Obstacle(x, y, colour, r, self.obstacle_defaults.height))
                break
            else:
                return None
        return placed
