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

import numba
import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.geometry import Pose2D


def carried_to(cloud: np.ndarray, camera: CameraModel, motion: Pose2D,
               fill_gap: float) -> np.ndarray:
    """`cloud` (h, w, 3, optical frame) as seen after the robot moved by `motion` (the
    pose the cloud was taken from, in the robot frame at the colour capture)."""
    if motion == Pose2D(0.0, 0.0, 0.0) or cloud.shape[:2] != (camera.height, camera.width):
        return cloud
    rotation, translation = _optical_motion(camera, motion)
    out = np.empty(cloud.shape, dtype=np.float32)
    nearest = np.empty(cloud.shape[:2], dtype=np.float32)
    _carry(np.asarray(cloud, dtype=np.float32), rotation, translation, camera.fx,
           camera.fy, camera.cx, camera.cy, out, nearest)
    filled = out.copy()
    _fill_pinholes(out, np.float32(fill_gap), filled)
    out = filled
    out.flags.writeable = False
    return out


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


@numba.njit(cache=True, nogil=True)
def _carry(cloud, rotation, translation, fx, fy, cx, cy, out, nearest):  # pragma: no cover
    h, w = nearest.shape
    out[:] = np.nan
    nearest[:] = np.inf
    r = rotation
    for v in range(h):
        for u in range(w):
            x, y, z = cloud[v, u, 0], cloud[v, u, 1], cloud[v, u, 2]
            if np.isnan(z):  # no depth here
                continue
            X = r[0, 0] * x + r[0, 1] * y + r[0, 2] * z + translation[0]
            Y = r[1, 0] * x + r[1, 1] * y + r[1, 2] * z + translation[1]
            Z = r[2, 0] * x + r[2, 1] * y + r[2, 2] * z + translation[2]
            if Z <= 1e-6:
                continue
            uu = int(np.floor(cx + fx * X / Z + 0.5))
            vv = int(np.floor(cy + fy * Y / Z + 0.5))
            if 0 <= uu < w and 0 <= vv < h and nearest[vv, uu] > Z:
                nearest[vv, uu] = Z
                out[vv, uu, 0] = X
                out[vv, uu, 1] = Y
                out[vv, uu, 2] = Z


@numba.njit(cache=True, nogil=True)
def _fill_pinholes(cloud, gap, out):  # pragma: no cover - compiled
    h, w = cloud.shape[:2]
    for v in range(1, h - 1):
        for u in range(1, w - 1):
            if not np.isnan(cloud[v, u, 2]):
                continue
            best = np.inf
            for dv, du in ((0, 1), (1, 0)):
                za, zb = cloud[v - dv, u - du, 2], cloud[v + dv, u + du, 2]
                if not (np.isnan(za) or np.isnan(zb)) and abs(za - zb) <= gap:
                    near = min(za, zb)
                    if near < best:
                        best = near
                        src_v, src_u = (v - dv, u - du) if za <= zb else (v + dv, u + du)
                        out[v, u, 0] = cloud[src_v, src_u, 0]
                        out[v, u, 1] = cloud[src_v, src_u, 1]
                        out[v, u, 2] = cloud[src_v, src_u, 2]
