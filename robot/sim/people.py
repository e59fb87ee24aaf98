"""People who walk through the lab: a world file's `people:`.

A walker follows their path's waypoints at their speed, from `start` seconds after the
start button, stands `waits[k]` seconds at waypoint k, and at the end stays there or,
with `repeat`, walks the path back and forth. Their legs swing apart while they walk
and stand together while they stand; a walker sets off, and turns at a waypoint, from
feet together, so a foot is never put down behind where they stood. They give way as
people do, late: a walker stands while the robot's disc is within `simulator.give_way`
of where their next step lands, and walks on when it is not. So a walker never walks
into the robot: every contact with one is the robot's doing. The motion is stepped with
the simulator's physics, so the same world and seed give the same walk.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, Rectangle
from franklin_bt.core.schema import FLAG, LIST, NUMBER, Field, check
from franklin_bt.core.yamlfile import KeyPath
from franklin_bt.robot.sim.clutter import Colour, Solid, colour_setting, palette, person_solids
from franklin_bt.robot.sim.world_reader import Reader

BODY_HALF_WIDTH = 0.14  # m: a person's half width at the hips, what a path must keep clear


@dataclass(frozen=True)
class Walker:
    path: tuple[tuple[float, float], ...]  # waypoints, m
    speed: float  # m/s
    start: float  # s after the start button
    waits: tuple[float, ...]  # s stood at each waypoint
    repeat: bool
    legs: Colour
    body: Colour
    leg_height: float
    leg_width: float
    height: float

    def colours(self) -> tuple[Colour, ...]:
        return self.legs, self.body

    def segments(self) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        return list(zip(self.path[:-1], self.path[1:], strict=True))

    def distance_to_path(self, x: float, y: float) -> float:
        """From (x, y) to the nearest point of the path's line: where they walk."""
        return min(point_segment_distance((x, y), a, b) for a, b in self.segments())


@dataclass(frozen=True)
class Stance:
    """Where a walker is at one moment: the body's centre, the way it faces, how far it
    has walked since it last set off or turned (the gait's phase) and whether it is
    walking."""

    x: float
    y: float
    heading: float
    stepped: float
    walking: bool

    def solids(self, walker: Walker, step_length: float) -> list[Solid]:
        """Legs, body and head. A step moves the planted foot from half a step ahead of the
        hip to half a step behind while the other swings through: the feet lie at
        +-(1/2 - phase) steps, together at mid-step and while standing. A walk starts at
        mid-step, the feet together where the walker stood: the first foot stays planted
        there while the hip moves on, as a person sets off."""
        settings = {"legs": walker.legs, "colour": walker.body, "leg_height": walker.leg_height,
                    "leg_width": walker.leg_width, "height": walker.height}
        if not self.walking:
            return person_solids(Pose2D(self.x, self.y, self.heading), settings, (0.0, 0.0))
        phase = (self.stepped / step_length + 0.5) % 1.0
        reach = step_length * (0.5 - phase)
        return person_solids(Pose2D(self.x, self.y, self.heading), settings, (reach, -reach))


class WalkerMotion:
    """One walker's motion, stepped with the simulator (`step`)."""

    def __init__(self, walker: Walker, step_length: float, give_way: float) -> None:
        self.walker = walker
        self.step_length = step_length
        self.give_way = give_way
        self.x, self.y = walker.path[0]
        self.target = 1  # the waypoint walked toward
        self.direction = 1  # along the path (-1: back, with repeat)
        self.wait_left = walker.waits[0]
        self.stepped = 0.0  # m walked since the walker last set off or turned
        self.walking = False
        self.finished = False
        self.heading = self._heading_to(self.target)

    def stance(self) -> Stance:
        return Stance(self.x, self.y, self.heading, self.stepped, self.walking)

    def step(self, t: float, dt: float, robot: Pose2D, robot_radius: float) -> None:
        """Advance from `t` to `t + dt`: stand before the start, at waypoints and while
        giving way; walk otherwise."""
        w = self.walker
        self.walking = False
        if self.finished or t + dt <= w.start:
            return
        left = min(dt, t + dt - w.start)
        while left > 1e-12 and not self.finished:
            if self.wait_left > 0.0:
                used = min(left, self.wait_left)
                self.wait_left -= used
                left -= used
                continue
            if self._gives_way(robot, robot_radius):
                self.stepped = 0.0
                return
            tx, ty = w.path[self.target]
            to_go = math.hypot(tx - self.x, ty - self.y)
            stride = w.speed * left
            self.walking = True
            if stride < to_go:
                self.x += (tx - self.x) * stride / to_go
                self.y += (ty - self.y) * stride / to_go
                self.stepped += stride
                return
            self.x, self.y = tx, ty
            left -= to_go / w.speed
            self._arrive()

    def _arrive(self) -> None:
        w = self.walker
        self.wait_left = w.waits[self.target]
        self.stepped = 0.0  # the turn, or the stop, brings the feet together
        following = self.target + self.direction
        if not 0 <= following < len(w.path):
            if not w.repeat:
                self.finished = True
                return
            self.direction = -self.direction
            following = self.target + self.direction
        self.target = following
        self.heading = self._heading_to(following)

    def _heading_to(self, index: int) -> float:
        tx, ty = self.walker.path[index]
        return math.atan2(ty - self.y, tx - self.x)

    def _gives_way(self, robot: Pose2D, robot_radius: float) -> bool:
        """The robot's disc is within give_way of where the next step lands."""
        ahead = self.step_length / 2
        lx = self.x + ahead * math.cos(self.heading)
        ly = self.y + ahead * math.sin(self.heading)
        return math.hypot(lx - robot.x, ly - robot.y) - robot_radius < self.give_way


