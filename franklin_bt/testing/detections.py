"""What a scripted camera sees: detections built from robot-frame positions, and a map
holding given obstacles."""

from __future__ import annotations

import math

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.perception import Blob, Detections, Placed

HALF_FIELD_OF_VIEW = math.radians(27.0)  # rad: half the D435 colour camera's 55 deg


def blob(u: float = 320.0, area: float = 1000.0) -> Blob:
    """A colour blob centred on image column `u`."""
    return Blob(u, 200.0, area, (int(u) - 10, 150, int(u) + 10, 250))


def seen(garage: bool = True, pillars: tuple = (), yellow_u: float | None = 320.0,
         obstacles: tuple = ()) -> Detections:
    """Detections with placed pillars at robot-frame (x, y) and obstacles (colour, x, y)."""
    return Detections(garage_seen=garage, yellow_area=5000.0 if garage else 0.0,
                      yellow_u=yellow_u if garage else None,
                      pillars=[Placed(blob(), x, y, "violet") for x, y in pillars],
                      obstacles=[Placed(blob(), x, y, c) for c, x, y in obstacles])


def pillars_in_view(pose: Pose2D, world_points: list[tuple[float, float]],
                    half_fov: float = HALF_FIELD_OF_VIEW) -> list[tuple[float, float]]:
    """Robot-frame positions of the world points the camera would see from `pose`."""
    out = []
    for x, y in world_points:
        lx, ly = pose.inverse_transform(x, y)
        if lx > 0.2 and abs(math.atan2(ly, lx)) < half_fov:
            out.append((lx, ly))
    return out


def with_map(harness, obstacles=()):
    """A WorldMap on the harness's blackboard holding the given (colour, x, y)."""
    from franklin_bt.skills.mapping import Landmark, WorldMap

    world_map = WorldMap(harness.config)
    world_map.obstacles = [Landmark(c, x, y) for c, x, y in obstacles]
    harness.writer.map = world_map
    return world_map
