"""The garage's shape, in its own frame, shared by the simulator, the map and the parking.

Garage frame: origin at the centre of the outer footprint, +x out of the entrance (the
world file's garage yaw), +y to the left looking out. The back wall is at x = -depth/2;
the entrance (the line between the pillars' fronts) at x = +depth/2.
"""

from __future__ import annotations

from dataclasses import dataclass

from franklin_bt.core.geometry import Pose2D, Rectangle, rectangle_from_bounds


@dataclass(frozen=True)
class GarageShape:
    """Dimensions in metres; the lab garage's are `default_shape()`, from the config."""

    outer_width: float
    outer_depth: float
    wall_thickness: float
    height: float
    pillar_depth: float

    @property
    def interior_width(self) -> float:
        return self.outer_width - 2.0 * self.wall_thickness

    @property
    def interior_depth(self) -> float:
        return self.outer_depth - self.wall_thickness

    @property
    def interior_centre_x(self) -> float:
        """Interior centre along the garage x axis (the back wall eats one thickness)."""
        return self.wall_thickness / 2.0

    def parts(self, pose: Pose2D) -> dict[str, Rectangle]:
        """Wall pieces in the frame `pose` lives in, by the contact kind they score as."""
        d2, w2, t, p = self.outer_depth / 2, self.outer_width / 2, self.wall_thickness, \
            self.pillar_depth
        return {
            "back_wall": rectangle_from_bounds(pose, -d2, -d2 + t, -w2, w2),
            "side_wall_left": rectangle_from_bounds(pose, -d2 + t, d2 - p, w2 - t, w2),
            "side_wall_right": rectangle_from_bounds(pose, -d2 + t, d2 - p, -w2, -w2 + t),
            "pillar_left": rectangle_from_bounds(pose, d2 - p, d2, w2 - t, w2),
            "pillar_right": rectangle_from_bounds(pose, d2 - p, d2, -w2, -w2 + t),
        }

    def pillar_centres(self, pose: Pose2D) -> tuple[tuple[float, float], tuple[float, float]]:
        """Centres of the left and right violet pillars."""
        x = self.outer_depth / 2 - self.pillar_depth / 2
        y = self.outer_width / 2 - self.wall_thickness / 2
        return pose.transform(x, y), pose.transform(x, -y)

    def entrance_centre(self, pose: Pose2D) -> tuple[float, float]:
        return pose.transform(self.outer_depth / 2, 0.0)

    def interior_centre(self, pose: Pose2D) -> tuple[float, float]:
        return pose.transform(self.interior_centre_x, 0.0)

    def footprint(self, pose: Pose2D) -> Rectangle:
        return rectangle_from_bounds(pose, -self.outer_depth / 2, self.outer_depth / 2,
                                     -self.outer_width / 2, self.outer_width / 2)


def default_shape() -> GarageShape:
    """The lab garage's shape, from the world format's defaults (task.md's boxes)."""
    from franklin_bt.core.config import world_defaults

    return GarageShape(**{name: p.value for name, p in world_defaults().garage.items()})