class Crowd:
    """Every walker of a world, stepped together."""

    def __init__(self, people: tuple[Walker, ...], config: Config) -> None:
        sim = config.simulator
        self.step_length = float(sim.step_length)
        self.motions = [WalkerMotion(w, self.step_length, float(sim.give_way)) for w in people]

    def step(self, t: float, dt: float, robot: Pose2D, robot_radius: float) -> None:
        for motion in self.motions:
            motion.step(t, dt, robot, robot_radius)

    def stances(self) -> tuple[Stance, ...]:
        return tuple(m.stance() for m in self.motions)

    def solids(self, stances: tuple[Stance, ...]) -> list[tuple[Solid, int]]:
        """Every walker's solids at `stances`, each with its walker's index."""
        return [(solid, i) for i, (motion, stance) in enumerate(zip(self.motions, stances,
                                                                    strict=True))
                for solid in stance.solids(motion.walker, self.step_length)]


# -- reading and writing --------------------------------------------------------------

def parse_people(r: Reader, items: Any, defaults: Config, config: Config) -> tuple[Walker, ...]:
    if not isinstance(items, list):
        raise r.doc.error(("people",), "expected a list of walkers")
    names = palette(config)
    return tuple(_parse_walker(r, item, ("people", i), defaults, names)
                 for i, item in enumerate(items))


def _parse_walker(r: Reader, item: Any, path: KeyPath, defaults: Config,
                  names: tuple[str, ...]) -> Walker:
    own = dict(defaults.items())
    f = r.mapping(item, path, {"path", "waits", *own}, required=("path",))
    points = f["path"]
    if not isinstance(points, list) or len(points) < 2:
        raise r.doc.error((*path, "path"), "expected a list of at least 2 waypoints [x, y] in m")
    waypoints = tuple(tuple(r.vector(p, (*path, "path", k), 2, "m")) for k, p in
                      enumerate(points))
    for k in range(1, len(waypoints)):
        if math.dist(waypoints[k - 1], waypoints[k]) < 1e-6:
            raise r.doc.error((*path, "path", k), "expected a waypoint apart from the one "
                              "before it")
    waits = f.get("waits", [0.0] * len(waypoints))
    check(r.doc, (*path, "waits"), waits, Field(LIST, "s", 0.0, length=len(waypoints)))
    values: dict[str, Any] = {}
    for key, default in own.items():
        value = f.get(key, default.value)
        if default.unit == "colour":
            values[key] = colour_setting(r, value, (*path, key), names)
        elif default.unit == "bool":
            values[key] = check(r.doc, (*path, key), value, Field(FLAG))
        else:
            values[key] = check(r.doc, (*path, key), value,
                                Field(NUMBER, default.unit, default.minimum, default.maximum))
    return Walker(path=waypoints, waits=tuple(float(v) for v in waits), **values)


def check_paths(people: tuple[Walker, ...], doc, garage: Rectangle, robot: Pose2D,
                robot_radius: float) -> None:
    """A walker's path may cross anything but the garage and the robot's start."""
    for i, walker in enumerate(people):
        fault = path_fault(walker, garage, robot, robot_radius)
        if fault is not None:
            k, message = fault
            raise doc.error(("people", i, "path", k), message)


def path_fault(walker: Walker, garage: Rectangle, robot: Pose2D,
               robot_radius: float) -> tuple[int, str] | None:
    """The first waypoint whose leg walks through the garage or the robot at its start,
    and what it walks through; None for a path that does neither."""
    for k, (a, b) in enumerate(walker.segments()):
        if _segment_meets_rectangle(a, b, garage, BODY_HALF_WIDTH):
            return k + 1, "the path walks through the garage"
        if point_segment_distance((robot.x, robot.y), a, b) < robot_radius + BODY_HALF_WIDTH:
            return k + 1, "the path walks through the robot at its start"
    return None


def point_segment_distance(p: tuple[float, float], a: tuple[float, float],
                            b: tuple[float, float]) -> float:
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    k = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(p[0] - ax - k * dx, p[1] - ay - k * dy)


def _segment_meets_rectangle(a: tuple[float, float], b: tuple[float, float],
                             rect: Rectangle, margin: float) -> bool:
    """Whether a body of half width `margin` walking from a to b touches the rectangle:
    sampled every centimetre (a path is metres long, a wall 5 cm thick)."""
    n = max(1, math.ceil(math.dist(a, b) / 0.01))
    return any(rect.distance(a[0] + (b[0] - a[0]) * j / n, a[1] + (b[1] - a[1]) * j / n)
               < margin for j in range(n + 1))


def walker_to_dict(walker: Walker) -> dict[str, Any]:
    def plain(value: Any) -> Any:
        return list(value) if isinstance(value, tuple) else value

    return {"path": [[round(x, 6), round(y, 6)] for x, y in walker.path],
            "speed": walker.speed, "start": walker.start, "waits": list(walker.waits),
            "repeat": walker.repeat, "legs": plain(walker.legs), "body": plain(walker.body),
            "leg_height": walker.leg_height, "leg_width": walker.leg_width,
            "height": walker.height}
