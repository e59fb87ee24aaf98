"""One map for the whole mission, in the odometry frame.

The write-up rebuilt its map from each single view and so forgot what it had seen. Here
detections are fused into landmarks that persist when out of view; an obstacle is cleared
only when it should be in view, close, and is missed several times running. The planning
grid is rasterised from the landmarks and the garage estimate, inflated by the robot's
radius plus a margin, over an extent that grows with what is known, together with the
depth obstacle layer (`obstacle_layer`: walls, furniture, feet, what the emergency stop
found), less its cells on the believed garage. Beside it, the area the camera has looked
at (`viewed_area`): the map knows nothing of the rest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.garage_model import GarageShape, default_shape
from franklin_bt.core.geometry import Pose2D, half_view_angle, wrap_angles
from franklin_bt.skills.obstacle_layer import ObstacleLayer
from franklin_bt.skills.perception import Detections
from franklin_bt.skills.viewed_area import ViewedArea


@dataclass
class Landmark:
    colour: str
    x: float
    y: float
    seen: int = 1
    missed: int = 0
    variance: float = 0.0  # m^2, of the position in the odometry frame, per axis
    odometer: float = 0.0  # m the robot had driven when it was last seen
    seen_at: float | None = None  # s, the capture time of the view that last placed it
    seen_from: Pose2D | None = None  # the robot's pose (odometry frame) at that view
    disagreeing: list[tuple[float, float]] = field(default_factory=list)  # views in a row
    placed_at: float | None = None  # s, the capture time of the view that first placed it


@dataclass(frozen=True)
class Grid:
    """A boolean free-space grid: cell (i, j) has its centre at (x0 + j r, y0 + i r)."""

    free: np.ndarray
    x0: float
    y0: float
    resolution: float

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (int(round((y - self.y0) / self.resolution)),
                int(round((x - self.x0) / self.resolution)))

    def point(self, i: int, j: int) -> tuple[float, float]:
        return self.x0 + j * self.resolution, self.y0 + i * self.resolution

    def points(self, cells: np.ndarray) -> np.ndarray:
        return np.column_stack((self.x0 + cells[:, 1] * self.resolution,
                                self.y0 + cells[:, 0] * self.resolution))

    def is_free(self, x: float, y: float) -> bool:
        i, j = self.cell(x, y)
        return 0 <= i < self.free.shape[0] and 0 <= j < self.free.shape[1] and \
            bool(self.free[i, j])

    def nearest_free(self, x: float, y: float, search: float,
                     among: np.ndarray | None = None) -> tuple[float, float] | None:
        """The free cell nearest to (x, y) within `search` metres, or None; `among`: only
        of these cells (a mask, such as those the robot can reach)."""
        allowed = self.free if among is None else among
        i, j = self.cell(x, y)
        if 0 <= i < allowed.shape[0] and 0 <= j < allowed.shape[1] and allowed[i, j]:
            return x, y
        k = int(math.ceil(search / self.resolution))
        i0, j0 = max(0, i - k), max(0, j - k)
        window = allowed[i0:i + k + 1, j0:j + k + 1]
        ii, jj = np.nonzero(window)
        if ii.size == 0:
            return None
        d = (ii + i0 - i) ** 2 + (jj + j0 - j) ** 2
        best = int(np.argmin(d))
        if d[best] > k * k:
            return None
        return self.point(int(ii[best] + i0), int(jj[best] + j0))

    def reachable_from(self, x: float, y: float, search: float) -> np.ndarray:
        """Cells the robot's centre can reach from (x, y), or from the free cell nearest it
        within `search`: the planner's 8-connected moves, as a flood fill."""
        start = self.nearest_free(x, y, search)
        if start is None:
            return np.zeros(self.free.shape, dtype=bool)
        return connected(self.free, *self.cell(*start))


