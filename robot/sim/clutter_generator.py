"""A cluttered lab around a generated arena: distractors drawn from what real frames show.

Most items stand outside the room's walls, seen over them, or inside at the edge; tapes
lie on the floor inside. Colours are drawn from each kind's list, the task's own red,
green, blue and yellow among them on purpose. The day's light (colour temperature, a
floor gradient) is drawn too. Nothing here knows the mission: a clutter is kept only
when the arena stays solvable by plain geometry with the items' bodies in it.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from franklin_bt.core.config import Config, world_defaults
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.clutter import ClutterItem
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import Light, World


class ClutterDrawer:
    def __init__(self, config: Config) -> None:
        self.config = config
        self.p = config.clutter_generator
        self.defaults = world_defaults().clutter
        weights = np.array(self.p.kind_weights, dtype=float)
        self.weights = weights / weights.sum()

    def add(self, world: World, count: int, rng: np.random.Generator) -> tuple[World, int]:
        """The world with `count` items and the day's light, and how many whole clutters
        were thrown away first for making it unsolvable."""
        if world.room is None:
            raise ValueError("clutter is placed round a room's walls: the world has no room")
        light = self._light(rng)
        for attempt in range(int(self.p.attempts)):
            items: list[ClutterItem] = []
            for _ in range(count):
                item = self._item(world, items, rng)
                if item is not None:
                    items.append(item)
            cluttered = replace(world, clutter=tuple(items), light=light)
            if len(items) == count and is_solvable(cluttered, self.config):
                return cluttered, attempt
        raise RuntimeError(f"no solvable clutter of {count} items round {world.name} after "
                           f"{self.p.attempts} draws")

    def _light(self, rng: np.random.Generator) -> Light:
        return Light(colour_temperature=round(float(rng.uniform(*self.p.colour_temperature)), 1),
                     gradient=round(float(rng.uniform(*self.p.gradient)), 4),
                     gradient_direction=math.radians(round(float(rng.uniform(-180, 180)), 3)))

    def _item(self, world: World, placed: list[ClutterItem],
              rng: np.random.Generator) -> ClutterItem | None:
        kind = str(rng.choice(self.p.kinds, p=self.weights))
        settings = self._settings(kind, rng)
        for _ in range(int(self.p.attempts)):
            pose = self._tape_pose(world, rng) if kind == "tape" else self._pose(world, rng)
            item = ClutterItem(kind, pose, settings)
            if self._legal(world, placed, item):
                return item
        return None

    def _settings(self, kind: str, rng: np.random.Generator) -> dict:
        p = self.p
        s = {name: param.value for name, param in getattr(self.defaults, kind).items()}

        def pick(names) -> str:
            return str(names[int(rng.integers(len(names)))])

        if kind == "chair":
            s["colour"] = pick(p.chair_colours)
        elif kind == "table":
            s["edge"] = pick(p.table_edges)
        elif kind == "person":
            s["legs"], s["colour"] = pick(p.person_legs), pick(p.person_bodies)
        elif kind == "tape":
            s["colour"] = pick(p.tape_colours)
            s["length"] = round(float(rng.uniform(*p.tape_length)), 3)
        elif kind == "box":
            s["colour"] = pick(p.box_colours)
            low, high = np.array(p.box_size[:3]), np.array(p.box_size[3:])
            s["size"] = [round(float(v), 3) for v in rng.uniform(low, high)]
        return s

    def _pose(self, world: World, rng: np.random.Generator) -> Pose2D:
        """Beyond a wall (outside_band) or inside along it (edge_band), facing the room."""
        room = world.room
        hx, hy = room.size_x / 2, room.size_y / 2
        wall = int(rng.integers(4))  # +x, -x, +y, -y
        along = float(rng.uniform(-1.0, 1.0))
        if rng.uniform() < self.p.outside_share:
            depth = float(rng.uniform(*self.p.outside_band))
        else:
            depth = -float(rng.uniform(0.0, self.p.edge_band))
        if wall < 2:
            sign = 1.0 if wall == 0 else -1.0
            x, y = room.centre_x + sign * (hx + depth), room.centre_y + along * hy
        else:
            sign = 1.0 if wall == 2 else -1.0
            x, y = room.centre_x + along * hx, room.centre_y + sign * (hy + depth)
        facing = math.atan2(room.centre_y - y, room.centre_x - x) + float(rng.uniform(-0.6, 0.6))
        return Pose2D(round(x, 6), round(y, 6), math.radians(round(math.degrees(facing), 6)))

    def _tape_pose(self, world: World, rng: np.random.Generator) -> Pose2D:
        room = world.room
        x = float(rng.uniform(-0.5, 0.5)) * room.size_x + room.centre_x
        y = float(rng.uniform(-0.5, 0.5)) * room.size_y + room.centre_y
        yaw = float(rng.uniform(-180.0, 180.0))
        return Pose2D(round(x, 6), round(y, 6), math.radians(round(yaw, 6)))

    def _legal(self, world: World, placed: list[ClutterItem], item: ClutterItem) -> bool:
        """No body on the garage, a cylinder, the start or another item; a tape inside the
        room and off the garage and the cylinders; no item cut by a room wall."""
        room = world.room
        solids = item.solids()
        footprint = world.garage.footprint(world.garage_pose)
        gap = self.p.tape_object_gap if item.kind == "tape" else 0.0
        robot = world.robot_pose
        for s in solids:
            if s.overlaps(footprint) or footprint.distance(s.frame.x, s.frame.y) < \
                    s.half_x + s.half_y + gap:
                return False
            if any(s.distance(o.x, o.y) < o.radius + gap for o in world.obstacles):
                return False
            if s.distance(robot.x, robot.y) < self.config.robot.radius + gap:
                return False
            inside = [room.contains_disc(float(cx), float(cy), 0.0)
                      for cx, cy in s.rectangle().corners()]
            if item.kind == "tape" and not all(inside):
                return False
            if any(inside) and not all(inside):
                return False  # a wall through it
        if item.kind == "tape":
            return True  # a tape may lie under a chair or a table
        reach = _reach(item)
        return all(math.hypot(item.pose.x - o.pose.x, item.pose.y - o.pose.y)
                   >= reach + _reach(o) + self.p.item_gap
                   for o in placed if o.kind != "tape")


def _reach(item: ClutterItem) -> float:
    """The radius round an item's pose that holds all of it."""
    return max(math.hypot(s.frame.x - item.pose.x, s.frame.y - item.pose.y)
               + math.hypot(s.half_x, s.half_y) for s in item.solids())
