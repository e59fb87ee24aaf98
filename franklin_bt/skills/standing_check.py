"""Whether a coloured blob, seen without depth, can be an object standing on the floor.

The arena's cylinders and pillars stand on the floor and are `perception.object_height`
tall; a lab around them also shows red chair seats, table edges and blue jeans. Without a
cloud only the picture tells them apart, through the camera's height and pitch:

- an object on the floor nearer than `perception.max_range` meets the floor below the row
  where the floor at that range is seen; a blob whose bottom edge lies above that row
  (less `standing_row_slack`) is "above the floor": a seat, a table, a shelf;
- the bottom edge, taken as where the object meets the floor, gives its range; an object
  of `object_height` standing there spans a known number of rows; a blob outside
  `standing_height_tolerance` of that is "not an object's height at its range": a person's
  legs are too tall, a tape on the floor too flat.

A blob cut by the image's bottom edge (the robot is close) hides where it meets the floor
and is accepted. One cut by the top edge is taller than it shows: it is kept only where an
object of that height would reach the top edge too. The camera, 0.3 m up and pitched down,
sees nothing higher than 0.35 m nearer than about 0.4 m: legs in jeans, 0.85 m tall,
always leave the top of the view, and are rejected as too tall.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config

ABOVE_THE_HORIZON = "above the horizon: not standing on the floor"
TOO_TALL = "taller than an object at its range"
TOO_FLAT = "flatter than an object at its range"



class StandingCheck:
    def __init__(self, config: Config, camera: CameraModel) -> None:
        p = config.perception
        self.camera = camera
        self.height = float(p.object_height)
        self.tolerance = float(p.standing_height_tolerance)
        self.flat = float(p.standing_min_height_share)
        self.margin = int(p.border_margin)
        # the horizon: the row of a level ray, where a point at the camera's height far
        # away is seen
        self.horizon_row = camera.cy - camera.fy * math.tan(camera.pitch) + \
            float(p.standing_row_slack)

    def _row_of(self, forward: float, height: float) -> float:
        """The image row of a point `forward` ahead of the camera, `height` above the floor."""
        cam = self.camera
        optical = cam.robot_to_optical(np.array([[cam.mount_x + forward, cam.mount_y, height]]))
        return float(cam.project(optical)[0, 1])

    def _floor_range(self, row: float) -> float | None:
        """How far ahead of the camera the floor seen at `row` lies (None: above the
        horizon)."""
        cam = self.camera
        below_axis = math.atan((row - cam.cy) / cam.fy) + cam.pitch
        if below_axis <= 0.0:
            return None
        return cam.mount_z / math.tan(below_axis)

    def rule_broken(self, box: tuple[int, int, int, int]) -> str | None:
        """None when a blob with this pixel box (u0, v0, u1, v1) can stand on the floor,
        else the rule it breaks."""
        _, top, _, bottom = box
        bottom_row = bottom - 1  # the box's bottom is exclusive
        if bottom_row >= self.camera.height - 1 - self.margin:
            return None  # where it meets the floor is out of view
        if bottom_row < self.horizon_row:
            return ABOVE_THE_HORIZON
        distance = self._floor_range(bottom_row)
        if distance is None:
            return ABOVE_THE_HORIZON
        expected_top = self._row_of(distance, self.height)
        expected = bottom_row - expected_top
        seen = bottom_row - top
        if top <= self.margin:  # cut by the top edge: an object there must reach as high
            return None if expected_top <= top + self.tolerance * expected else TOO_TALL
        if seen > (1.0 + self.tolerance) * expected:
            return TOO_TALL
        if seen < self.flat * expected:
            return TOO_FLAT
        return None
