"""What the robot's disc can touch, and which bumper a touch presses."""

from __future__ import annotations

import math
from dataclasses import dataclass

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Rectangle, wrap_angle
from franklin_bt.robot.interface import BUMPER_CENTRE, BUMPER_LEFT, BUMPER_RIGHT
from franklin_bt.robot.sim.clutter import Solid, bodies
from franklin_bt.robot.sim.world import World

# Contact kinds as result.json names them.
OBSTACLE, SIDE_WALL, PILLAR, BACK_WALL, ROOM_WALL, CLUTTER, PERSON = (
    "obstacle", "side_wall", "pillar", "back_wall", "room_wall", "clutter", "person")


@dataclass(frozen=True)
class Touch:
    kind: str
    name: str
    gap: float  # distance from the disc's edge to the object (negative: overlap)
    point: tuple[float, float]  # closest point of the object


class ContactGeometry:
    """The static world as circles, rectangles, the clutter's bodies and the room's inner
    walls; and the walkers' legs where they are now (`walkers`, set by the simulator)."""

    def __init__(self, world: World, robot_radius: float, config: Config) -> None:
        self.radius = robot_radius
        self.clutter = [(solid, f"clutter {i} ({world.clutter[i].kind})")
                        for solid, i in bodies(world.clutter, config)]
        self.circles = [(ob.x, ob.y, ob.radius, f"obstacle {i}")
                        for i, ob in enumerate(world.obstacles)]
        self.rectangles: list[tuple[Rectangle, str, str]] = []
        for name, rect in world.garage_parts().items():
            kind = BACK_WALL if name == "back_wall" else (
                PILLAR if name.startswith("pillar") else SIDE_WALL)
            self.rectangles.append((rect, kind, name))
        footprint = world.garage.footprint(world.garage_pose)
        self._garage_centre = (footprint.cx, footprint.cy)
        self._garage_reach = math.hypot(footprint.half_x, footprint.half_y)
        self.room = world.room
        self.walkers: list[tuple[Solid, str]] = []

    def touches(self, x: float, y: float, tolerance: float) -> list[Touch]:
        """Everything within `tolerance` of the disc centred at (x, y)."""
        out = []
        for cx, cy, r, name in self.circles:
            d = math.hypot(x - cx, y - cy)
            gap = d - r - self.radius
            if gap <= tolerance:
                k = r / d if d > 0 else 0.0
                out.append(Touch(OBSTACLE, name, gap, (cx + (x - cx) * k, cy + (y - cy) * k)))
        near_garage = math.hypot(x - self._garage_centre[0], y - self._garage_centre[1]) \
            <= self._garage_reach + self.radius + tolerance
        for rect, kind, name in self.rectangles if near_garage else ():
            gap = rect.distance(x, y) - self.radius
            if gap <= tolerance:
                out.append(Touch(kind, name, gap, rect.closest_point(x, y)))
        for kind, solids in ((CLUTTER, self.clutter), (PERSON, self.walkers)):
            for solid, name in solids:
                gap = solid.distance(x, y) - self.radius
                if gap <= tolerance:
                    out.append(Touch(kind, name, gap, solid.closest_point(x, y)))
        if self.room is not None:
            room = self.room
            hx, hy = room.size_x / 2, room.size_y / 2
            walls = (
                (hx - (x - room.centre_x), (room.centre_x + hx, y), "room +x"),
                (hx + (x - room.centre_x), (room.centre_x - hx, y), "room -x"),
                (hy - (y - room.centre_y), (x, room.centre_y + hy), "room +y"),
                (hy + (y - room.centre_y), (x, room.centre_y - hy), "room -y"),
            )
            for distance, point, name in walls:
                if distance - self.radius <= tolerance:
                    out.append(Touch(ROOM_WALL, name, distance - self.radius, point))
        return out

    def surface_distance(self, x: float, y: float) -> float:
        """From the point (x, y) to the nearest thing the robot could touch (with a disc of
        radius 0: a point's distance)."""
        return min((t.gap for t in self.touches(x, y, math.inf)), default=math.inf) \
            + self.radius

    def penetrates(self, x: float, y: float) -> bool:
        return any(t.gap < 0.0 for t in self.touches(x, y, 0.0))


def bumper_for(robot_x: float, robot_y: float, robot_yaw: float, point: tuple[float, float],
               bumper_arc: float, centre_arc: float) -> int | None:
    """The Kobuki bumper a touch at `point` presses, or None behind the bumpers' arc."""
    bearing = wrap_angle(math.atan2(point[1] - robot_y, point[0] - robot_x) - robot_yaw)
    if abs(bearing) > bumper_arc / 2:
        return None
    if abs(bearing) <= centre_arc / 2:
        return BUMPER_CENTRE
    return BUMPER_LEFT if bearing > 0 else BUMPER_RIGHT
