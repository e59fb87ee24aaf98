"""From one colour frame and its cloud to obstacles, pillars and garage points.

The write-up's pipeline (task.md): HSV bands, contours above a minimum area, the min-area
rectangle shrunk to sample the cloud, the median point on the floor. Positions are in
the robot frame on the floor (x forward, y left, metres). Fixed here: red uses both ends
of the hue circle; a cylinder's or pillar's centre is found behind its visible surface,
not on it; NaN, missing or misregistered clouds degrade to "seen, not placed".
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import cv2
import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.core.geometry import Pose2D
from franklin_bt.core.lazy_jit import array, compiled
from franklin_bt.core.order_statistics import column_medians, median
from franklin_bt.skills.standing_check import GARAGE, StandingCheck, across_line_of_sight

OBSTACLE_COLOURS = ("red", "green", "blue")


@dataclass(frozen=True)
class Blob:
    """A colour region: centroid pixel, area and bounding box (u0, v0, u1, v1)."""

    u: float
    v: float
    area: float
    box: tuple[int, int, int, int]


@dataclass(frozen=True)
class Placed:
    """A detected object: where it is in the image and, with a cloud, on the floor."""

    blob: Blob
    x: float | None = None
    y: float | None = None
    colour: str = ""
    whole: bool = True  # False: cut by the image's side, it only updates a known landmark

    @property
    def placed(self) -> bool:
        return self.x is not None


@dataclass(frozen=True)
class Rejected:
    """A blob of an obstacle's or a pillar's colour that is not one, and the rule it broke."""

    blob: Blob
    colour: str
    rule: str


@dataclass(frozen=True)
class Placement:
    """What a frame placed of the garage, in the odometry frame, and when it was captured:
    kept for the frames that see the garage without placing it (an occlusion shadow or a
    depth hole over its yellow)."""

    pillars: list[tuple[float, float]]
    garage_points: np.ndarray
    time: float


@dataclass
class Detections:
    garage_seen: bool = False
    yellow_area: float = 0.0
    yellow_u: float | None = None  # area-weighted centroid column of the yellow blobs
    pillars: list[Placed] = field(default_factory=list)
    obstacles: list[Placed] = field(default_factory=list)
    garage_points: np.ndarray = field(default_factory=lambda: np.empty((0, 2)))
    rejected: list[Rejected] = field(default_factory=list)  # blobs that cannot stand there

    def placed_in(self, pose: Pose2D) -> tuple[list[tuple[float, float]], np.ndarray]:
        """Placed pillars and garage points in the frame `pose` is given in."""
        pillars = [pose.transform(p.x, p.y) for p in self.pillars if p.placed]
        return pillars, pose.transform_points(self.garage_points)

    def to_json(self) -> dict:
        def obj(p: Placed, with_colour: bool) -> dict:
            out = {"u": round(p.blob.u, 1), "v": round(p.blob.v, 1), "area": p.blob.area}
            if with_colour:
                out = {"colour": p.colour, **out}
            if p.placed:
                out.update(x=round(p.x, 4), y=round(p.y, 4))
            return out

        return {"garage": self.garage_seen,
                "pillars": [obj(p, False) for p in self.pillars],
                "obstacles": [obj(p, True) for p in self.obstacles],
                "rejected": [{"colour": r.colour, "u": round(r.blob.u, 1),
                              "v": round(r.blob.v, 1), "area": r.blob.area, "reason": r.rule}
                             for r in self.rejected],
                "garage_points": len(self.garage_points)}


class Perception:
    """Stateless per frame; built once from the config and the camera model."""

    def __init__(self, config: Config, camera: CameraModel | None = None) -> None:
        p = config.perception
        self.p = p
        self.camera = camera or CameraModel.from_config(config)
        edge = 2 * int(p.registration_margin) + 1
        self._edge_kernel = np.ones((edge, edge), np.uint8)
        self.standing = StandingCheck(config, self.camera)
        self._band_lut, self._colour_bits = _band_tables(
            {name: getattr(p, name) for name in ("yellow", "violet", *OBSTACLE_COLOURS)})

    def colour_bands(self, bgr: np.ndarray) -> np.ndarray:
        """Every pixel's HSV colour bands (one bit each) of a BGR frame, in one pass: a band
        is a box, so a pixel is in it when each channel is in the band's range; a lookup
        per channel gives the bands holding that channel's value, and the AND of the three
        the bands holding the pixel. Per pixel, so a strided view of the result is the
        bands of the same stride of the frame."""
        hsv = cv2.cvtColor(np.ascontiguousarray(bgr), cv2.COLOR_BGR2HSV)
        return _band_bits(hsv, self._band_lut)

    def mask(self, bits: np.ndarray, colour: str) -> np.ndarray:
        """Non-zero where the pixel is in one of the colour's bands."""
        return cv2.bitwise_and(bits, self._colour_bits[colour])

    def blobs(self, mask: np.ndarray) -> list[tuple[Blob, np.ndarray]]:
        """Contours of at least the minimum area, largest first, with their contour."""
        if not cv2.countNonZero(mask):  # over half the masks; counting costs a fifth of a search
            return []
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        out = []
        for contour in contours:
            area = cv2.contourArea(contour)
            if area < self.p.min_area:
                continue
            m = cv2.moments(contour)
            x, y, w, h = cv2.boundingRect(contour)
            out.append((Blob(m["m10"] / m["m00"], m["m01"] / m["m00"], float(area),
                             (x, y, x + w, y + h)), contour))
        out.sort(key=lambda item: -item[0].area)
        return out

    def detect(self, bgr: np.ndarray, cloud: np.ndarray | None = None,
               bands: np.ndarray | None = None) -> Detections:
        """`bands`: the frame's `colour_bands`, where the caller has them already."""
        bits = self.colour_bands(bgr) if bands is None else bands
        robot_cloud = self._robot_cloud(cloud)
        result = Detections()
        yellow = self.mask(bits, "yellow")
        walls = [blob for blob, _, _ in self._standing(self.blobs(yellow), yellow, robot_cloud,
                                                        "yellow", result.rejected)]
        result.garage_seen = bool(walls)
        result.yellow_area = float(sum(b.area for b in walls))
        if walls:
            result.yellow_u = sum(b.u * b.area for b in walls) / result.yellow_area
        result.pillars = self._pillars(bits, robot_cloud, result.rejected)
        for colour in OBSTACLE_COLOURS:
            mask = self.mask(bits, colour)
            for blob, sampled, beside in self._standing(self.blobs(mask), mask, robot_cloud,
                                                        colour, result.rejected):
                whole = not self.cut_by_border(blob)
                result.obstacles.extend(replace(o, whole=whole) for o in
                                        self._place_each(blob, sampled, beside, colour))
        if robot_cloud is not None and walls:
            result.garage_points = self._garage_points(yellow, robot_cloud)
            result.obstacles = [self._off_the_walls(o, result.garage_points)
                                for o in result.obstacles]
        return result

    # -- helpers -------------------------------------------------------------------

    def _standing(self, blobs: list[tuple[Blob, np.ndarray]], mask: np.ndarray,
                  cloud: np.ndarray | None, colour: str, rejected: list[Rejected]
                  ) -> list[tuple[Blob, np.ndarray | None, list[float]]]:
        """The blobs that can stand on the floor (`standing_check`), each with its sampled
        cloud points (robot frame, None without enough or for the garage, which is mapped
        from all its pixels) and the ranges beside it (`_beside`); the others go to
        `rejected`. Points that do not stand in front of what is beside the blob
        (`_stands_out`) may be what is behind it, seen through a misregistered cloud, or
        the floor around a flat blob, and `standing_check` says when they still count. The
        garage's walls fill much of the view: their points are taken as theirs. A pillar
        cut by the image's side comes without points: its median would not be its centre,
        and a wrong gate is worse than none."""
        core = self._core(mask) if blobs and cloud is not None else mask
        kept = []
        for blob, contour in blobs:
            points = self._blob_points(blob, contour, core, cloud)
            beside = [] if cloud is None or colour == GARAGE else self._beside(contour, cloud)
            own = points is not None and (
                not beside or self._stands_out(median(self._ranges(points)), beside))
            rule = self.standing.rule_broken(blob.box, blob.area, points, own, colour)
            if rule is not None:
                rejected.append(Rejected(blob, colour, rule))
            elif colour == GARAGE or (colour == "violet" and self.cut_by_border(blob)):
                kept.append((blob, None, beside))
            else:
                kept.append((blob, self._sampled_points(contour, core, cloud), beside))
        return kept

    def _pillars(self, bits: np.ndarray, cloud: np.ndarray | None,
                 rejected: list[Rejected]) -> list[Placed]:
        """The two largest violet blobs that are two pillars: seams between a pillar's
        differently lit faces are closed first, and a blob placed within `pillar_merge` of
        an accepted one is the same pillar again."""
        size = int(self.p.violet_close)
        violet = cv2.morphologyEx(self.mask(bits, "violet"), cv2.MORPH_CLOSE,
                                  np.ones((size, size), np.uint8))
        accepted: list[Placed] = []
        for blob, sampled, _ in self._standing(self.blobs(violet), violet, cloud, "violet",
                                               rejected):
            pillar = self._place(blob, sampled, "violet", self.p.pillar_half_depth)
            if pillar.placed and any(p.placed and math.hypot(p.x - pillar.x, p.y - pillar.y)
                                     < self.p.pillar_merge for p in accepted):
                continue
            accepted.append(pillar)
            if len(accepted) == 2:
                break
        return accepted

    def _robot_cloud(self, cloud: np.ndarray | None) -> np.ndarray | None:
        if cloud is None:
            return None
        cloud = np.asarray(cloud)
        if cloud.ndim != 3 or cloud.shape[2] != 3 or cloud.shape[:2] != (self.camera.height,
                                                                         self.camera.width):
            return None
        return cloud

    def _core(self, mask: np.ndarray) -> np.ndarray:
        """The mask without its edges, as far in as the cloud may be misregistered: there a
        pixel of this colour may carry the depth of what stands beside or in front of it."""
        return cv2.erode(mask, self._edge_kernel)

    def _place(self, blob: Blob, sampled: np.ndarray | None, colour: str,
               behind_surface: float) -> Placed:
        """The floor position from the median of the blob's cloud points."""
        points = self._above_floor(sampled)
        if points is None:
            return Placed(blob, colour=colour)
        return self._placed_at(blob, points, colour, behind_surface)

    def _place_each(self, blob: Blob, sampled: np.ndarray | None, beside: list[float],
                    colour: str) -> list[Placed]:
        """An obstacle blob may be two cylinders of one colour, one behind the other: their
        points fall into groups of range with a gap between (`perception.depth_gap`), and
        each group large enough is placed on its own (one group: the blob's median). A
        group no wider than the cloud's misregistration (`perception.edge_bleed`) is the
        depth of a neighbour seen past the blob's edge, and is left out; a group is placed
        only where it stands in front of what is seen beside the blob (`_stands_out`)."""
        points = self._above_floor(sampled)
        if points is None:
            return [Placed(blob, colour=colour)]
        ranges = self._ranges(points)
        order = np.argsort(ranges)
        cuts = np.nonzero(np.diff(ranges[order]) > self.p.depth_gap)[0] + 1
        groups = [g for g in np.split(order, cuts) if len(g) >= self._enough * 0.8]
        if len(groups) <= 1:
            groups = [order]
        else:  # a group no wider than the misregistration is what stands beside, bled in
            wide = [g for g in groups if self._width_px(points[g]) > self.p.edge_bleed]
            groups = wide or [max(groups, key=len)]
        return [self._placed_at(blob, points[g], colour, self.p.obstacle_radius)
                if self._one_cylinder(points[g]) and
                self._stands_out(median(ranges[g]), beside)
                else Placed(blob, colour=colour)
                for g in groups]

    def _width_px(self, points: np.ndarray) -> float:
        """The points' width across the line of sight, in image columns."""
        span, distance = self._across(points)
        return span / distance * self.camera.fx if distance > 0.0 else 0.0

    def _across(self, points: np.ndarray) -> tuple[float, float]:
        return across_line_of_sight(points, self.camera)

    def _ranges(self, points: np.ndarray) -> np.ndarray:
        """Robot-frame points' distances on the floor from the camera (m)."""
        return np.hypot(points[:, 0] - self.camera.mount_x, points[:, 1] - self.camera.mount_y)

    def _beside(self, contour: np.ndarray, cloud: np.ndarray) -> list[float]:
        """The median range of what the cloud shows just left and just right of the blob
        (outside its colour edge by more than the cloud may be misregistered,
        `perception.edge_bleed`, and `beside_gap` more), row by row over the blob's middle
        (`beside_band`, at most `beside_rows_max` rows); a side with fewer than
        `beside_rows` points, or out of the image, is left out."""
        x, y, w, h = cv2.boundingRect(contour)
        mask = np.zeros((h, w), np.uint8)
        cv2.drawContours(mask, [contour - np.array([x, y], dtype=contour.dtype)], -1, 1, -1)
        low, high = self.p.beside_band
        rows = np.arange(int(h * low), int(h * high) + 1, max(1, h // int(self.p.beside_rows_max)))
        rows = rows[mask[rows].any(axis=1)]
        if len(rows) == 0:
            return []
        filled = mask[rows].astype(bool)
        first = np.argmax(filled, axis=1)
        last = w - 1 - np.argmax(filled[:, ::-1], axis=1)
        reach = int(self.p.edge_bleed) + int(self.p.beside_gap)
        sides = []
        for cols in (x + first - reach, x + last + reach):
            inside = (cols >= 0) & (cols < self.camera.width)
            pts = cloud[y + rows[inside], cols[inside]]
            pts = pts[np.isfinite(pts[:, 2])]
            if len(pts) >= self.p.beside_rows:
                robot = self.camera.optical_to_robot(pts.astype(np.float64))
                sides.append(median(self._ranges(robot)))
        return sides

    def _stands_out(self, distance: float, beside: list[float]) -> bool:
        """Whether a surface `distance` away stands in front of what is beside the blob, on
        one side at least, by `perception.depth_gap`. An object on the floor hides what is
        behind it, so its colour edge is a step in depth; points no nearer than both sides
        are that background, seen through the blob where the cloud and the colour frame
        disagree (misregistered at the edge, or captured apart while the robot moved in a
        way odometry did not see). With neither side in the cloud, nothing tells."""
        return not beside or any(side - distance > self.p.depth_gap for side in beside)

    def _off_the_walls(self, obstacle: Placed, walls: np.ndarray) -> Placed:
        """The obstacle, unplaced where it lies nearer than `perception.garage_clearance` to
        the garage's walls seen in the same view. The task's cylinders stand at least 0.5 m
        from the garage, so its points there have the walls' depth, carried across the
        colour edge by a cloud further off the colour frame than `edge_bleed` (carried
        1.4 deg short at a turn's start, in one generated arena): a cylinder seen just past
        the end of a wall."""
        if not obstacle.placed or not len(walls):
            return obstacle
        nearest = float(np.min(np.hypot(walls[:, 0] - obstacle.x, walls[:, 1] - obstacle.y)))
        return obstacle if nearest >= self.p.garage_clearance else \
            Placed(obstacle.blob, colour=obstacle.colour)

    def _one_cylinder(self, points: np.ndarray) -> bool:
        """Whether the points can be one cylinder's face: across the line of sight it spans
        no more than the cylinder is wide. Wider, they lie on what stands behind the blob
        (the cloud and the colour frame disagree: the robot moved between their captures
        in a way odometry did not see), and the blob is seen, not placed."""
        span, distance = self._across(points)
        return distance > 0.0 and span <= self.p.max_surface_spread

    @property
    def _enough(self) -> int:
        return int(min(self.p.min_points, self.p.max_points))

    def _sampled_points(self, contour: np.ndarray, core: np.ndarray,
                        cloud: np.ndarray | None) -> np.ndarray | None:
        """Robot-frame cloud points of the blob: those inside the shrunk rectangle that lie
        in the blob's `core` (a nearer object in front of part of the blob fills some of
        the rectangle, and its depth must not count); None when too few."""
        if cloud is None:
            return None
        (cx, cy), (w, h), angle = cv2.minAreaRect(contour)
        box = cv2.boxPoints(((cx, cy), (w * self.p.shrink_width, h * self.p.shrink_height),
                             angle)).astype(np.int32)
        u0, v0 = np.maximum(box.min(axis=0), 0)
        u1, v1 = np.minimum(box.max(axis=0) + 1, (self.camera.width, self.camera.height))
        if u1 <= u0 or v1 <= v0:
            return None
        inside = np.zeros((v1 - v0, u1 - u0), dtype=np.uint8)
        cv2.fillConvexPoly(inside, box - np.array([u0, v0], dtype=np.int32), 1)
        pts = _finite_points(cloud, inside.astype(bool) & (core[v0:v1, u0:u1] > 0), v0, u0, 1)
        if len(pts) > self.p.max_points:  # an even subsample keeps the median's precision
            pts = pts[:: len(pts) // int(self.p.max_points) + 1]
        if len(pts) < self._enough:
            return None
        return self.camera.optical_to_robot(pts.astype(np.float64))

    def _blob_points(self, blob: Blob, contour: np.ndarray, core: np.ndarray,
                     cloud: np.ndarray | None) -> np.ndarray | None:
        """Robot-frame cloud points of the whole blob's `core`, top to bottom, on a grid
        thinned to about `max_points` pixels: where it meets the floor and how high it
        rises; None when too few."""
        if cloud is None:
            return None
        x, y, w, h = cv2.boundingRect(contour)
        step = max(1, int(math.sqrt(blob.area / self.p.max_points)))
        inside = np.zeros((h, w), np.uint8)
        cv2.drawContours(inside, [contour - np.array([x, y], dtype=contour.dtype)], -1, 1, -1)
        picked = (inside[::step, ::step] > 0) & (core[y:y + h:step, x:x + w:step] > 0)
        pts = _finite_points(cloud, picked, y, x, step)
        if len(pts) < self._enough:
            return None
        return self.camera.optical_to_robot(pts.astype(np.float64))

    def _above_floor(self, sampled: np.ndarray | None) -> np.ndarray | None:
        """The sampled points in `floor_band`: on the object, not the floor or beyond the
        garage's height; None when too few."""
        if sampled is None:
            return None
        low, high = self.p.floor_band
        robot = sampled[(sampled[:, 2] > low) & (sampled[:, 2] < high)]
        return robot if len(robot) >= self._enough * 0.8 else None

    def _placed_at(self, blob: Blob, robot: np.ndarray, colour: str,
                   behind_surface: float) -> Placed:
        x, y = median(robot[:, 0]), median(robot[:, 1])
        # The surface faces the camera: the object's centre lies further along the ray.
        cam_x, cam_y = self.camera.mount_x, self.camera.mount_y
        rng = math.hypot(x - cam_x, y - cam_y)
        if rng > self.p.max_range or rng == 0.0:
            return Placed(blob, colour=colour)
        k = (rng + behind_surface) / rng
        return Placed(blob, cam_x + (x - cam_x) * k, cam_y + (y - cam_y) * k, colour)

    def cut_by_border(self, blob: Blob) -> bool:
        """A blob touching the image's left or right edge shows only part of its object."""
        margin = self.p.border_margin
        u0, _, u1, _ = blob.box
        return u0 <= margin or u1 >= self.camera.width - margin

    def _garage_points(self, yellow: np.ndarray, cloud: np.ndarray) -> np.ndarray:
        s = int(self.p.garage_stride)
        # Close up the garage fills the view: thin the grid so at most max_garage_pixels
        # are projected (a 1 cm map needs no more).
        while np.count_nonzero(yellow[::s, ::s]) > self.p.max_garage_pixels:
            s += 1
        pts = _finite_points(cloud, yellow[::s, ::s] > 0, 0, 0, s)
        if len(pts) == 0:
            return np.empty((0, 2))
        robot = self.camera.optical_to_robot(pts.astype(np.float64))
        low, high = self.p.floor_band
        robot = robot[(robot[:, 2] > low) & (robot[:, 2] < high)]
        robot = robot[np.hypot(robot[:, 0], robot[:, 1]) < self.p.max_range]
        if len(robot) == 0:
            return np.empty((0, 2))
        cells = np.round(robot[:, :2] / self.p.garage_cell).astype(np.int64)
        span = 1 << 20  # unique on one integer key per cell: far cheaper than rows
        keys = np.unique((cells[:, 0] + span // 2) * span + (cells[:, 1] + span // 2))
        cells = np.stack((keys // span - span // 2, keys % span - span // 2), axis=1)
        points = cells * self.p.garage_cell
        # The median, not the mean: beside a near obstacle the yellow's edge pixels carry
        # its depth, and the mean of two such clusters lies between them, near neither.
        centre = column_medians(points)
        return points[np.hypot(*(points - centre).T) <= self.p.garage_outlier]


def _band_tables(bands_by_colour: dict[str, list]) -> tuple[np.ndarray, dict[str, int]]:
    """The per-channel lookup (256, 3) of band bits, and each colour's bits."""
    lut = np.zeros((256, 3), dtype=np.uint8)
    colour_bits: dict[str, int] = {}
    bit = 0
    for colour, bands in bands_by_colour.items():
        colour_bits[colour] = 0
        for band in bands:
            if bit == 8:
                raise InputError("config", f"perception.{colour}",
                                 "at most 8 HSV bands in all colours together (one bit each)")
            lower, upper = np.array(band, dtype=int).reshape(2, 3)
            for channel in range(3):
                lut[lower[channel]:upper[channel] + 1, channel] |= 1 << bit
            colour_bits[colour] |= 1 << bit
            bit += 1
    return lut, colour_bits


@compiled(cache=True, nogil=True, warm=[(array("uint8", 3), array("uint8", 2))])
def _band_bits(hsv: np.ndarray, lut: np.ndarray) -> np.ndarray:  # pragma: no cover
    h, w = hsv.shape[:2]
    out = np.empty((h, w), dtype=np.uint8)
    for v in range(h):
        for u in range(w):
            out[v, u] = lut[hsv[v, u, 0], 0] & lut[hsv[v, u, 1], 1] & lut[hsv[v, u, 2], 2]
    return out


def _finite_points(cloud: np.ndarray, picked: np.ndarray, v0: int, u0: int,
                   step: int) -> np.ndarray:
    """The cloud's points with a depth at the picked cells of a grid over it (cell (i, j)
    is pixel (v0 + i * step, u0 + j * step)), in row order, (N, 3) in the cloud's type."""
    out = np.empty((int(np.count_nonzero(picked)), 3), dtype=cloud.dtype)
    return out[:_gather_finite(cloud, picked, int(v0), int(u0), int(step), out)]


# A cloud as the simulator gives it (C order) and as the lab adapter reads it from a
# message's buffer (strided); both read-only.
@compiled(cache=True, nogil=True, warm=[
    (array("float32", 3, layout, readonly=True), array("bool", 2), "int64", "int64", "int64",
     array("float32", 2)) for layout in ("C", "A")])
def _gather_finite(cloud, picked, v0, u0, step, out):  # pragma: no cover - compiled
    n = 0
    for i in range(picked.shape[0]):
        for j in range(picked.shape[1]):
            if picked[i, j]:
                v, u = v0 + i * step, u0 + j * step
                if np.isfinite(cloud[v, u, 2]):
                    out[n, 0], out[n, 1], out[n, 2] = cloud[v, u, 0], cloud[v, u, 1], \
                        cloud[v, u, 2]
                    n += 1
    return n
