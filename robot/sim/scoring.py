"""Ground truth for judging a run: the garage-frame offset and the task's parked rule."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.robot.sim.contacts import CLUTTER, OBSTACLE, PILLAR, SIDE_WALL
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
    nor the lab's clutter, which is something in the way as much as a cylinder."""
    forbidden = {SIDE_WALL, PILLAR, OBSTACLE, CLUTTER}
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
