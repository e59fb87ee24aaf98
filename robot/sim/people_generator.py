"""Walkers for a generated arena: classmates who cross it and who stop to watch.

A crossing walker crosses the straight line from the robot's start to the garage's
entrance, about square to it, somewhere along its length; some walk back and forth until
the run ends. A watcher walks up to the garage from the room's far side and stops beside
the entrance for good. Legs and clothes are drawn from the clutter's people (jeans
mostly, the task's blue among them on purpose). Nothing here knows the mission: a crowd
is kept only when every path keeps out of the garage and the robot's start, and the
arena stays solvable by plain geometry with the walkers who stay standing in it.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from franklin_bt.core.config import Config, world_defaults
from franklin_bt.robot.sim.people import Walker, path_fault
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import World


class PeopleDrawer:
    def __init__(self, config: Config) -> None:
        self.config = config
        self.p = config.people_generator
        self.defaults = {name: param.value for name, param in world_defaults().people.items()}

    def add(self, world: World, count: int, rng: np.random.Generator) -> tuple[World, int]:
        """The world with `count` walkers, and how many whole crowds were thrown away first
        for making it unsolvable."""
        if world.room is None:
            raise ValueError("walkers keep inside a room's walls: the world has no room")
        for attempt in range(int(self.p.attempts)):
            people = [w for w in (self._walker(world, rng) for _ in range(count)) if w]
            crowded = replace(world, people=tuple(people))
            if len(people) == count and is_solvable(crowded, self.config):
                return crowded, attempt
        raise RuntimeError(f"no solvable crowd of {count} walkers in {world.name} after "
                           f"{self.p.attempts} draws")

    def _walker(self, world: World, rng: np.random.Generator) -> Walker | None:
        """A walker whose whole path lies inside the room; where `attempts` draws all
        reach past its walls (a tight room), up to as many more cut short at them."""
        watcher = float(rng.uniform()) < self.p.watcher_share
        settings = self._settings(rng, watcher)
        for cut in [False] * int(self.p.attempts) + [True] * int(self.p.attempts):
            ends = self._watch_path(world, rng) if watcher else self._cross_path(world, rng)
            path = self._inside(world, *ends, cut)
            if path is None:
                continue
            walker = Walker(path=path, waits=(0.0,) * len(path), **settings)
            if self._legal(world, walker):
                return walker
        return None

    def _settings(self, rng: np.random.Generator, watcher: bool) -> dict:
        p, people = self.p, self.config.clutter_generator

        def pick(names) -> str:
            return str(names[int(rng.integers(len(names)))])

        s = dict(self.defaults)
        s["speed"] = round(float(rng.uniform(*p.speed)), 3)
        s["start"] = round(float(rng.uniform(*p.start)), 2)
        s["repeat"] = not watcher and float(rng.uniform()) < p.repeat_share
        s["legs"], s["body"] = pick(people.person_legs), pick(people.person_bodies)
        return s

    def _cross_path(self, world: World, rng: np.random.Generator):
        p = self.p
        rx, ry = world.robot_pose.x, world.robot_pose.y
        ex, ey = world.garage.entrance_centre(world.garage_pose)
        at = float(rng.uniform(*p.cross_at))
        cx, cy = rx + at * (ex - rx), ry + at * (ey - ry)
        across = math.atan2(ey - ry, ex - rx) + math.pi / 2 + math.radians(
            float(rng.uniform(-p.cross_angle, p.cross_angle)))
        if float(rng.uniform()) < 0.5:
            across += math.pi  # from either side
        back, ahead = (float(r) for r in rng.uniform(*p.cross_reach, size=2))
        return ((cx - back * math.cos(across), cy - back * math.sin(across)),
                (cx + ahead * math.cos(across), cy + ahead * math.sin(across)))

    def _watch_path(self, world: World, rng: np.random.Generator):
        p, g = self.p, world.garage_pose
        side = math.radians(float(rng.uniform(*p.watch_side))) * (1 if rng.uniform() < 0.5
                                                                  else -1)
        ex, ey = world.garage.entrance_centre(g)
        distance = float(rng.uniform(*p.watch_distance))
        stop = (ex + distance * math.cos(g.yaw + side), ey + distance * math.sin(g.yaw + side))
        away = float(rng.uniform(-math.pi, math.pi))
        walk = float(rng.uniform(*p.watch_walk))
        begin = (stop[0] + walk * math.cos(away), stop[1] + walk * math.sin(away))
        return begin, stop

    def _inside(self, world: World, a, b, cut: bool):
        """The path from a to b, rounded as a file writes it, inside the room's walls less
        `wall_gap`: None where an end lies beyond them, or with `cut`, the part inside
        (None where less than `min_path` is)."""
        r, gap = world.room, self.p.wall_gap
        low = (r.centre_x - r.size_x / 2 + gap, r.centre_y - r.size_y / 2 + gap)
        high = (r.centre_x + r.size_x / 2 - gap, r.centre_y + r.size_y / 2 - gap)
        start, end = 0.0, 1.0  # the share of a -> b inside, clipped axis by axis
        for k in (0, 1):
            step = b[k] - a[k]
            for bound, outward in ((low[k], -1.0), (high[k], 1.0)):
                if abs(step) < 1e-12:
                    if outward * (a[k] - bound) > 0:
                        return None
                    continue
                t = (bound - a[k]) / step
                if outward * step > 0:
                    end = min(end, t)
                else:
                    start = max(start, t)
        if (start > 0.0 or end < 1.0) and not cut:
            return None
        if (end - start) * math.dist(a, b) < self.p.min_path:
            return None
        return tuple((round(a[0] + (b[0] - a[0]) * t, 3), round(a[1] + (b[1] - a[1]) * t, 3))
                     for t in (start, end))

    def _legal(self, world: World, walker: Walker) -> bool:
        return path_fault(walker, world.garage.footprint(world.garage_pose), world.robot_pose,
                          self.config.robot.radius) is None
