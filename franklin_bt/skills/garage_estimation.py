"""Where the garage is, in the odometry frame, refined by every view.

Three ways to see it (task.md): the gate from two pillars plus the known size; a corner
from two perpendicular wall lines (RANSAC); a rough guess from one wall. Each gives a pose
with an uncertainty; the fused estimate is their inverse-variance mean. Once the gate is
known, the inner walls in view keep it aligned in front of the entrance
(garage_alignment.py), where the odometry's errors since the last gate view show.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.garage_model import GarageShape, default_shape
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.skills.garage_alignment import align_to_walls, sees_inner_faces


@dataclass(frozen=True)
class GarageEstimate:
    pose: Pose2D  # garage frame: centre of the footprint, yaw out of the entrance
    sigma_xy: float  # metres
    sigma_yaw: float  # radians
    source: str  # "pillars", "walls", "wall", "fused" or "aligned"
    views: int = 1
    gate_views: int = 0  # how many of the fused views saw the gate (both pillars)

    @property
    def gate_known(self) -> bool:
        return self.gate_views > 0


@dataclass(frozen=True)
class Line:
    point: np.ndarray  # a point on the line
    direction: np.ndarray  # unit
    inliers: np.ndarray  # the points it explains

    def extent(self) -> tuple[float, float]:
        s = (self.inliers - self.point) @ self.direction
        return float(s.min()), float(s.max())


def fit_line_ransac(points: np.ndarray, iterations: int, band: float, min_inliers: int,
                    rng: np.random.Generator) -> Line | None:
    """The line with the most points within `band`, refined by least squares. All
    hypotheses are scored in one array operation."""
    if len(points) < max(2, min_inliers):
        return None
    a, b = rng.integers(0, len(points), size=(2, iterations))
    d = points[b] - points[a]
    norm = np.hypot(d[:, 0], d[:, 1])
    ok = norm > 1e-6
    if not ok.any():
        return None
    a, d, norm = a[ok], d[ok], norm[ok]
    normals = np.column_stack((-d[:, 1], d[:, 0])) / norm[:, None]
    offsets = np.einsum("ij,ij->i", normals, points[a])
    distances = np.abs(points @ normals.T - offsets)  # (points, hypotheses)
    counts = (distances <= band / 2).sum(axis=0)
    best = int(np.argmax(counts))
    if counts[best] < min_inliers:
        return None
    inliers = points[distances[:, best] <= band / 2]
    centre = inliers.mean(axis=0)
    # only the 2 x 2 rotation is wanted: the full U would be one row a point, squared
    _, _, vt = np.linalg.svd(inliers - centre, full_matrices=False)
    return Line(centre, vt[0], inliers)


class GarageEstimator:
    def __init__(self, config: Config, shape: GarageShape | None = None, seed: int = 0) -> None:
        self.g = config.garage_model
        self.shape = shape or default_shape()
        self.estimate: GarageEstimate | None = None
        self.rng = np.random.default_rng(seed)
        self._rival: GarageEstimate | None = None
        self._disagreeing: list[GarageEstimate] = []  # gate views in a row
        self._aligned_from: Pose2D | None = None  # the last estimate not from the walls

    # -- single views ----------------------------------------------------------------

    def from_pillars(self, a: tuple[float, float], b: tuple[float, float],
                     robot: Pose2D, garage_points: np.ndarray) -> GarageEstimate | None:
        """Gate from two pillar centres; the garage lies on the side of its yellow points,
        or, without them, away from the robot."""
        pa, pb = np.asarray(a, float), np.asarray(b, float)
        gap = float(np.hypot(*(pb - pa)))
        expected = self.shape.outer_width - self.shape.wall_thickness
        if abs(gap - expected) > self.g.pillar_gap_tolerance:
            return None
        mid = (pa + pb) / 2
        normal = np.array([-(pb - pa)[1], (pb - pa)[0]]) / gap
        inside = np.mean(garage_points, axis=0) - mid if len(garage_points) >= 10 else \
            mid - np.array([robot.x, robot.y])
        if inside @ normal > 0:
            normal = -normal  # the outward normal points away from the interior
        centre = mid - normal * (self.shape.outer_depth / 2 - self.shape.pillar_depth / 2)
        sigma = self.g.pillar_sigma
        return GarageEstimate(Pose2D(float(centre[0]), float(centre[1]),
                                     math.atan2(normal[1], normal[0])),
                              sigma[0], math.radians(sigma[1]), "pillars", gate_views=1)

    def from_walls(self, points: np.ndarray, robot: Pose2D) -> GarageEstimate | None:
        """A corner from two perpendicular wall lines, or a guess from one."""
        g = self.g
        first = fit_line_ransac(points, int(g.ransac_iterations), g.ransac_band,
                                int(g.ransac_min_inliers), self.rng)
        if first is None:
            return None
        rest = points[np.abs((points - first.point) @ np.array([-first.direction[1],
                                                                 first.direction[0]]))
                      > g.ransac_band / 2]
        second = fit_line_ransac(rest, int(g.ransac_iterations), g.ransac_band,
                                 int(g.ransac_min_inliers), self.rng)
        if second is not None:
            cosine = min(1.0, abs(float(first.direction @ second.direction)))
            angle = math.degrees(math.acos(cosine))
            if abs(angle - 90.0) <= g.perpendicular_tolerance:
                return self._from_corner(first, second, points, robot)
        return self._from_one_wall(first, robot)

    def _from_corner(self, l1: Line, l2: Line, points: np.ndarray,
                     robot: Pose2D) -> GarageEstimate | None:
        # Intersection of the two lines.
        m = np.column_stack((l1.direction, -l2.direction))
        if abs(np.linalg.det(m)) < 1e-6:
            return None
        s, _ = np.linalg.solve(m, l2.point - l1.point)
        corner = l1.point + s * l1.direction
        # Each wall runs from the corner toward the side its points lie on.
        axes = []
        for line in (l1, l2):
            side = float(np.mean((line.inliers - corner) @ line.direction))
            axes.append(line.direction * (1.0 if side >= 0 else -1.0))
        lengths = [float(np.ptp((ln.inliers - corner) @ ax)) for ln, ax in zip((l1, l2), axes,
                                                                             strict=True)]
        back = int(np.argmax(lengths))
        if lengths[back] < self.g.back_wall_min_length:
            # The lengths do not decide: the write-up's rule, the back wall is the one more
            # across the line of sight ("more horizontal" in the image).
            to_robot = np.array([robot.x, robot.y]) - corner
            back = int(np.argmin([abs(float(ax @ to_robot)) for ax in axes]))
        side_axis = axes[1 - back]  # from the back wall's corner along a side wall: outward
        back_axis = axes[back]
        d, w = self.shape.outer_depth, self.shape.outer_width
        centre = corner + side_axis * d / 2 + back_axis * w / 2
        sigma = self.g.walls_sigma
        return GarageEstimate(Pose2D(float(centre[0]), float(centre[1]),
                                     math.atan2(side_axis[1], side_axis[0])),
                              sigma[0], math.radians(sigma[1]), "walls")

    def _from_one_wall(self, line: Line, robot: Pose2D) -> GarageEstimate:
        lo, hi = line.extent()
        mid = line.point + line.direction * (lo + hi) / 2
        normal = np.array([-line.direction[1], line.direction[0]])
        if normal @ (mid - np.array([robot.x, robot.y])) < 0:
            normal = -normal  # away from the robot: the garage is behind the wall it shows
        centre = mid + normal * self.shape.outer_depth / 2
        sigma = self.g.wall_sigma
        # Seen from outside, the entrance is unknown: assume the wall shown is the back.
        return GarageEstimate(Pose2D(float(centre[0]), float(centre[1]),
                                     math.atan2(normal[1], normal[0])),
                              sigma[0], math.radians(sigma[1]), "wall")

    # -- fusion ----------------------------------------------------------------------

    def add(self, new: GarageEstimate | None) -> GarageEstimate | None:
        """Fold one view's estimate in.

        A gate estimate replaces a walls-only one (only the pillars show the entrance),
        and walls never move a gate estimate. Estimates of one kind are fused by inverse
        variance, but the spread never falls below `fusion_floor` of a single view's:
        successive views share their errors. Estimates beyond the gate gather into a rival,
        which replaces the fused estimate once it has more views than it (and at least
        `replace_after`). Gate views that keep disagreeing with a gate estimate restart it
        (`_frame_moved`).
        """
        if new is None:
            return self.estimate
        old = self.estimate
        if old is None or (new.gate_known and not old.gate_known):
            self.estimate, self._rival = new, None
            return new
        if old.gate_known and not new.gate_known:
            return old
        if new.gate_known and self._frame_moved(old, new):
            return self.estimate
        if not self._agree(old, new):
            rival = self._rival
            self._rival = self._fuse(rival, new) if rival is not None and \
                self._agree(rival, new) else new
            if self._rival.views >= max(self.g.replace_after, old.views + 1):
                self.estimate, self._rival = self._rival, None
            return self.estimate
        self.estimate = self._fuse(old, new)
        return self.estimate

    def _frame_moved(self, old: GarageEstimate, new: GarageEstimate) -> bool:
        """Gate views that disagree with the gate estimate beyond both spreads
        (`reset_gate`) but within the fusion gate, `reset_views` in a row and to the same
        side (fused, they disagree too), mean the odometry frame moved under it (a push, a
        jump): the estimate restarts from them. Until then each is fused as usual; beyond
        the fusion gate a rival decides, as a wrong gate is likelier there."""
        g = self.g
        if not self._agree(old, new) or self._disagreement(old, new) <= g.reset_gate:
            self._disagreeing.clear()
            return False
        self._disagreeing.append(new)
        if len(self._disagreeing) < g.reset_views:
            return False
        views, self._disagreeing = self._disagreeing, []
        restart = views[0]
        for view in views[1:]:
            restart = self._fuse(restart, view)
        if self._disagreement(old, restart) <= g.reset_gate:
            return False  # strays to every side: noise, not a moved frame
        self.estimate, self._rival = restart, None
        return True

    @staticmethod
    def _disagreement(a: GarageEstimate, b: GarageEstimate) -> float:
        """Squared difference over the summed variances: chi-square, 3 degrees of freedom."""
        return (math.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) ** 2
                / (a.sigma_xy ** 2 + b.sigma_xy ** 2)
                + wrap_angle(a.pose.yaw - b.pose.yaw) ** 2 / (a.sigma_yaw ** 2 + b.sigma_yaw ** 2))

    def _agree(self, a: GarageEstimate, b: GarageEstimate) -> bool:
        gate_xy, gate_yaw = self.g.fusion_gate
        return math.hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) <= gate_xy and \
            abs(wrap_angle(a.pose.yaw - b.pose.yaw)) <= math.radians(gate_yaw)

    def _fuse(self, old: GarageEstimate, new: GarageEstimate) -> GarageEstimate:
        wo, wn = 1 / old.sigma_xy ** 2, 1 / new.sigma_xy ** 2
        yo, yn = 1 / old.sigma_yaw ** 2, 1 / new.sigma_yaw ** 2
        x = (wo * old.pose.x + wn * new.pose.x) / (wo + wn)
        y = (wo * old.pose.y + wn * new.pose.y) / (wo + wn)
        yaw = old.pose.yaw + yn / (yo + yn) * wrap_angle(new.pose.yaw - old.pose.yaw)
        floor = self.g.fusion_floor
        return GarageEstimate(
            Pose2D(x, y, wrap_angle(yaw)),
            max(math.sqrt(1 / (wo + wn)), floor * new.sigma_xy),
            max(math.sqrt(1 / (yo + yn)), floor * new.sigma_yaw),
            "fused", old.views + new.views, old.gate_views + new.gate_views)

    def add_view(self, pillars_world: list[tuple[float, float]], garage_points_world: np.ndarray,
                 robot: Pose2D) -> GarageEstimate | None:
        """Fold one view in: pillars when both are placed, else the walls."""
        estimate = None
        if len(pillars_world) == 2:
            estimate = self.from_pillars(pillars_world[0], pillars_world[1], robot,
                                         garage_points_world)
        known = self.estimate is not None and self.estimate.gate_known
        if estimate is None and not known and \
                len(garage_points_world) >= self.g.ransac_min_inliers:
            # Once the gate is known a wall estimate would weigh ~4 % against it: skip it.
            estimate = self.from_walls(garage_points_world, robot)
        self.add(estimate)
        if known and len(garage_points_world):
            self._align(garage_points_world, robot)
        return self.estimate

    def _align(self, points: np.ndarray, robot: Pose2D) -> None:
        """In front of the gate, the inner walls correct what the odometry got wrong since
        the gate was last seen (garage_alignment.py)."""
        g, old = self.g, self.estimate
        if not sees_inner_faces(old.pose, robot, self.shape, g.align_range):
            return
        aligned = align_to_walls(old.pose, old.sigma_xy, old.sigma_yaw, points, self.shape,
                                 g.align_gate, g.align_face_sigma, int(g.align_min_points),
                                 int(g.align_iterations))
        if aligned is None:
            return
        if old.source != "aligned" or self._aligned_from is None:
            self._aligned_from = old.pose
        if abs(wrap_angle(aligned.pose.yaw - self._aligned_from.yaw)) > \
                math.radians(g.align_max_turn):
            return  # more than a slip or a push turns it: walls matched to the wrong faces
        # Like fused views, aligned ones share their errors: the spread keeps its floor.
        floor_xy, floor_yaw = g.pillar_sigma
        self.estimate = GarageEstimate(
            aligned.pose, max(aligned.sigma_xy, g.fusion_floor * floor_xy),
            max(aligned.sigma_yaw, g.fusion_floor * math.radians(floor_yaw)), "aligned",
            old.views + 1, old.gate_views)
