"""Random arenas of the three task variants, drawn from the task's rules alone.

Obstacles go anywhere the rules allow (at least 0.5 m from the garage, not on the robot or
each other), in front of the entrance and on its axis too. The only arenas thrown away are
those that no robot could do: unsolvable by plain geometry (robot/sim/solvability.py).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config, load_config, world_defaults
from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D, half_view_angle, wrap_angle
from franklin_bt.robot.sim.clutter_generator import ClutterDrawer
from franklin_bt.robot.sim.people_generator import PeopleDrawer
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import COLOURS, Obstacle, OdometryNoise, Room, Sensors, World


class WorldGenerator:
    """Draws worlds of one variant from a seed; the same seed gives the same worlds."""

    def __init__(self, variant: int, seed: int, config: Config | None = None,
                 clutter: tuple[int, int] | None = None, tight_room: bool = False,
                 people: tuple[int, int] | None = None) -> None:
        """`clutter`: each world gets this many distractors (at least, at most; drawn per
        world) round the same arena it has without them. `tight_room`: the room's walls
        close in on the arena (`generator.tight_room_margin`). `people`: this many
        walkers (at least, at most), in the same arena and clutter it has without them."""
        if variant not in (1, 2, 3):
            raise ValueError(f"variant must be 1, 2 or 3, got {variant}")
        self.variant = variant
        self.seed = seed
        self.clutter = clutter
        self.tight_room = tight_room
        self.people = people
        self.config = config or load_config()
        self.camera = CameraModel.from_config(self.config)
        defaults = world_defaults()
        self.shape = GarageShape(**{k: p.value for k, p in defaults.garage.items()})
        self.obstacle_defaults = defaults.obstacle
        s, o = defaults.sensors, defaults.odometry
        self.sensors = Sensors(s.depth_noise, s.depth_dropout, s.depth_max,
                               tuple(s.registration_shift), s.brightness, s.colour_jitter,
                               s.depth_model)
        self.odometry = OdometryNoise(o.scale_error, o.yaw_drift)

    def generate(self, index: int) -> World:
        return self.draw_solvable(index)[0]

    def draw_solvable(self, index: int) -> tuple[World, int]:
        """The index-th world and how many legal but unsolvable draws were thrown away
        before it."""
        rng = np.random.default_rng([self.seed, self.variant, index])
        gen = self.config.generator
        rejected = 0
        for _ in range(int(gen.attempts)):
            world = self._draw(rng, index)
            if world is None:
                continue  # not of this variant (v1: the entrance out of view)
            if is_solvable(world, self.config):
                world = self._tightened(world, index) if self.tight_room else world
                if world is not None:
                    return self._walked(self._cluttered(world, index), index), rejected
            rejected += 1
        raise RuntimeError(f"no solvable variant-{self.variant} world after {gen.attempts} draws")

    def _tightened(self, world: World, index: int) -> World | None:
        """The arena in a tight room: each wall `generator.tight_room_margin` beyond the
        outermost object's edge (robot, garage, cylinders), drawn wall by wall from a
        stream of its own, so the arena is the one the same seed gives in a wide room. Kept
        only where the robot can still reach the entrance keeping
        `generator.tight_room_clearance` from everything, and park; None when no draw of
        them leaves that."""
        gen = self.config.generator
        rng = np.random.default_rng([self.seed, self.variant, index, 2])
        robot, reach = world.robot_pose, self.config.robot.radius
        corners = self.shape.footprint(world.garage_pose).corners()
        edges = np.vstack([corners, [(robot.x - reach, robot.y - reach),
                                     (robot.x + reach, robot.y + reach)],
                           *([(o.x - o.radius, o.y - o.radius), (o.x + o.radius, o.y + o.radius)]
                             for o in world.obstacles)])
        (low_x, low_y), (high_x, high_y) = edges.min(axis=0), edges.max(axis=0)
        for _ in range(int(gen.tight_room_draws)):
            left, right, bottom, top = (float(m) for m in rng.uniform(*gen.tight_room_margin,
                                                                      size=4))
            x0, x1 = float(low_x) - left, float(high_x) + right
            y0, y1 = float(low_y) - bottom, float(high_y) + top
            room = Room(round(x1 - x0, 6), round(y1 - y0, 6), round((x0 + x1) / 2, 6),
                        round((y0 + y1) / 2, 6))
            tight = replace(world, room=room, name=f"{world.name}-tight")
            if is_solvable(tight, self.config, clearance=gen.tight_room_clearance):
                return tight
        return None

    def _cluttered(self, world: World, index: int) -> World:
        """The arena with its distractors, from a stream of their own: the arena is the one
        the same seed gives without clutter."""
        if self.clutter is None:
            return world
        rng = np.random.default_rng([self.seed, self.variant, index, 1])
        low, high = self.clutter
        cluttered, _ = ClutterDrawer(self.config).add(world, int(rng.integers(low, high + 1)),
                                                      rng)
        return replace(cluttered, name=f"{world.name}-clutter")

    def _walked(self, world: World, index: int) -> World:
        """The world with its walkers, from a stream of their own: the arena and its
        clutter are the ones the same seed gives without walkers."""
        if self.people is None:
            return world
        rng = np.random.default_rng([self.seed, self.variant, index, 3])
        low, high = self.people
        walked, _ = PeopleDrawer(self.config).add(world, int(rng.integers(low, high + 1)), rng)
        return replace(walked, name=f"{world.name}-people")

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
        # floats, not numpy's: the room's numbers go into walkers' paths and files
        xs = [robot.x, *corners[:, 0].tolist()] + [ob.x for ob in obstacles]
        ys = [robot.y, *corners[:, 1].tolist()] + [ob.y for ob in obstacles]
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
        if self.shape.footprint(garage).distance(robot.x, robot.y) < self.config.robot.radius:
            return None  # the robot would stand in the garage's wall
        return garage

    def _draw_obstacles(self, rng, world: World) -> list[Obstacle] | None:
        """Obstacles by the task's rules: some between the robot and the garage (variant
        3's definition), some close around the garage (the 0.5 m limit, in front of the
        entrance included), the rest anywhere around both."""
        gen = self.config.generator
        lo, hi = gen.v3_obstacles
        count = int(rng.integers(lo, hi + 1))
        shares = np.array([gen.obstacles_between, gen.obstacles_near_garage])
        placed: list[Obstacle] = []
        r = self.obstacle_defaults.radius
        for _ in range(count):
            for _ in range(200):
                u = float(rng.uniform())
                if u < shares[0]:
                    x, y = self._between(rng, world)
                elif u < shares.sum():
                    x, y = self._near_garage(rng, world)
                else:
                    x, y = self._anywhere(rng, world)
                if self._legal(world, placed, x, y, r):
                    colour = COLOURS[int(rng.integers(len(COLOURS)))]
                    placed.append(Obstacle(x, y, colour, r, self.obstacle_defaults.height))
                    break
            else:
                return None
        return placed

    def _between(self, rng, world: World) -> tuple[float, float]:
        """Near the straight line from the robot to the garage centre."""
        robot, garage = world.robot_pose, world.garage_pose
        f = float(rng.uniform(0.0, 1.0))
        side = float(rng.uniform(-1.0, 1.0)) * self.config.generator.between_band
        heading = math.atan2(garage.y - robot.y, garage.x - robot.x)
        return (robot.x + f * (garage.x - robot.x) - side * math.sin(heading),
                robot.y + f * (garage.y - robot.y) + side * math.cos(heading))

    def _near_garage(self, rng, world: World) -> tuple[float, float]:
        """All round the garage, from its 0.5 m limit out to `near_garage_band` beyond."""
        gen = self.config.generator
        angle = float(rng.uniform(-math.pi, math.pi))
        gap = gen.obstacle_garage_gap + self.obstacle_defaults.radius + \
            float(rng.uniform(0.0, gen.near_garage_band))
        # Out from the footprint's boundary along the drawn direction, then `gap` beyond.
        footprint = world.garage.footprint(world.garage_pose)
        c, s = math.cos(angle), math.sin(angle)
        to_edge = min(footprint.half_x / max(abs(c), 1e-9), footprint.half_y / max(abs(s), 1e-9))
        return world.garage_pose.transform((to_edge + gap) * c, (to_edge + gap) * s)

    def _anywhere(self, rng, world: World) -> tuple[float, float]:
        """Uniformly over the box around the robot and the garage, `spread` beyond both."""
        spread = self.config.generator.obstacle_spread
        xs = (world.robot_pose.x, world.garage_pose.x)
        ys = (world.robot_pose.y, world.garage_pose.y)
        return (float(rng.uniform(min(xs) - spread, max(xs) + spread)),
                float(rng.uniform(min(ys) - spread, max(ys) + spread)))

    def _legal(self, world: World, placed: list[Obstacle], x: float, y: float,
               r: float) -> bool:
        """The task's rule (0.5 m from the garage), no overlap, and a free start."""
        gen = self.config.generator
        footprint = world.garage.footprint(world.garage_pose)
        robot = world.robot_pose
        return footprint.distance(x, y) - r >= gen.obstacle_garage_gap and \
            math.hypot(x - robot.x, y - robot.y) >= gen.obstacle_robot_gap and \
            all(math.hypot(x - o.x, y - o.y) >= r + o.radius for o in placed)