def connected(free: np.ndarray, i: int, j: int) -> np.ndarray:
    """The free cells 8-connected to cell (i, j) (free itself): a flood fill."""
    grid = free.astype(np.uint8)
    mask = np.zeros((grid.shape[0] + 2, grid.shape[1] + 2), dtype=np.uint8)
    cv2.floodFill(grid, mask, (j, i), 2, flags=8)
    return grid == 2


class WorldMap:
    """Obstacles remembered across views; the garage estimate is kept beside it."""

    def __init__(self, config: Config, garage: GarageShape | None = None,
                 camera: CameraModel | None = None) -> None:
        self.config = config
        self.m = config.mapping
        self.robot_radius = config.robot.radius
        self.obstacle_radius = config.perception.obstacle_radius
        self.garage_shape = garage or default_shape()
        self.obstacles: list[Landmark] = []
        self.version = 0  # bumped whenever the grid would change
        self.odometer = 0.0  # m driven, as the views' poses tell
        self._last_pose: Pose2D | None = None
        self.half_fov = half_view_angle(config.camera)
        self.viewed = ViewedArea(config)
        self.layer = ObstacleLayer(config, camera)
        self.garage_exclusion = float(config.obstacle_layer.garage_exclusion)
        # A detection this near a mover's cell is on the mover: the cells are on the
        # leg's surface, a cylinder's radius from where its centre is placed.
        self.mover_gap = self.obstacle_radius + float(config.obstacle_layer.mover_reach)
        self._layer_cache: tuple | None = None  # (layer version, garage pose, points, moving)
        self._hazards_taken = self._looks_taken = 0  # of the reports seen so far
        # The time and pose of each of the layer's views, by its number less one: where a
        # cell was last hit from, to judge it against the world's truth.
        self.layer_views: list[tuple[float | None, Pose2D]] = []

    def add_view(self, detections: Detections, pose: Pose2D,
                 garage: Pose2D | None = None, seen_at: float | None = None,
                 cloud: np.ndarray | None = None) -> None:
        """Fuse one view's placed obstacles, seen from the robot at `pose` at time
        `seen_at`, with the garage believed at `garage` (its walls hide what stands behind
        them); its `cloud`, as at the same moment, goes into the obstacle layer. Each
        landmark keeps the time and pose of the view that last placed it. An obstacle cut
        by the image's side updates the landmark it matches and starts none: the side
        hides its width and often its top, so a sliver of a box or of a person's leg looks
        like a cylinder's, while a cylinder close beside the robot is often seen there
        alone.

        Each landmark is a Kalman filter of a point that stands still in the world but
        drifts in the odometry frame: its variance grows by `landmark_drift`^2 per metre
        driven (odometry error is a random walk in distance), so after a wheel slip a few
        views move it to where it now is, while at rest views average the noise away.

        A colour on something the layer saw move (a walker's denim leg) is no landmark: it
        neither starts one nor moves one, and a landmark placed within the layer's
        `motion_window` that a mover's cells now surround is dropped (the leg was first
        seen standing)."""
        if self._last_pose is not None:
            self.odometer += math.hypot(pose.x - self._last_pose.x, pose.y - self._last_pose.y)
        self._last_pose = pose
        if cloud is not None:
            self.layer.add_view(cloud, pose, self.odometer, seen_at)
            self.layer_views.append((seen_at, pose))
            self._drop_movers(seen_at)
        measured = self.m.landmark_sigma ** 2
        matched: set[int] = set()
        placed: list[tuple[float, float]] = []
        for ob in detections.obstacles:
            if not ob.placed:
                continue
            x, y = pose.transform(ob.x, ob.y)
            best, best_d = None, self.m.association_gate
            for k, lm in enumerate(self.obstacles):
                d = math.hypot(lm.x - x, lm.y - y)
                if lm.colour == ob.colour and d < best_d and k not in matched:
                    best, best_d = k, d
            if best is None and not ob.whole:
                continue  # a blob cut by the image's side may be a sliver of anything
            if self.layer.moving_near(x, y, self.mover_gap):
                if best is not None:
                    matched.add(best)  # seen, but its place is not measured by a walker
                continue
            placed.append((x, y))
            if best is None:
                self.obstacles.append(Landmark(ob.colour, x, y, variance=measured,
                                               odometer=self.odometer, seen_at=seen_at,
                                               seen_from=pose, placed_at=seen_at))
                matched.add(len(self.obstacles) - 1)
                self.version += 1
                continue
            self._update(self.obstacles[best], x, y, measured)
            self.obstacles[best].seen_at, self.obstacles[best].seen_from = seen_at, pose
            matched.add(best)
            if best_d > self.m.resolution:
                self.version += 1
        self._clear_missed(pose, matched, garage)
        self.viewed.add_view(pose, placed)

    def _drop_movers(self, now: float | None) -> None:
        """Landmarks placed within the last `motion_window` with a mover's cells round them."""
        if now is None:
            return
        window = self.layer.motion_window
        keep = [lm for lm in self.obstacles if lm.placed_at is None or
                now - lm.placed_at > window or
                not self.layer.moving_near(lm.x, lm.y, self.mover_gap)]
        if len(keep) != len(self.obstacles):
            self.obstacles = keep
            self.version += 1

    def _update(self, lm: Landmark, x: float, y: float, measured: float) -> None:
        """The Kalman update of one landmark by one view at (x, y), unless the views show
        that the odometry frame moved under it (`_frame_moved`)."""
        predicted = lm.variance + self.m.landmark_drift ** 2 * (self.odometer - lm.odometer)
        if not self._frame_moved(lm, (x, y), predicted, measured):
            gain = predicted / (predicted + measured)
            lm.x += gain * (x - lm.x)
            lm.y += gain * (y - lm.y)
            lm.variance = (1.0 - gain) * predicted
        lm.odometer = self.odometer
        lm.seen += 1
        lm.missed = 0

    def _frame_moved(self, lm: Landmark, view: tuple[float, float], predicted: float,
                     measured: float) -> bool:
        """Views that disagree with a landmark beyond its spread (`reset_gate`),
        `reset_views` in a row and to the same side (their mean disagrees too), mean the
        odometry frame moved under it (a push, a jump): it restarts from them."""
        if not self._disagrees(lm, view, predicted + measured):
            lm.disagreeing.clear()
            return False
        lm.disagreeing.append(view)
        n = len(lm.disagreeing)
        if n < self.m.reset_views:
            return False
        mx, my = (float(v) for v in np.mean(lm.disagreeing, axis=0))
        lm.disagreeing.clear()
        if not self._disagrees(lm, (mx, my), predicted + measured / n):
            return False  # strays to every side: noise, not a moved frame
        lm.x, lm.y, lm.variance = mx, my, measured / n
        return True

    def _disagrees(self, lm: Landmark, point: tuple[float, float], spread: float) -> bool:
        """The squared innovation over its variance (chi-square, 2 degrees of freedom)."""
        return ((point[0] - lm.x) ** 2 + (point[1] - lm.y) ** 2) / spread > self.m.reset_gate

    def clear_behind(self, pose: Pose2D, distance: float,
                     garage_pose: Pose2D | None = None) -> bool:
        """Nothing known in the strip the robot sweeps reversing `distance`: the camera
        looks ahead, so the map is all there is to go on behind. The layer's cells on the
        garage believed at `garage_pose` are its walls, which a robot inside backs out
        between."""
        reach = self.robot_radius + self.m.obstacle_margin + self.obstacle_radius
        for lm in self.obstacles:
            x, y = pose.inverse_transform(lm.x, lm.y)
            if -distance - reach < x < reach and abs(y) < reach:
                return False
        # A cell is a piece of a wall or a leg, not a whole object: only those behind the
        # robot's centre count, or the wall it just bumped into would forbid backing away.
        reach = self.robot_radius + self.m.obstacle_margin
        cells = pose.inverse_transform_points(self.layer_points(garage_pose))
        return not np.any((cells[:, 0] > -distance - reach) & (cells[:, 0] < 0.0) &
                          (np.abs(cells[:, 1]) < reach))

    def path_blocked(self, path: np.ndarray, garage_pose: Pose2D | None) -> bool:
        """The obstacle layer has a cell nearer the path than the planner keeps (the
        robot's radius and the margin): a wall or a leg seen since it was planned."""
        return bool(len(self.path_blockers(path, garage_pose)))

    def path_blockers(self, path: np.ndarray, garage_pose: Pose2D | None) -> np.ndarray:
        """Whether each of the layer's cells nearer the path than the planner keeps is a
        mover's (rule 5; kept `mover_margin` farther from): none, nothing blocks it; all,
        only movers do (a person crossing), which is worth waiting for."""
        cells, moving = self._layer(garage_pose)
        if not len(cells) or path is None or not len(path):
            return moving[:0]
        reach = self.robot_radius + self.m.obstacle_margin
        farthest = reach + (self.m.mover_margin if moving.any() else 0.0)
        lo, hi = path.min(axis=0) - farthest, path.max(axis=0) + farthest
        boxed = np.flatnonzero(np.all((cells >= lo) & (cells <= hi), axis=1))
        if not len(boxed):
            return moving[:0]
        points = path[::max(1, int(self.layer.res / self.m.resolution))]
        gaps = np.hypot(points[:, None, 0] - cells[None, boxed, 0],
                        points[:, None, 1] - cells[None, boxed, 1])
        kept = reach + self.m.mover_margin * moving[boxed]
        return moving[boxed[gaps.min(axis=0) < kept]]

    def layer_points(self, garage_pose: Pose2D | None) -> np.ndarray:
        """Where the obstacle layer's occupied cells were hit (N, 2), less those within
        `garage_exclusion` of the garage believed at `garage_pose`: its walls, which the
        garage model draws."""
        return self._layer(garage_pose)[0]

    def _layer(self, garage_pose: Pose2D | None) -> tuple[np.ndarray, np.ndarray]:
        """`layer_points`, and whether each is a mover's cell."""
        key = (self.layer.version, garage_pose)
        if self._layer_cache is not None and self._layer_cache[:2] == key:
            return self._layer_cache[2:]
        points = self.layer.occupied_points()
        moving = self.layer.occupied_moving() if self.layer.track_movers else \
            np.zeros(len(points), dtype=bool)
        if garage_pose is not None and len(points):
            outside = self.garage_shape.footprint(garage_pose).distances(points[:, 0],
                                                                         points[:, 1])
            keep = outside > self.garage_exclusion
            points, moving = points[keep], moving[keep]
        self._layer_cache = (*key, points, moving)
        return points, moving

    def obstacle_on(self, path: np.ndarray, clearance: float) -> Landmark | None:
        """A coloured obstacle that the path, from the robot at its first point, passes
        nearer than `clearance` beyond touching and nearer than the robot stands now: where
        the robot must keep to a fixed line (into the garage) and cannot go round, but may
        leave an obstacle it stands close to. The emergency stop's cloud points are left
        out (they are in the obstacle layer): near the garage they may be its own walls."""
        reach = self.obstacle_radius + self.robot_radius + clearance
        for lm in self.obstacles:
            if not len(path):
                continue
            d = np.hypot(path[:, 0] - lm.x, path[:, 1] - lm.y)
            if d.min() < min(reach, d[0]):
                return lm
        return None

    def take_reports(self, hazards: tuple[tuple[float, float], ...],
                     looks: tuple[Pose2D, ...]) -> None:
        """What other leaves found since the last call, from their append-only lists: the
        emergency stop's hazards, the navigator's finished looks."""
        for x, y in hazards[self._hazards_taken:]:
            self.add_hazard(x, y)
        for pose in looks[self._looks_taken:]:
            self.viewed.add_look(pose)
        self._hazards_taken, self._looks_taken = len(hazards), len(looks)

    def add_hazard(self, x: float, y: float) -> None:
        """Something the raw cloud found in the robot's way (the emergency stop): an obstacle
        of no known colour, in the obstacle layer, which clears it once seen through."""
        self.layer.add_hazard(x, y, self.odometer)

    def _clear_missed(self, pose: Pose2D, matched: set[int], garage: Pose2D | None) -> None:
        keep = []
        margin = math.radians(self.m.clear_fov_margin)
        for k, lm in enumerate(self.obstacles):
            if k not in matched:
                lx, ly = pose.inverse_transform(lm.x, lm.y)
                expected = lx > 0.5 and math.hypot(lx, ly) < self.m.clear_range and \
                    abs(math.atan2(ly, lx)) < self.half_fov - margin and \
                    not self._hidden(pose, lm) and not self._behind_garage(pose, lm, garage)
                lm.missed = lm.missed + 1 if expected else lm.missed
            if lm.missed < self.m.clear_after:
                keep.append(lm)
            else:
                self.version += 1
        self.obstacles = keep

    def _behind_garage(self, pose: Pose2D, landmark: Landmark, garage: Pose2D | None) -> bool:
        """The garage's walls, as tall as an obstacle, stand on the line of sight. A
        landmark placed on the garage itself is no obstacle hidden by it (a stray colour
        on its walls): that one may be cleared."""
        if garage is None:
            return False
        footprint = self.garage_shape.footprint(garage)
        if footprint.distance(landmark.x, landmark.y) == 0.0:
            return False
        steps = np.linspace(0.0, 1.0, self.m.sight_samples)[:, None]
        sight = np.array([pose.x, pose.y]) + steps * [landmark.x - pose.x, landmark.y - pose.y]
        local = Pose2D(footprint.cx, footprint.cy, footprint.yaw).inverse_transform_points(sight)
        return bool(np.any((np.abs(local[:, 0]) <= footprint.half_x) &
                           (np.abs(local[:, 1]) <= footprint.half_y)))

    def _hidden(self, pose: Pose2D, landmark: Landmark) -> bool:
        """Behind a nearer known obstacle, or behind the depth layer's cells (a person, a
        chair, a box): not seeing it then is no evidence it is gone."""
        lx, ly = pose.inverse_transform(landmark.x, landmark.y)
        far, bearing = math.hypot(lx, ly), math.atan2(ly, lx)
        for other in self.obstacles:
            if other is landmark:
                continue
            ox, oy = pose.inverse_transform(other.x, other.y)
            near = math.hypot(ox, oy)
            if near >= far or near <= self.obstacle_radius:
                continue
            # Angular half-widths of both cylinders, and a margin for placing errors.
            reach = math.asin(min(1.0, self.obstacle_radius / near)) + \
                math.asin(min(1.0, self.obstacle_radius / far)) + \
                math.radians(self.m.occlusion_margin)
            if abs(math.atan2(oy, ox) - bearing) < reach:
                return True
        return self._behind_cells(pose, far, bearing)

    def _behind_cells(self, pose: Pose2D, far: float, bearing: float) -> bool:
        """A depth-layer cell stands on the line of sight to a landmark at range `far` and
        `bearing`, at least `occluder_gap` nearer than its face, within the landmark's
        angular half-width, the cell's and `occlusion_margin`."""
        cells = self.layer.occupied_points()
        if not len(cells):
            return False
        local = pose.inverse_transform_points(cells)
        near = np.hypot(local[:, 0], local[:, 1])
        front = (near > 0.0) & (near < far - self.obstacle_radius - self.m.occluder_gap)
        if not np.any(front):
            return False
        near, local = near[front], local[front]
        off = np.abs(wrap_angles(np.arctan2(local[:, 1], local[:, 0]) - bearing))
        reach = math.asin(min(1.0, self.obstacle_radius / far)) + \
            np.arctan2(0.5 * self.layer.res, near) + math.radians(self.m.occlusion_margin)
        return bool(np.any(off < reach))

    def viewed_cells(self, grid: Grid) -> np.ndarray:
        """Which of the grid's cells the camera has looked at (the map pictures tint the
        rest)."""
        rows, cols = np.indices(grid.free.shape)
        return self.viewed.viewed_at(grid.x0 + cols * grid.resolution,
                                     grid.y0 + rows * grid.resolution)

    def grid(self, pose: Pose2D, garage_pose: Pose2D | None,
             extra_points: tuple[tuple[float, float], ...] = (),
             garage_margin: float | None = None) -> Grid:
        """Free space for the robot's centre over everything known plus a border."""
        res, border = self.m.resolution, self.m.border
        xs = [pose.x, *(lm.x for lm in self.obstacles), *(p[0] for p in extra_points)]
        ys = [pose.y, *(lm.y for lm in self.obstacles), *(p[1] for p in extra_points)]
        if garage_pose is not None:
            xs.append(garage_pose.x)
            ys.append(garage_pose.y)
        x0, y0 = min(xs) - border, min(ys) - border
        w = int(math.ceil((max(xs) + border - x0) / res)) + 1
        h = int(math.ceil((max(ys) + border - y0) / res)) + 1
        blocked = np.zeros((h, w), dtype=np.uint8)
        reach = self.obstacle_radius + self.robot_radius + self.m.obstacle_margin
        for lm in self.obstacles:
            centre = (int(round((lm.x - x0) / res)), int(round((lm.y - y0) / res)))
            cv2.circle(blocked, centre, int(math.ceil(reach / res)), 1, -1)
        self._draw_layer(blocked, garage_pose, x0, y0, res)
        if garage_pose is not None:
            margin = self.m.garage_margin if garage_margin is None else garage_margin
            self._draw_garage(blocked, garage_pose, x0, y0, res, self.robot_radius + margin)
        return Grid(blocked == 0, x0, y0, res)

    def _draw_layer(self, blocked, garage_pose, x0, y0, res) -> None:
        """The layer's cells, each grown by the robot's radius and the obstacle margin (a
        distance transform: walls are thousands of cells), a mover's by `mover_margin`
        more. The transform is exact (Euclidean) and runs over the cells' bounding box grown
        by the reach only: no cell beyond it is within reach."""
        h, w = blocked.shape
        points, moving = self._layer(garage_pose)
        cells = np.round((points - [x0, y0]) / res).astype(np.int64)
        inside = (cells[:, 0] >= 0) & (cells[:, 0] < w) & (cells[:, 1] >= 0) & \
            (cells[:, 1] < h)
        cells, moving = cells[inside], moving[inside]
        reach = self.robot_radius + self.m.obstacle_margin
        for some, grown in ((cells, reach), (cells[moving], reach + self.m.mover_margin)):
            if not len(some):
                continue
            pad = int(math.ceil(grown / res)) + 1
            u0, v0 = np.maximum(some.min(axis=0) - pad, 0)
            u1, v1 = np.minimum(some.max(axis=0) + pad + 1, (w, h))
            empty = np.ones((v1 - v0, u1 - u0), dtype=np.uint8)
            empty[some[:, 1] - v0, some[:, 0] - u0] = 0
            gap = cv2.distanceTransform(empty, cv2.DIST_L2, cv2.DIST_MASK_PRECISE) * res
            blocked[v0:v1, u0:u1][gap <= grown] = 1

    def _draw_garage(self, blocked, garage_pose, x0, y0, res, inflate) -> None:
        """Each wall piece grown by `inflate` (rounded corners), so the interior stays open
        when the inflation is smaller than the interior's half width."""
        for rect in self.garage_shape.parts(garage_pose).values():
            corners = rect.corners()
            pts = np.round((corners - [x0, y0]) / res).astype(np.int32)
            cv2.fillConvexPoly(blocked, pts, 1)
            thickness = 2 * int(math.ceil(inflate / res)) + 1
            cv2.polylines(blocked, [pts], True, 1, thickness)
