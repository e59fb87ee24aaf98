"""The cloud carried to the colour frame's capture: the two are captured at different times.

The lab robot's cloud topic is slower and later than its colour topic, so the newest
cloud shows the room from where the robot stood up to a tenth of a second before the
newest colour frame. Perception takes a blob's pixels from the colour frame and their
depth from the cloud at the same pixels; turning at 1 rad/s, 0.1 s apart, the two differ
by 60 pixels. Here every cloud point is moved by the robot's motion between the two
captures (from the pose history) and projected into the colour camera: the organised
cloud the camera would have measured at the colour frame's capture, nearest point first
where two land on one pixel. A pixel nothing lands on between two neighbours (left and
right, or above and below) on one surface, within `fill_gap` in depth, takes the nearer
of them: projection rounds neighbours apart, and such pinholes would thin every blob's
points. Elsewhere it stays NaN.
"""

from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.geometry import Pose2D
from franklin_bt.core.lazy_jit import array, compiled


def carried_to(cloud: np.ndarray, camera: CameraModel, motion: Pose2D,
               fill_gap: float) -> np.ndarray:
    """`cloud` (h, w, 3, optical frame) as seen after the robot moved by `motion` (the
    pose the cloud was taken from, in the robot frame at the colour capture). Returned
    channel-planar and viewed as (h, w, 3), read-only, like the simulator's clouds.

    The top half of the rows is carried on the tick's thread and the bottom half on a
    helper thread at the same time (the kernel holds no GIL), each into a z-buffer of its
    own; the nearer point of the two wins a pixel, the top half's where they are equally
    near, which is what one pass over all rows in order keeps."""
    if motion == Pose2D(0.0, 0.0, 0.0) or cloud.shape[:2] != (camera.height, camera.width):
        return cloud
    rotation, translation = _optical_motion(camera, motion)
    source = np.asarray(cloud, dtype=np.float32)
    xs, ys, zs = source[..., 0], source[..., 1], source[..., 2]
    h, w = cloud.shape[:2]
    top = np.empty((3, h, w), dtype=np.float32)
    bottom, holes = _scratch(h, w)
    lens = (rotation, translation, camera.fx, camera.fy, camera.cx, camera.cy)
    helper = _helper().submit(_carry_rows, xs, ys, zs, *lens, h // 2, h, bottom)
    _carry_rows(xs, ys, zs, *lens, 0, h // 2, top)
    helper.result()
    count = _nearer_of(top, bottom, holes)
    _fill_pinholes(top, np.float32(fill_gap), holes[:count])
    out = np.moveaxis(top, 0, -1)
    out.flags.writeable = False
    return out


_pool: tuple[int, ThreadPoolExecutor] | None = None
_local = threading.local()  # each calling thread's scratch arrays


def _scratch(h: int, w: int) -> tuple[np.ndarray, np.ndarray]:
    """The bottom half's z-buffer and the hole list, kept from the calling thread's last
    call of this size: fresh arrays of a few MB cost a page fault a page on first write."""
    kept = getattr(_local, "arrays", None)
    if kept is None or kept[0].shape != (3, h, w):
        kept = _local.arrays = (np.empty((3, h, w), dtype=np.float32),
                                np.empty(h * w, dtype=np.int64))
    return kept


def _helper() -> ThreadPoolExecutor:
    """This process's helper thread (a process forked from one with a pool gets its own:
    the parent's thread does not exist in it)."""
    global _pool
    if _pool is None or _pool[0] != os.getpid():
        _pool = (os.getpid(), ThreadPoolExecutor(max_workers=1,
                                                 thread_name_prefix="cloud-carry"))
    return _pool[1]


def _optical_motion(camera: CameraModel, motion: Pose2D) -> tuple[np.ndarray, np.ndarray]:
    """R, t with p_after = R p_before + t, both in the optical frame: the chain optical ->
    robot (then) -> robot (now) -> optical, applied to the origin and the unit axes."""
    basis = np.vstack((np.zeros(3), np.eye(3)))
    robot = camera.optical_to_robot(basis)
    moved = np.column_stack((motion.transform_points(robot[:, :2]), robot[:, 2]))
    optical = camera.robot_to_optical(moved)
    translation = optical[0]
    rotation = (optical[1:] - translation).T  # column i: where axis i goes
    return rotation.astype(np.float32), translation.astype(np.float32)


# The cloud's planes as the simulator gives them (C order) and as the lab adapter reads
# them (strided); both read-only.
@compiled(cache=True, nogil=True, error_model="numpy", boundscheck=False, warm=[
    (*[array("float32", 2, layout, readonly=True)] * 3, array("float32", 2, "F"),
     array("float32", 1), *["float64"] * 4, "int64", "int64", array("float32", 3))
    for layout in ("C", "A")])
def _carry_rows(xs, ys, zs, r, t, fx, fy, cx, cy, first, end, out):  # pragma: no cover
    """Rows `first` to `end` (exclusive), row by row: first every point's new position and
    target pixel (a loop without stores to unknown places, which the compiler vectorises),
    then the z-buffered stores. `out` (3, h, w) holds the z-buffer in its z plane, +inf
    where no point landed."""
    h, w = zs.shape
    flat = out.reshape(3, h * w)  # a pixel by one index: no division per point
    ox, oy, oz = flat[0], flat[1], flat[2]
    oz[:] = np.inf
    target = np.empty(w, dtype=np.int64)
    new_x = np.empty(w, dtype=np.float32)
    new_y = np.empty(w, dtype=np.float32)
    new_z = np.empty(w, dtype=np.float32)
    for v in range(first, end):
        x_row, y_row, z_row = xs[v], ys[v], zs[v]
        for u in range(w):
            x, y, z = x_row[u], y_row[u], z_row[u]
            X = r[0, 0] * x + r[0, 1] * y + r[0, 2] * z + t[0]
            Y = r[1, 0] * x + r[1, 1] * y + r[1, 2] * z + t[1]
            Z = r[2, 0] * x + r[2, 1] * y + r[2, 2] * z + t[2]
            pu = np.floor(cx + fx * X / Z + 0.5)
            pv = np.floor(cy + fy * Y / Z + 0.5)
            # A NaN depth (no point here) fails every comparison, as it should.
            inside = (Z > 1e-6) & (pu >= 0.0) & (pu < w) & (pv >= 0.0) & (pv < h)
            target[u] = int(pv) * w + int(pu) if inside else -1
            new_x[u], new_y[u], new_z[u] = X, Y, Z
        for u in range(w):
            k = target[u]
            if k >= 0 and oz[k] > new_z[u]:  # nearest point first
                oz[k] = new_z[u]
                ox[k] = new_x[u]
                oy[k] = new_y[u]


@compiled(cache=True, nogil=True, boundscheck=False,
          warm=[(array("float32", 3), array("float32", 3), array("int64", 1))])
def _nearer_of(first, second, holes):  # pragma: no cover - compiled
    """Into `first`, pixel by pixel, the nearer point of two z-buffers (`first`'s when
    equally near); NaN where neither has one. Those pixels go to `holes`, in order;
    returns their number."""
    h, w = first.shape[1:]
    a, b = first.reshape(3, h * w), second.reshape(3, h * w)
    count = 0
    for k in range(h * w):
        if b[2, k] < a[2, k]:
            a[0, k], a[1, k], a[2, k] = b[0, k], b[1, k], b[2, k]
        elif a[2, k] == np.inf:
            a[0, k] = a[1, k] = a[2, k] = np.nan
            holes[count] = k
            count += 1
    return count


@compiled(cache=True, nogil=True,
          warm=[(array("float32", 3), "float32", array("int64", 1))])
def _fill_pinholes(planes, gap, holes):  # pragma: no cover - compiled
    """In place, at the `holes` only (flat indices, in order). Each is judged from its
    neighbours as carried, before any fill: every source is found first, then copied, and
    a source is never a hole, so no copy changes what another hole reads."""
    h, w = planes.shape[1:]
    flat = planes.reshape(3, h * w)
    z = flat[2]
    sources = np.full(len(holes), -1, dtype=np.int64)
    for i in range(len(holes)):
        k = holes[i]
        v, u = k // w, k % w
        if v < 1 or v >= h - 1 or u < 1 or u >= w - 1:
            continue
        best = np.inf
        # left and right, then above and below: the nearer of two on one surface
        za, zb = z[k - 1], z[k + 1]
        if not (np.isnan(za) or np.isnan(zb)) and abs(za - zb) <= gap:
            best = min(za, zb)
            sources[i] = k - 1 if za <= zb else k + 1
        za, zb = z[k - w], z[k + w]
        if not (np.isnan(za) or np.isnan(zb)) and abs(za - zb) <= gap and min(za, zb) < best:
            sources[i] = k - w if za <= zb else k + w
    for i in range(len(holes)):
        if sources[i] >= 0:
            for c in range(3):
                flat[c, holes[i]] = flat[c, sources[i]]
