"""Ground truth for judging a run: the garage-frame offset and the task's parked rule."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.robot.sim.contacts import (
    CLUTTER,
    OBSTACLE,
    PERSON,
    PILLAR,
    SIDE_WALL,
    ContactGeometry,
)
from franklin_bt.robot.sim.world import World


@dataclass(frozen=True)
class GarageOffset:
    """Robot centre and heading in the garage frame of result.json: origin at the interior
    centre, x toward the back wall; yaw 0 means facing the back wall."""

    lateral: float
    depth: float
    yaw: float  # radians


def garage_offset(world: World, pose: Pose2D) -> GarageOffset:
    g = world.garage
    gx, gy = world.garage_pose.inverse_transform(pose.x, pose.y)
    heading = wrap_angle(pose.yaw - world.garage_pose.yaw - math.pi)
    return GarageOffset(lateral=-gy, depth=-(gx - g.interior_centre_x), yaw=heading)


def inside_garage(garage: GarageShape, gx, gy, radius: float, back_tolerance: float):
    """The task's parked rule for a disc centred at (gx, gy) in the garage frame (numbers
    or arrays): the whole disc behind the pillar line and within the side and back walls."""
    front = garage.outer_depth / 2
    back = -garage.outer_depth / 2 + garage.wall_thickness - back_tolerance
    return (gx + radius <= front) & (gx - radius >= back) & \
        (np.abs(gy) + radius <= garage.interior_width / 2)


def footprint_inside(world: World, pose: Pose2D, robot_radius: float,
                     back_tolerance: float) -> bool:
    gx, gy = world.garage_pose.inverse_transform(pose.x, pose.y)
    return bool(inside_garage(world.garage, gx, gy, robot_radius, back_tolerance))


def is_parked(world: World, pose: Pose2D, speed: float, contact_kinds: Iterable[str],
              robot_radius: float, stopped_speed: float, back_tolerance: float) -> bool:
    """task.md: inside, stopped, and never touched a side wall, a pillar or an obstacle;
    nor the lab's clutter or a person, each something in the way as much as a cylinder."""
    forbidden = {SIDE_WALL, PILLAR, OBSTACLE, CLUTTER, PERSON}
    return (footprint_inside(world, pose, robot_radius, back_tolerance)
            and abs(speed) <= stopped_speed
            and not forbidden.intersection(contact_kinds))


def off_every_cylinder(world: World, true_pose: Pose2D, believed_pose: Pose2D,
                       landmark: tuple[float, float], distance: float) -> bool:
    """Whether a map obstacle (odometry frame) lies farther than `distance` from every real
    cylinder: the world's cylinders are carried into the odometry frame by where the robot
    is and where it believes it is at one moment. Judged at the view that last placed it,
    that is a phantom; judged at the end only, the odometry's drift since."""
    x, y = landmark
    return all(math.hypot(x - rx, y - ry) > distance
               for rx, ry in (believed_pose.transform(*true_pose.inverse_transform(ob.x, ob.y))
                              for ob in world.obstacles))


