"""Motion the wheels did not see: the camera's view between two frames against odometry.

A person's push turns the robot without turning its wheels; an encoder glitch turns the
odometry without turning the robot. Either way the odometry frame turns under the map at
one instant, and a cloud captured before that instant no longer fits a colour frame
captured after it: carried by odometry to the colour frame's capture, it puts each blob's
depth beside the blob, and a cylinder lands on the wall behind it.

The check: the coloured objects' column profile (the share of each column's pixels in
one of perception's colour bands) of the previous frame, turned by the odometry's turn
between the two captures (a rotation moves column u to cx + fx tan(atan((u - cx) / fx)
- turn)), should match the new frame's profile. The shift that matches best is what the
camera turned that odometry did not; beyond `perception.unseen_turn` the two captures
straddle such a motion. Paint and sensor grain do not move with the world in the
simulator, and the plain walls and floor carry no column structure, which is why only
the coloured objects count. With too little colour in view (`unseen_min_match`) there is
nothing to compare, and nothing a misfit cloud could misplace either.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.skills.pose_history import PoseHistory


class UnseenMotion:
    """Feed it every fresh colour frame's colour bands with its capture time; it says
    when the camera turned, since the previous one, in a way the odometry did not."""

    def __init__(self, config: Config, camera: CameraModel) -> None:
        p = config.perception
        self.camera = camera
        self.stride = int(p.unseen_stride)
        self.limit = math.radians(p.unseen_turn)
        self.search = int(math.ceil(p.unseen_search / self.stride))
        self.min_match = float(p.unseen_min_match)
        self.max_gap = float(p.unseen_max_gap)
        self._columns = np.arange(0, camera.width, self.stride, dtype=np.float64)
        self._previous: tuple[float, np.ndarray] | None = None

    def check(self, bands: np.ndarray, captured: float,
              history: PoseHistory) -> tuple[float, float] | None:
        """The two captures (s) between which the view turned more than `unseen_turn`
        beyond the odometry's turn: the previous frame's and this one's (`captured`);
        None when it did not, or when nothing tells. `bands`: the colour frame's
        per-pixel colour-band bits (`Perception.colour_bands`; non-zero: in a band)."""
        s = self.stride
        profile = (bands[::s, ::s] != 0).mean(axis=0)
        previous, self._previous = self._previous, (captured, profile)
        if previous is None or not 0.0 < captured - previous[0] <= self.max_gap:
            return None
        motion = history.motion(previous[0], captured)
        if motion is None:
            return None
        expected = self._turned(previous[1], motion.yaw)
        valid = np.isfinite(expected)
        shift, match = _best_shift(expected[valid], profile[valid], self.search)
        turn = math.atan(abs(shift) * self.stride / self.camera.fx)
        return (previous[0], captured) if match >= self.min_match and turn > self.limit \
            else None

    def _turned(self, profile: np.ndarray, back: float) -> np.ndarray:
        """The profile as seen after the robot turned; `back` is the earlier heading seen
        from the later one (what carries the earlier view into the later). NaN where the
        later view sees what the earlier did not."""
        cam = self.camera
        # The angle right of the optical axis grows by the left turn (-back).
        angle = np.arctan((self._columns - cam.cx) / cam.fx) - back
        seen = np.abs(angle) < math.pi / 2 - 0.05  # rad: a column turned behind the camera is lost
        if not seen.any():  # turned right round: nothing of the earlier view is in this one
            return np.full(len(self._columns), np.nan)
        moved = cam.cx + cam.fx * np.tan(angle[seen])
        order = np.argsort(moved)
        return np.interp(self._columns, moved[order], profile[seen][order],
                         left=np.nan, right=np.nan)


def _best_shift(a: np.ndarray, b: np.ndarray, search: int) -> tuple[int, float]:
    """The shift s (in samples) at which b[i + s] matches a[i] best, by normalised cross-
    correlation over the overlap, and that correlation (-1 when neither has any
    structure). All shifts at once: one row per shift, nearest to none first, so that of
    equal matches the smallest shift wins."""
    n = len(a)
    reach = min(search, n - 2)
    if reach < 0:
        return 0, -1.0
    steps = np.arange(reach + 1)
    shifts = np.empty(2 * reach + 1, dtype=np.int64)
    shifts[0::2], shifts[1::2] = steps, -steps[1:]
    index = np.arange(n)[None, :] + shifts[:, None]
    inside = (index >= 0) & (index < n)
    x = np.where(inside, a[None, :], 0.0)
    y = np.where(inside, b[np.clip(index, 0, n - 1)], 0.0)
    count = inside.sum(axis=1)
    mean_x, mean_y = x.sum(axis=1) / count, y.sum(axis=1) / count
    cov = (x * y).sum(axis=1) - count * mean_x * mean_y
    var = ((x * x).sum(axis=1) - count * mean_x ** 2) * ((y * y).sum(axis=1) - count * mean_y ** 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        match = np.where(var > 1e-12, cov / np.sqrt(np.maximum(var, 1e-300)), -1.0)
    best = int(np.argmax(match))
    return int(shifts[best]), float(match[best])
