"""What stands on the floor, whatever its colour: an obstacle layer from the depth cloud.

The coloured landmarks know the cylinders and the garage; room walls, chair legs, feet and
boxes are known only to this layer. It works like Nav2's costmap obstacle layer, on a
grid in the odometry frame centred where the mission started:

1. Each view's cloud is taken to the floor frame. A point higher than the floor band and
   lower than the robot's top (the emergency stop's own band, `safety.floor_clearance`
   to `safety.top`), within `max_range`, is a hit; a cell with `min_points` hits in one
   view is marked occupied.
2. Free space is ray-traced: along each bearing of the view, the cells between the
   nearest point the camera measured and the nearest of (the farthest floor point, the
   nearest hit less a cell) lose one step of evidence. A cell marked needs `clear_views`
   such views to be free again, so one noisy view does not open a wall.
3. What is out of view, below the view, or nearer than the sensor's minimum range is
   remembered: no ray passes there.
4. Drift. A cell keeps the odometer reading of its last hit. Odometry drifts with
   distance driven, so a cell not hit again for `forget_distance` metres is forgotten;
   the robot's own disc is cleared on every view (nothing stands where it stands). After
   a slip or a push, what is in view is marked where it now is and its old cells are
   seen through and cleared within `clear_views` views; old cells out of view stay until
   forgotten, and where one falls in the robot's way the navigator's goal and start
   corrections move it out (`mapping.goal_search`).

The garage's own walls are in the layer too; the map leaves out the cells near the
believed garage (`garage_exclusion`), whose walls it draws from the garage model.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, half_view_angle


class ObstacleLayer:
    """The layer's grid, marked and cleared by views and the emergency stop's reports."""

    def __init__(self, config: Config, camera: CameraModel | None = None) -> None:
        o = config.obstacle_layer
        self.res = float(o.resolution)
        n = int(math.ceil(o.extent / self.res))
        self.half = n * self.res / 2.0
        self.evidence = np.zeros((n, n), dtype=np.int8)  # views of clear space still needed
        self.hit_odometer = np.zeros((n, n), dtype=np.float32)  # m driven at the last hit
        # Where in its cell the last view's hits were (their mean): a wall's face to within
        # the depth noise, not to half a cell.
        self.hit_x = np.zeros((n, n), dtype=np.float32)
        self.hit_y = np.zeros((n, n), dtype=np.float32)
        self.floor, self.top = float(config.safety.floor_clearance), float(config.safety.top)
        self.stride = int(o.cloud_stride)
        self.max_range = float(o.max_range)
        self.min_points = int(o.min_points)
        self.hold = int(o.clear_views)
        self.forget_distance = float(o.forget_distance)
        self.own_radius = float(config.robot.radius) - self.res
        self.camera = camera or CameraModel.from_config(config)
        self.half_fov = half_view_angle(config.camera)
        self.bearing_step = math.radians(float(o.bearing_step))
        self.bins = int(math.ceil(2 * self.half_fov / self.bearing_step)) + 1
        self.step = self.res / 2.0  # along each ray
        self.steps = np.arange(0.0, self.max_range + self.step, self.step)
        self.version = 0  # bumped whenever a cell turns occupied or free
        self._checked_at = 0.0  # odometer at the last look for cells to forget
        self.hazards = 0  # cells the emergency stop marked

    def add_view(self, cloud: np.ndarray, pose: Pose2D, odometer: float) -> None:
        """One organised cloud (H, W, 3, optical frame, NaN: no depth) seen from `pose`
        after `odometer` metres driven: clear what it sees through, then mark its hits."""
        changed = self._forget(odometer) | self._clear_disc(pose)
        k = self.stride
        sample = self.camera.optical_to_robot(cloud[::k, ::k]).reshape(-1, 3)
        sample = sample[np.isfinite(sample[:, 2])]
        fx, lx = sample[:, 0] - self.camera.mount_x, sample[:, 1] - self.camera.mount_y
        reach = np.hypot(fx, lx)
        keep = (reach <= self.max_range) & (fx > 0.0)
        sample, fx, lx, reach = sample[keep], fx[keep], lx[keep], reach[keep]
        up = sample[:, 2]
        hit = (up > self.floor) & (up < self.top)
        bearing = np.clip(np.floor((np.arctan2(lx, fx) + self.half_fov) / self.bearing_step),
                          0, self.bins - 1).astype(np.int64)
        changed |= self._clear_rays(pose, bearing, reach, hit, up <= self.floor)
        changed |= self._mark(pose.transform_points(sample[hit, :2]), odometer,
                              self.min_points)
        if changed:
            self.version += 1

    def add_hazard(self, x: float, y: float, odometer: float) -> None:
        """Something the emergency stop found in the robot's way."""
        self.hazards += 1
        self._mark(np.array([[x, y]]), odometer, 1)
        self.version += 1

    def occupied_points(self) -> np.ndarray:
        """Where the occupied cells were hit (N, 2), odometry frame."""
        i, j = np.nonzero(self.evidence)
        return np.column_stack((self.hit_x[i, j], self.hit_y[i, j])).astype(float)

    def _cells(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Row and column of each point (rows are x, columns y) and which fall inside."""
        n = self.evidence.shape[0]
        i = np.floor((xy[:, 0] + self.half) / self.res).astype(np.int64)
        j = np.floor((xy[:, 1] + self.half) / self.res).astype(np.int64)
        inside = (i >= 0) & (i < n) & (j >= 0) & (j < n)
        return i[inside], j[inside], inside

    def _mark(self, xy: np.ndarray, odometer: float, min_points: int) -> bool:
        """Cells with `min_points` of `xy` occupied; whether one was free."""
        i, j, inside = self._cells(xy)
        if not len(i):
            return False
        n = self.evidence.shape[0]
        cells, which, counts = np.unique(i * n + j, return_inverse=True, return_counts=True)
        keep = counts >= min_points
        mean_x = np.bincount(which, weights=xy[inside, 0])[keep] / counts[keep]
        mean_y = np.bincount(which, weights=xy[inside, 1])[keep] / counts[keep]
        ci, cj = cells[keep] // n, cells[keep] % n
        was_free = bool(np.any(self.evidence[ci, cj] == 0))
        self.evidence[ci, cj] = self.hold
        self.hit_odometer[ci, cj] = odometer
        self.hit_x[ci, cj], self.hit_y[ci, cj] = mean_x, mean_y
        return was_free

    def _clear_rays(self, pose: Pose2D, bearing: np.ndarray, reach: np.ndarray,
                    hit: np.ndarray, floor: np.ndarray) -> bool:
        """Per bearing bin, from the nearest measured point to the farthest floor point,
        but short of the nearest hit by a cell: one step of evidence less. The ranges are
        taken in ray steps, as a table of which steps of which bin hold a point of each
        kind. Whether a cell turned free."""
        step = np.minimum(np.round(reach / self.step).astype(np.int64), len(self.steps) - 1)
        table = np.zeros((3, self.bins, len(self.steps)), dtype=bool)
        table[0, bearing, step] = True
        table[1, bearing[floor], step[floor]] = True
        table[2, bearing[hit], step[hit]] = True
        seen = table.any(axis=2)
        last = len(self.steps) - 1
        near = np.where(seen[0], np.argmax(table[0], axis=1), last + 1)
        far = np.where(seen[1], last - np.argmax(table[1, :, ::-1], axis=1), -1)
        first_hit = np.where(seen[2], np.argmax(table[2], axis=1), last + 1)
        end = np.minimum(far, first_hit - 2)  # a cell (two steps) short of the hit
        rays = np.flatnonzero(end > near)
        if not len(rays):
            return False
        angle = (rays + 0.5) * self.bearing_step - self.half_fov
        index = np.arange(len(self.steps))[None, :]
        on = (index >= near[rays, None]) & (index <= end[rays, None])
        along = self.steps[None, :]
        fx = self.camera.mount_x + along * np.cos(angle)[:, None]
        lx = self.camera.mount_y + along * np.sin(angle)[:, None]
        xy = pose.transform_points(np.column_stack((fx[on], lx[on])))
        i, j, _ = self._cells(xy)
        before = self.evidence[i, j]
        self.evidence[i, j] = np.maximum(before - 1, 0)
        return bool(np.any(before == 1))

    def _clear_disc(self, pose: Pose2D) -> bool:
        """The robot's own disc is free; whether a cell there was not."""
        r = self.own_radius
        i0, j0, _ = self._cells(np.array([[pose.x - r, pose.y - r]]))
        i1, j1, _ = self._cells(np.array([[pose.x + r, pose.y + r]]))
        if not (len(i0) and len(i1)):
            return False
        rows, cols = np.arange(i0[0], i1[0] + 1), np.arange(j0[0], j1[0] + 1)
        xs = (rows + 0.5) * self.res - self.half - pose.x
        ys = (cols + 0.5) * self.res - self.half - pose.y
        inside = np.hypot(xs[:, None], ys[None, :]) <= r
        window = self.evidence[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]
        was_marked = bool(np.any(window[inside]))
        window[inside] = 0
        return was_marked

    def _forget(self, odometer: float) -> bool:
        """Cells not hit for `forget_distance` of driving are free; whether there were.
        Looked for once a cell's width of driving, not at every view at rest."""
        if odometer - self._checked_at < self.res:
            return False
        self._checked_at = odometer
        marked = np.flatnonzero(self.evidence)
        stale = marked[odometer - self.hit_odometer.flat[marked] > self.forget_distance]
        self.evidence.flat[stale] = 0
        return bool(len(stale))
