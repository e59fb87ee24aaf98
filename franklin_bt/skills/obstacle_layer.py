"""What stands on the floor, whatever its colour: an obstacle layer from the depth cloud.

The coloured landmarks know the cylinders and the garage; room walls, chair legs, feet and
boxes are known only to this layer. It works like Nav2's costmap obstacle layer, on a
grid in the odometry frame centred where the mission started:

1. Each view's cloud is taken to the floor frame. A point higher than the floor band and
   lower than the robot's top (the emergency stop's own band, `safety.floor_clearance`
   to `safety.top`), within `max_range`, is a hit; a cell with `min_points` hits in one
   view is marked occupied (fewer are isolated points). A point farther from each of its
   neighbours in the row than `flying_gap` (the depth noise allows, scaled by range
   squared) is a flying pixel, a mix of a depth edge's two sides, and is left out: the
   D435's flying pixels behind a cylinder, in the same columns view after view, would
   otherwise wall in the space behind it.
2. Free space is ray-traced: along each bearing of the view, the cells between the
   nearest point the camera measured and the nearest of (the farthest floor point, the
   nearest hit less a cell) lose one step of evidence. A cell hit in two views needs
   `clear_views` such views to be free again, so one noisy view does not open a wall; a
   cell hit in one view only is free after one (a ghost cluster, a cell of flying pixels
   behind a cylinder). Where the camera measured nothing (an occlusion shadow, a dark
   or shiny surface without depth) no ray passes, so nothing is cleared there.
3. What is out of view, below the view, or nearer than the sensor's minimum range is
   remembered: no ray passes there.
4. Drift. A cell keeps the odometer reading of its last hit. Odometry drifts with
   distance driven, so a cell not hit again for `forget_distance` metres is forgotten;
   the robot's own disc is cleared on every view (nothing stands where it stands). After
   a slip or a push, what is in view is marked where it now is and its old cells are
   seen through and cleared within `clear_views` views; old cells out of view stay until
   forgotten, and where one falls in the robot's way the navigator's goal and start
   corrections move it out (`mapping.goal_search`).
5. Things that move, when `forget_movers` is on (it is off by default). A cell hit now
   that rays have seen as floor since it was last occupied for `settle_views` views or
   more, first longer than `motion_window` ago, is something that walked in, unless a
   cell within `settled_gap` of it was occupied before this view (a wall's face, grown
   by noise or shifted by the pose's error while turning). A briefer occupancy (a
   swinging leg) does not restart its time as floor. Rays count as seeing floor only
   short of a depth edge (a flying pixel's near side), of the range's end, and of the
   view's sides (`side_margin`), where a thing coming into view is cut off. Such a cell
   is a mover's, and so are this view's hits within `mover_reach` of it (the other leg),
   and of those among them that are new in this view, in turn.
   A mover's cell is forgotten `mover_memory` after its last hit, in view or not: a
   person who walked on out of view leaves no trail. A thing first seen standing, or
   walking over floor never seen empty, is kept by rules 1-4.
6. Age, when `cell_memory` is set (it is 0, off, by default). A cell not hit for
   `cell_memory` seconds is forgotten, unless it lies within `memory_keep_near` of the
   robot, as Nav2's spatio-temporal voxel layer lets its voxels decay: a person seen
   standing who walked off while the robot looked elsewhere leaves cells that nothing
   else clears, and nothing in a view tells them from a box's. What the robot needs again
   it sees again as it turns to drive there; beside it, out of view or nearer than the
   camera's minimum range, it keeps what it saw.

The garage's own walls are in the layer too; the map leaves out the cells near the
believed garage (`garage_exclusion`), whose walls it draws from the garage model.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, half_view_angle
from franklin_bt.core.lazy_jit import array, compiled


class ObstacleLayer:
    """The layer's grid, marked and cleared by views and the emergency stop's reports."""

    def __init__(self, config: Config, camera: CameraModel | None = None) -> None:
        o = config.obstacle_layer
        self.res = float(o.resolution)
        n = int(math.ceil(o.extent / self.res))
        self.half = n * self.res / 2.0
        self.evidence = np.zeros((n, n), dtype=np.int8)  # views of clear space still needed
        self.hit_odometer = np.zeros((n, n), dtype=np.float32)  # m driven at the last hit
        self.hit_view = np.zeros((n, n), dtype=np.int64)  # the view of the last hit (1, 2 ..)
        # Where in its cell the last view's hits were (their mean): a wall's face to within
        # the depth noise, not to half a cell.
        self.hit_x = np.zeros((n, n), dtype=np.float32)
        self.hit_y = np.zeros((n, n), dtype=np.float32)
        self.floor, self.top = float(config.safety.floor_clearance), float(config.safety.top)
        self.stride = int(o.cloud_stride)
        self.max_range = float(o.max_range)
        self.min_points = int(o.min_points)
        self.flying_gap = float(o.flying_gap)
        self.hold = int(o.clear_views)
        self.forget_distance = float(o.forget_distance)
        self.motion_window = float(o.motion_window)
        self.mover_reach = int(round(float(o.mover_reach) / self.res))  # in cells
        self.settled_reach = int(round(float(o.settled_gap) / self.res))  # in cells
        self.mover_memory = float(o.mover_memory)
        self.cell_memory = float(o.cell_memory)
        self.keep_near = float(o.memory_keep_near)
        self.own_radius = float(config.robot.radius) - self.res
        self.camera = camera or CameraModel.from_config(config)
        self.half_fov = half_view_angle(config.camera)
        self.bearing_step = math.radians(float(o.bearing_step))
        self.bins = int(math.ceil(2 * self.half_fov / self.bearing_step)) + 1
        self.step = self.res / 2.0  # along each ray
        self.steps = np.arange(0.0, self.max_range + self.step, self.step)
        ray_angle = (np.arange(self.bins) + 0.5) * self.bearing_step - self.half_fov
        self._ray_cos, self._ray_sin = np.cos(ray_angle), np.sin(ray_angle)
        # Scratch of the compiled update: the view that last cleared each cell (a ray
        # clears a cell once a view), and one view's hits per cell, zeroed after use.
        self._views = 0
        self._cleared_in = np.zeros((n, n), dtype=np.int64)
        self._count = np.zeros((n, n), dtype=np.int64)
        self._sum_x = np.zeros((n, n), dtype=np.float64)
        self._sum_y = np.zeros((n, n), dtype=np.float64)
        # Times (s, the views' capture clock; -inf: never) a ray first saw each cell as
        # floor since it was last occupied, it turned free after a settled occupancy, it
        # turned occupied, it was last hit; whether it is a mover's, and the flat indices
        # of the cells tagged a mover's (some maybe freed since).
        self.free_at = np.full((n, n), -np.inf)
        self.vacated_at = np.full((n, n), -np.inf)
        self.since = np.full((n, n), -np.inf)
        self.hit_time = np.full((n, n), -np.inf)
        self.mover = np.zeros((n, n), dtype=np.int8)
        self.hits = np.zeros((n, n), dtype=np.int16)  # views that hit it since it turned occupied
        self.settle_views = int(o.settle_views)
        self.track_movers = bool(o.forget_movers)  # rule 5 on or off
        self.side_margin = math.radians(float(o.side_margin))
        self._movers = np.zeros(0, dtype=np.int64)
        self._now = math.nan  # the newest view's time
        self.version = 0  # bumped whenever a cell turns occupied or free
        self._checked_at = 0.0  # odometer at the last look for cells to forget
        self.hazards = 0  # cells the emergency stop marked
        self.hazard_views: list[tuple[float, float, int]] = []  # each (x, y, views then)

    def add_view(self, cloud: np.ndarray, pose: Pose2D, odometer: float,
                 seen_at: float | None = None) -> None:
        """One organised cloud (H, W, 3, optical frame, NaN: no depth) seen from `pose`
        after `odometer` metres driven, captured at `seen_at` (None: no clock, so nothing
        is taken for a mover): clear what it sees through, then mark its hits."""
        now = math.nan if seen_at is None else float(seen_at)
        self._now = now
        changed = self._forget(odometer) | self._clear_disc(pose) | \
            self._forget_movers(now) | self._forget_old(now, pose)
        k = self.stride
        sample = cloud[::k, ::k]
        # Each sampled point's neighbours in its row, a pixel to either side: the left one
        # of column q k is column q k - 1 (so index q - 1 here), the right one q k + 1.
        left, right = cloud[::k, k - 1::k, 2], cloud[::k, 1::k, 2]
        real = sample.dtype.type  # the camera's constants in the cloud's own precision
        cam = self.camera
        tilt = np.array([math.sin(cam.pitch), math.cos(cam.pitch)], dtype=sample.dtype)
        mount = np.array([cam.mount_x, cam.mount_y, cam.mount_z], dtype=sample.dtype)
        self._views += 1
        tagged = np.empty(sample.shape[0] * sample.shape[1] if self.track_movers else 0,
                          dtype=np.int64)
        viewed, n_tagged = _add_view(
            sample, left, right, real(self.flying_gap), tilt, mount, real(self.half_fov),
            real(self.bearing_step), real(self.step), real(self.max_range), real(self.floor),
            real(self.top),
            self.bins, self.steps, self._ray_cos, self._ray_sin, cam.mount_x, cam.mount_y,
            pose.x, pose.y, math.cos(pose.yaw), math.sin(pose.yaw), self.half, self.res,
            self.min_points, self.hold, odometer, self._views, self.evidence,
            self.hit_odometer, self.hit_view, self.hit_x, self.hit_y, self._cleared_in,
            self._count, self._sum_x, self._sum_y, now, self.motion_window, self.mover_reach,
            self.free_at, self.vacated_at, self.since, self.hit_time, self.mover, self.hits,
            tagged, self.track_movers, real(self.side_margin), self.settle_views,
            self.settled_reach)
        if n_tagged:
            self._movers = np.union1d(self._movers, tagged[:n_tagged])
        if changed or viewed:
            self.version += 1

    def add_hazard(self, x: float, y: float, odometer: float) -> None:
        """Something the emergency stop found in the robot's way; a mover's, as of the
        newest view, where a mover's cell is within `mover_reach` of it (a person who
        stepped in front)."""
        self.hazards += 1
        self.hazard_views.append((x, y, self._views))
        self._mark(np.array([[x, y]]), odometer, 1)
        if self.moving_near(x, y, (self.mover_reach + 1) * self.res):
            i, j, _ = self._cells(np.array([[x, y]]))
            if len(i):
                self.mover[i[0], j[0]] = 1
                self._movers = np.union1d(self._movers,
                                             [i[0] * self.evidence.shape[0] + j[0]])
        self.version += 1

    def moving_near(self, x: float, y: float, radius: float) -> bool:
        """Whether a mover's occupied cell was hit within `radius` of (x, y)."""
        if not len(self._movers):
            return False
        live = self._movers[self._live_movers()]
        gaps = np.hypot(self.hit_x.flat[live] - x, self.hit_y.flat[live] - y)
        return bool(np.any(gaps <= radius))

    def occupied_points(self) -> np.ndarray:
        """Where the occupied cells were hit (N, 2), odometry frame."""
        cells = self._occupied()
        return np.column_stack((self.hit_x.flat[cells], self.hit_y.flat[cells])).astype(float)

    def occupied_moving(self) -> np.ndarray:
        """Whether each occupied cell is a mover's, in `occupied_points`' order."""
        return self.mover.flat[self._occupied()].astype(bool)

    def occupied_views(self) -> np.ndarray:
        """The view (1, 2, ..; for a hazard the view before it) that last hit each
        occupied cell, in `occupied_points`' order."""
        return self.hit_view.flat[self._occupied()]

    def _occupied(self) -> np.ndarray:
        """The occupied cells' flat indices, in row-major order (numpy finds the nonzero
        entries of a bool array several times faster than of an int8 one)."""
        return np.flatnonzero(self.evidence != 0)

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
        self.hit_view[ci, cj] = self._views
        self.hit_time[ci, cj] = self._now
        self.hit_x[ci, cj], self.hit_y[ci, cj] = mean_x, mean_y
        return was_free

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
        marked = self._occupied()
        stale = marked[odometer - self.hit_odometer.flat[marked] > self.forget_distance]
        self.evidence.flat[stale] = 0
        return bool(len(stale))

    def _forget_old(self, now: float, pose: Pose2D) -> bool:
        """Cells farther than `memory_keep_near` from the robot and not hit for
        `cell_memory` seconds (0: never) are free; whether there were."""
        if self.cell_memory <= 0.0 or math.isnan(now):
            return False
        marked = self._occupied()
        old = marked[now - self.hit_time.flat[marked] > self.cell_memory]
        far = np.hypot(self.hit_x.flat[old] - pose.x, self.hit_y.flat[old] - pose.y) > \
            self.keep_near
        self.evidence.flat[old[far]] = 0
        return bool(np.any(far))

    def _live_movers(self) -> np.ndarray:
        """Which of the tagged cells are still occupied and a mover's."""
        cells = self._movers
        return (self.evidence.flat[cells] > 0) & (self.mover.flat[cells] == 1)

    def _forget_movers(self, now: float) -> bool:
        """A mover's cells not hit for `mover_memory` are free; whether there were. Cells
        no longer a mover's (seen through, forgotten) leave the list."""
        cells = self._movers
        if not len(cells):
            return False
        live = self._live_movers()
        stale = live & (now - self.hit_time.flat[cells] > self.mover_memory)
        gone = cells[stale]
        self.evidence.flat[gone] = 0
        self.mover.flat[gone] = 0
        self._movers = cells[live & ~stale]
        return bool(len(gone))


