"""Ground truth for judging a run: the garage-frame offset and the task's parked rule."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from franklin_bt.robot.contacts import OBSTACLE, PILLAR, SIDE_WALL
from franklin_bt.robot.world import World

from franklin_bt.geometry import Pose2D, wrap_angle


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


def footprint_inside(world: World, pose: Pose2D, robot_radius: float,
                     back_tolerance: float) -> bool:
    """The whole disc behind the pillar line and within the side walls and back wall."""
    g = world.garage
    gx, gy = world.garage_pose.inverse_transform(pose.x, pose.y)
    front = g.outer_depth / 2
    back = -g.outer_depth / 2 + g.wall_thickness - back_tolerance
    side = g.interior_width / 2
    return gx + robot_radius <= front and gx - robot_radius >= back and \
        abs(gy) + robot_radius <= side


def is_parked(world: World, pose: Pose2D, speed: float, contact_kinds: Iterable[str],
              robot_radius: float, stopped_speed: float, back_tolerance: float) -> bool:
    """task.md: inside, stopped, and never touched a side wall, a pillar or an obstacle."""
    forbidden = {SIDE_WALL, PILLAR, OBSTACLE}
    return (footprint_inside(world, pose, robot_radius, back_tolerance)
            and abs(speed) <= stopped_speed
            and not forbidden.intersection(contact_kinds))