class DepthTruth:
    """The depth layer's cells and the emergency stop's halts judged against the world:
    each point, in the odometry frame of the view it came from, is carried into the world
    by where the robot was and where it believed it was at that view, then measured to
    the nearest thing the robot could touch."""

    def __init__(self, world: World, config: Config, true_pose_at, views,
                 final: tuple[Pose2D, Pose2D], walkers_at=None) -> None:
        """`true_pose_at(t)`: the true pose at a past time; `views`: the map's layer views,
        (time, believed pose) by view number less one; `final`: the true and believed pose
        at the end, for a view of unknown time; `walkers_at(t)`: the walkers' solids at a
        past time, for a halt that a person stepping in made real."""
        self.geometry = ContactGeometry(world, 0.0, config)
        self.people = world.people
        self._true_pose_at, self._views, self._final = true_pose_at, views, final
        self._walkers_at = walkers_at
        self._walkers_at_end = walkers_at(math.inf) if walkers_at else []
        self._carry: dict[int, tuple[Pose2D, Pose2D, float | None]] = {}
        b = config.bench
        self.surface_bins = int(b.layer_distance_bins)
        self.halt_distance = float(b.false_halt_distance)
        self.halt_gap = int(b.halt_views)
        self.static_gap = float(b.phantom_distance)
        self.trail_reach = float(b.trail_reach)

    def in_world(self, x: float, y: float, view: int) -> tuple[float, float]:
        """An odometry-frame point of a view, carried into the world."""
        return self._carried(x, y, view)[0]

    def _carried(self, x: float, y: float, view: int) -> tuple[tuple[float, float], float | None]:
        if view not in self._carry:
            seen_at, believed = self._views[view - 1] if 0 < view <= len(self._views) \
                else (None, None)
            self._carry[view] = (*self._final, None) if seen_at is None else \
                (self._true_pose_at(seen_at), believed, seen_at)
        true, believed, seen_at = self._carry[view]
        return true.transform(*believed.inverse_transform(x, y)), seen_at

    def distance(self, x: float, y: float, view: int) -> float:
        """To the nearest static thing the robot could touch."""
        return self.geometry.surface_distance(*self.in_world(x, y, view))

    def _distance_then(self, x: float, y: float, view: int) -> float:
        """To the nearest thing the robot could touch at the view's time, walkers included."""
        (wx, wy), seen_at = self._carried(x, y, view)
        static = self.geometry.surface_distance(wx, wy)
        if self._walkers_at is None or seen_at is None:
            return static
        return min([static, *(solid.distance(wx, wy) for solid in self._walkers_at(seen_at))])

    def on_trail(self, x: float, y: float) -> bool:
        """Whether a world point is where only a walker stood: within `trail_reach` of a
        walker's path, and farther than `phantom_distance` from every static thing and
        from every walker where they stand at the end."""
        if not self.people or self.geometry.surface_distance(x, y) <= self.static_gap or min(
                w.distance_to_path(x, y) for w in self.people) > self.trail_reach:
            return False
        return all(solid.distance(x, y) > self.static_gap for solid in self._walkers_at_end)

    def trail(self, points: np.ndarray, views: np.ndarray) -> int:
        """The layer's cells where only a walker stood."""
        if not self.people:
            return 0
        return sum(int(self.on_trail(*self.in_world(float(x), float(y), int(view))))
                   for (x, y), view in zip(points, views, strict=True))

    def layer(self, points: np.ndarray, views: np.ndarray) -> list[int]:
        """The cells by their distance to a real surface in whole centimetres, a count per
        centimetre; the last bin holds everything farther."""
        counts = [0] * self.surface_bins
        for (x, y), view in zip(points, views, strict=True):
            cm = int(100.0 * self.distance(float(x), float(y), int(view)))
            counts[min(max(cm, 0), self.surface_bins - 1)] += 1  # < 0: inside the thing
        return counts

    def halts(self, hazards: list[tuple[float, float, int]]) -> tuple[int, int]:
        """The emergency stop's halts (its reports in views at most `halt_views` apart are
        one), and how many had nothing real within `false_halt_distance` of any report."""
        groups: list[list[tuple[float, float, int]]] = []
        for report in hazards:
            if groups and report[2] - groups[-1][-1][2] <= self.halt_gap:
                groups[-1].append(report)
            else:
                groups.append([report])
        false = sum(1 for g in groups
                    if all(self._distance_then(x, y, view) > self.halt_distance
                           for x, y, view in g))
        return len(groups), false


def histogram_percentile(counts: list[int], q: float) -> float | None:
    """The q-th percentile (m) of a per-centimetre histogram: the upper edge of the bin the
    share q of the counts reaches."""
    total = sum(counts)
    if not total:
        return None
    running = 0
    for cm, n in enumerate(counts):
        running += n
        if running >= q * total:
            return (cm + 1) / 100.0
    return len(counts) / 100.0