@compiled(cache=True, nogil=True, error_model="numpy", warm=[(
    array("float32", 3, "A", readonly=True), *[array("float32", 2, "A", readonly=True)] * 2,
    "float32", array("float32", 1), array("float32", 1),
    *["float32"] * 6, "int64", *[array("float64", 1)] * 3, *["float64"] * 8,
    "int64", "int64", "float64", "int64", array("int8", 2), array("float32", 2),
    array("int64", 2), *[array("float32", 2)] * 2, *[array("int64", 2)] * 2,
    *[array("float64", 2)] * 2, "float64", "float64", "int64", *[array("float64", 2)] * 4,
    array("int8", 2), array("int16", 2), array("int64", 1), "bool", "float32", "int64",
    "int64")])
def _add_view(sample, left, right, flying_gap, tilt, mount, half_fov, bearing_step,
              ray_step, max_range, floor, top, bins, steps, ray_cos, ray_sin, ray_x0, ray_y0,
              pose_x, pose_y, cos_yaw, sin_yaw, half, res, min_points, hold, odometer,
              view, evidence, hit_odometer, hit_view, hit_x, hit_y, cleared_in, count, sum_x,
              sum_y, now, motion_window, mover_reach, free_at, vacated_at, since, hit_time,
              mover, hits, tagged, track, side_margin, settle_views,
              settled_reach):  # pragma: no cover - compiled
    """The view's update, point by point in the cloud's precision: the optical frame to
    the robot's, each point's bearing bin and ray step; then per bin the ray from the
    nearest point to the farthest floor point, short of the nearest hit by two steps,
    takes one step of evidence from each cell it crosses once; then cells with
    `min_points` hits are marked at their hits' mean, and those of a thing that moved in
    are a mover's (the module's rule 5); the flat indices of this view's new cells and
    of the cells newly tagged a mover's go in `tagged`. Whether a cell turned free or
    occupied, and how many went in `tagged`."""
    n = evidence.shape[0]
    last = len(steps) - 1
    near = np.full(bins, last + 1)
    far = np.full(bins, -1)
    first_hit = np.full(bins, last + 1)
    edge = np.full(bins, last + 1)  # the nearest depth edge's step, per bin
    hits_x = np.empty(sample.shape[0] * sample.shape[1])
    hits_y = np.empty(sample.shape[0] * sample.shape[1])
    n_hits = 0
    s, c = tilt[0], tilt[1]
    for r in range(sample.shape[0]):
        for q in range(sample.shape[1]):
            xo, yo, zo = sample[r, q, 0], sample[r, q, 1], sample[r, q, 2]
            up = (-s * zo - c * yo) + mount[2]
            if not np.isfinite(up):
                continue
            # A flying pixel: farther than the noise allows from each neighbour there is.
            gap = flying_gap * zo * zo
            z_left = left[r, q - 1] if q >= 1 else np.nan
            z_right = right[r, q] if q < right.shape[1] else np.nan
            flying = (np.isfinite(z_left) or np.isfinite(z_right)) \
                and not abs(z_left - zo) <= gap and not abs(z_right - zo) <= gap
            x = (c * zo - s * yo) + mount[0]
            y = -xo + mount[1]
            fx, lx = x - mount[0], y - mount[1]
            reach = np.hypot(fx, lx)
            if not (reach <= max_range and fx > 0.0):
                continue
            b = int(np.floor((np.arctan2(lx, fx) + half_fov) / bearing_step))
            b = min(max(b, 0), bins - 1)
            k = min(int(np.round(reach / ray_step)), last)
            if flying:
                # A depth edge: its near side, at the nearer neighbour's range, may be a
                # thin thing the ray passes through; beyond it the floor is not seen clean.
                z_near = min(zo, z_left) if np.isfinite(z_left) else zo
                z_near = min(z_near, z_right) if np.isfinite(z_right) else z_near
                edge[b] = min(edge[b], int(k * z_near / zo) if zo > 0.0 else 0)
                continue
            near[b] = min(near[b], k)
            if up <= floor:
                far[b] = max(far[b], k)
            elif up < top:
                first_hit[b] = min(first_hit[b], k)
                px, py = float(x), float(y)
                hits_x[n_hits] = pose_x + cos_yaw * px - sin_yaw * py
                hits_y[n_hits] = pose_y + sin_yaw * px + cos_yaw * py
                n_hits += 1
    changed = False
    side = int(np.ceil(side_margin / bearing_step))  # bins at each side of the view
    for b in range(bins):
        end = min(far[b], first_hit[b] - 2)
        if end <= near[b]:
            continue
        for k in range(near[b], end + 1):
            fx = ray_x0 + steps[k] * ray_cos[b]
            lx = ray_y0 + steps[k] * ray_sin[b]
            i = int(np.floor((pose_x + cos_yaw * fx - sin_yaw * lx + half) / res))
            j = int(np.floor((pose_y + sin_yaw * fx + cos_yaw * lx + half) / res))
            if i < 0 or i >= n or j < 0 or j >= n or cleared_in[i, j] == view:
                continue
            cleared_in[i, j] = view
            if evidence[i, j] > 0:
                changed |= evidence[i, j] == 1
                evidence[i, j] -= 1
                if evidence[i, j] == 0:
                    if hits[i, j] >= settle_views:  # a leg that swept by leaves it floor
                        vacated_at[i, j] = now
                    mover[i, j] = 0
            elif k < edge[b] - 2 and k < last - 2 and side <= b < bins - side and \
                    free_at[i, j] <= vacated_at[i, j]:
                # Seen as floor, the first time since it was last occupied: clear of any
                # depth edge, of the range's end and of the image's sides, where a thing
                # coming into view is cut off.
                free_at[i, j] = now
    cells = np.empty(n_hits, dtype=np.int64)
    n_cells = 0
    for h in range(n_hits):
        i = int(np.floor((hits_x[h] + half) / res))
        j = int(np.floor((hits_y[h] + half) / res))
        if i < 0 or i >= n or j < 0 or j >= n:
            continue
        if count[i, j] == 0:
            cells[n_cells] = i * n + j
            n_cells += 1
        count[i, j] += 1
        sum_x[i, j] += hits_x[h]
        sum_y[i, j] += hits_y[h]
    n_tagged = 0
    for m in range(n_cells):
        i, j = cells[m] // n, cells[m] % n
        if count[i, j] >= min_points:
            if evidence[i, j] == 0:
                changed = True
                since[i, j] = now
                mover[i, j] = track and free_at[i, j] > vacated_at[i, j] and \
                    now - free_at[i, j] > motion_window and \
                    not _settled_beside(evidence, mover, since, i, j, now, settled_reach)
                hits[i, j] = 0
                if track:
                    tagged[n_tagged] = cells[m]
                    n_tagged += 1
            hits[i, j] = min(hits[i, j] + 1, 32767)
            # Seen once, one free view clears it: false depth (a ghost cluster, a
            # flying pixel's cell) is rarely where the next view looks again.
            evidence[i, j] = hold if evidence[i, j] > 0 else 1
            hit_odometer[i, j] = odometer
            hit_view[i, j] = view
            hit_time[i, j] = now
            hit_x[i, j] = sum_x[i, j] / count[i, j]
            hit_y[i, j] = sum_y[i, j] / count[i, j]
        count[i, j], sum_x[i, j], sum_y[i, j] = 0, 0.0, 0.0
    # The rest of a mover: this view's hits near the cells that moved in (the other leg,
    # which may have stood there long). A new cell tagged so spreads the tag in turn, if
    # the loop has not passed it yet; an older cell does not, so the tag does not run
    # along a wall seen before.
    seeds = n_tagged
    for m in range(seeds):
        i, j = tagged[m] // n, tagged[m] % n
        if mover[i, j] == 0:
            continue
        for a in range(max(i - mover_reach, 0), min(i + mover_reach + 1, n)):
            for b in range(max(j - mover_reach, 0), min(j + mover_reach + 1, n)):
                if hit_view[a, b] == view and mover[a, b] == 0 and evidence[a, b] > 0:
                    mover[a, b] = 1
                    if since[a, b] < now:  # not among this view's new cells already
                        tagged[n_tagged] = a * n + b
                        n_tagged += 1
    return changed, n_tagged


@compiled(cache=True, nogil=True, error_model="numpy", warm=[(
    array("int8", 2), array("int8", 2), array("float64", 2), "int64", "int64", "float64",
    "int64")])
def _settled_beside(evidence, mover, since, i, j, now, reach):  # pragma: no cover - compiled
    """Whether a cell within `reach` cells of (i, j) was occupied before this view, and
    not a mover's."""
    n = evidence.shape[0]
    for a in range(max(i - reach, 0), min(i + reach + 1, n)):
        for b in range(max(j - reach, 0), min(j + reach + 1, n)):
            if (a != i or b != j) and evidence[a, b] > 0 and mover[a, b] == 0 \
                    and since[a, b] < now:
                return True
    return False
