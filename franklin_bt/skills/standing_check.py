"""Whether a coloured blob can be an object standing on the floor.

The arena's cylinders and pillars stand on the floor and are `perception.object_height`
tall, and the garage's walls as tall; a lab around them also shows red chair seats, table
edges, blue jeans and a yellow tape on the floor.

With the cloud's points of the blob (robot frame, all of its core), an object is judged by
where its points are:

- its lowest points (the `standing_low_percentile`) must lie within `standing_max_bottom`
  of the floor: a chair seat or a table's edge floats above it. A blob cut by the image's
  bottom edge hides where it meets the floor, and is not judged by this;
- its highest points (the `standing_high_percentile`) must reach `standing_min_top`
  where the blob lies wholly below the horizon: a tape lies flat on the floor. Nothing
  flat is seen above the horizon, so a blob that reaches it with flat points shows the
  floor behind it through a misregistered cloud, and the picture judges it;
- points that do not stand in front of what is beside the blob are what is behind it,
  and the picture judges the blob; the rules below hold for an object's own points;
- its highest points must stay below `object_height` by `standing_height_tolerance`,
  and so must its top row at the points' range (the top of the view where the blob leaves
  it there): a person's legs are taller, even where only a sliver of their top is in view
  (not the garage's yellow: the walls rise over the view close up);
- an obstacle's points must span no more than `standing_max_footprint` across the line
  of sight: a box or a board is wider than a cylinder.

Without them (no cloud, or too few points), only the picture tells, through the camera's
height and pitch:

- an object on the floor nearer than `perception.max_range` meets the floor below the row
  where the floor at that range is seen; a blob whose bottom edge lies above that row
  (less `standing_row_slack`) is "above the floor": a seat, a table, a shelf;
- the bottom edge, taken as where the object meets the floor, gives its range; an object
  of `object_height` standing there spans a known number of rows; a blob outside
  `standing_height_tolerance` of that is "not an object's height at its range": a person's
  legs are too tall. A blob is too flat when its box spans less than
  `standing_min_height_share` of those rows, or its columns do on average (area over
  width): a tape on the floor, straight across or receding at a slant. A blob cut by the
  image's side and no wider than such an object is tall may be a sliver of a face, as high
  as the cut lets it be, and is not judged flat;
- at that range a cylinder is a known number of columns wide; a blob wider than
  `standing_max_widths` cylinders is a box, a board or a table's edge.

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
from franklin_bt.core.order_statistics import column_medians, median, percentiles, ranked

ABOVE_THE_HORIZON = "above the horizon: not standing on the floor"
TOO_TALL = "taller than an object at its range"
TOO_FLAT = "flatter than an object at its range"
TOO_WIDE = "wider than an object at its range"
ABOVE_THE_FLOOR = "its lowest points are above the floor"
FLAT_ON_FLOOR = "its points lie flat on the floor"
TALLER = "its points rise higher than an object"
WIDER = "its points are wider than an object"
GARAGE = "yellow"  # the garage's colour: its walls are judged apart


def across_line_of_sight(points: np.ndarray, camera: CameraModel) -> tuple[float, float]:
    """How far the middle 90 % of robot-frame points span across the line of sight to their
    median (m), and the median's distance from the camera (m; 0: no direction)."""
    rel = points[:, :2] - np.array([camera.mount_x, camera.mount_y])
    centre = column_medians(rel)
    distance = float(np.hypot(*centre))
    if distance == 0.0:
        return 0.0, 0.0
    across = (rel[:, 0] * centre[1] - rel[:, 1] * centre[0]) / distance
    low, high = percentiles(across, (5.0, 95.0))
    return high - low, distance


class StandingCheck:
    def __init__(self, config: Config, camera: CameraModel) -> None:
        p = config.perception
        self.camera = camera
        self.height = float(p.object_height)
        self.tolerance = float(p.standing_height_tolerance)
        self.flat = float(p.standing_min_height_share)
        self.margin = int(p.border_margin)
        self.width = 2.0 * float(p.obstacle_radius)
        self.max_widths = float(p.standing_max_widths)
        self.max_bottom = float(p.standing_max_bottom)
        self.min_top = float(p.standing_min_top)
        self.max_footprint = float(p.standing_max_footprint)
        self.percentiles = (float(p.standing_low_percentile), float(p.standing_high_percentile))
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

    def rule_broken(self, box: tuple[int, int, int, int], area: float,
                    points: np.ndarray | None, own: bool, colour: str) -> str | None:
        """None when a blob with this pixel box (u0, v0, u1, v1), area (px) and cloud
        points (robot frame; None: too few) can stand on the floor, else the rule it breaks.
        `own`: the points stand in front of what is beside the blob, as an object's do."""
        if points is None:
            return self.rule_broken_in_picture(box, area, colour)
        low, high = ranked(points[:, 2], self.percentiles)
        if high < self.min_top:
            # Flat points under a blob wholly below the horizon are a flat thing's, standing
            # out or not; nothing flat is seen above the horizon, so a blob that reaches it
            # shows the floor behind it through a misregistered cloud.
            return FLAT_ON_FLOOR if box[1] > self.horizon_row else \
                self.rule_broken_in_picture(box, area, colour)
        if not own:
            return self.rule_broken_in_picture(box, area, colour)
        if low > self.max_bottom and box[3] - 1 < self.camera.height - 1 - self.margin:
            return ABOVE_THE_FLOOR
        tallest = self.height * (1.0 + self.tolerance)
        if colour != GARAGE and (high > tallest or self._height_of_row(points, box[1]) > tallest):
            return TALLER
        if colour not in (GARAGE, "violet") and \
                across_line_of_sight(points, self.camera)[0] > self.max_footprint:
            return WIDER
        return None

    def _height_of_row(self, points: np.ndarray, row: int) -> float:
        """How high the ray through image row `row` is at the points' median range (m): the
        blob's top row rises this high, however few of its points the cloud kept there (the
        top of a leg thins to a sliver at the image's side, and the core erodes it away)."""
        cam = self.camera
        rng = median(np.hypot(points[:, 0] - cam.mount_x, points[:, 1] - cam.mount_y))
        return cam.mount_z + rng * math.tan(math.atan((cam.cy - row) / cam.fy) - cam.pitch)

    def rule_broken_in_picture(self, box: tuple[int, int, int, int], area: float,
                               colour: str) -> str | None:
        """None when a blob with this pixel box (u0, v0, u1, v1) and area (px) can stand on
        the floor by what the picture alone shows, else the rule it breaks. The garage's
        yellow is never too tall or too wide: its walls are."""
        left, top, right, bottom = box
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
        width = right - left
        # contourArea runs through the edge pixels' centres: (width - 1) by the column height.
        # A narrow blob cut by the image's side may be a sliver of a face, as high as the cut
        # lets it be: how flat it is says nothing there. One wider than an object is tall is
        # no sliver: a tape running out of the view.
        sliver = (left <= self.margin or right >= self.camera.width - self.margin) and \
            width <= expected
        if not sliver and (seen < self.flat * expected or
                           area / max(width - 1, 1) < self.flat * expected):
            return TOO_FLAT
        if colour == GARAGE:
            return None
        if width > self.max_widths * self.camera.fx * self.width / distance:
            return TOO_WIDE
        if top <= self.margin:  # cut by the top edge: an object there must reach as high
            return None if expected_top <= top + self.tolerance * expected else TOO_TALL
        if seen > (1.0 + self.tolerance) * expected:
            return TOO_TALL
        return None
