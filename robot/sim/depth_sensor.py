"""The simulated D435's depth: what a stereo pair measures of the ray-cast scene.

The renderer gives each colour pixel the true depth along the optical axis and the
material it sees. `StereoDepth` turns that into what the lab's realsense driver publishes
(docs/depth-camera.md), in the order the sensor makes it:

1. Geometry. The disparity is d = f B / z in the depth imagers' pixels. A pixel is lost
   where the right imager cannot see it: in the occlusion shadow left of a nearer
   object (a background pixel whose right-image column some pixel to its right also
   maps onto or past), and in the left imager's own left band, as wide as the disparity
   (mostly outside the colour camera's narrower field). Nearer than the search range's
   min-Z there is no depth.
2. Signal. A surface's infrared return decides how many of its pixels give depth: its
   reflectance, weakening as the square of the range beyond `return_range`; the floor
   also by how flat it is seen, and on shiny patches. Foreground runs a pixel or so wide
   (thin legs at range) are lost to the match window.
3. Edges. Pixels within `edge_window` of a depth edge match a mix of both sides: flying
   pixels between the object and what is behind it.
4. Noise. A bias drawn once per run, a whole-frame jitter per frame, spatially correlated
   waves that drift over `wave_period`, and pixel-scale noise smoothed over the match
   window's few pixels, all in disparity; then
   the 1/32 px quantisation, and depth rounded to the driver's unit.
5. Ghosts. Now and then a cluster of false depth in free space.

Everything random is drawn from the world's seed and the capture's number and time, so
the same world and seed give the same clouds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.lazy_jit import array, compiled
from franklin_bt.robot.sim.clutter import Colour

_FLOAT = np.float32
_FLOOR = 0  # the renderer's material index of the floor


@dataclass(frozen=True)
class Capture:
    """Where and when a frame was captured: its number, time and the camera's floor
    position and heading (world frame), for what is fixed in the world (shiny floor)."""

    index: int
    time: float
    x: float
    y: float
    yaw: float


class IdealDepth:
    """The `ideal` model: true depth plus white noise growing with the square of the
    distance, and random dropout (`sensors.depth_noise`, `sensors.depth_dropout`); with both
    0 the cloud is exact, for tests that need a clean one."""

    def __init__(self, sensors, shape: tuple[int, int], bank_size: int,
                 rng: np.random.Generator) -> None:
        self._sensors, self._shape, self._size, self._rng = sensors, shape, bank_size, rng
        self._bank: np.ndarray | None = None

    def measure(self, distance: np.ndarray, material: np.ndarray, capture: Capture,
                pick: np.random.Generator) -> np.ndarray:
        if self._bank is None:  # drawn at the first frame's depth, not before the first tick
            bank = self._rng.standard_normal((self._size, *self._shape), dtype=_FLOAT)
            bank *= _FLOAT(self._sensors.depth_noise)
            bank[self._rng.random((self._size, *self._shape)) < self._sensors.depth_dropout] \
                = np.nan
            self._bank = bank
        depth = np.empty_like(distance)
        _ideal_depth(distance, self._bank[int(pick.integers(self._size))],
                     float(self._sensors.depth_max), depth)
        return depth


class StereoDepth:
    """The `d435` model; its parameters are `depth_camera`'s with the world's overrides."""

    def __init__(self, params: Config, depth_max: float, camera: CameraModel,
                 materials: list[Colour], floor_area: tuple[float, float, float, float],
                 bank_size: int, seed: int) -> None:
        self.p, self.depth_max, self.camera, self.seed = params, depth_max, camera, seed
        self._shape = (camera.height, camera.width)
        self._size = bank_size
        rng = np.random.default_rng([seed, 3])
        self.bias = float(rng.uniform(-1.0, 1.0)) * float(params.bias_max)
        self.reflectance = np.array([_reflectance(m, params) for m in materials], dtype=_FLOAT)
        self.shiny = _shiny_patches(params, floor_area, rng)
        self._bank_rng = rng
        self._banks: tuple[np.ndarray, np.ndarray] | None = None
        self._waves: dict[int, np.ndarray] = {}
        self._floor_share, self._floor_ahead, self._floor_aside = _floor_rays(camera, params)
        self._imager_columns = (float(params.principal_column)
                                + float(params.focal) * camera.normalised_columns()
                                ).astype(np.float64)
        p = params
        # The kernel's settings; a frame fills in its offset and the camera's floor pose.
        self._settings = np.array([
            float(p.focal) * float(p.baseline), camera.fx / float(p.focal),
            float(p.search_range), float(p.subpixel_step), float(p.pixel_noise), 0.0,
            float(p.depth_unit), depth_max, float(p.edge_jump), float(p.edge_window),
            float(p.flying_share), float(p.thin_lost), float(p.thin_full),
            float(p.reflectance_lost), float(p.reflectance_full), float(p.return_range),
            float(p.shiny_loss), 0.0, 0.0, 0.0, 0.0])
        self._frame_jitter, self._ghost_rate = float(p.frame_jitter), float(p.ghost_rate)

    def measure(self, distance: np.ndarray, material: np.ndarray, capture: Capture,
                pick: np.random.Generator) -> np.ndarray:
        """The depth image (float32 m, NaN: none) of one capture."""
        noise, uniform = self._noise_banks()
        k = pick.integers(self._size, size=3)
        settings = self._settings.copy()
        settings[5] = self.bias + float(pick.standard_normal()) * self._frame_jitter
        settings[17:21] = capture.x, capture.y, math.cos(capture.yaw), math.sin(capture.yaw)
        depth = np.empty_like(distance)
        _stereo_depth(distance, material, self.reflectance, noise[k[0]], uniform[k[1]],
                      uniform[k[2]], self._waves_at(capture.time), self._floor_share,
                      self._floor_ahead, self._floor_aside, self._imager_columns, self.shiny,
                      settings, depth)
        if pick.random() < self._ghost_rate:
            self._ghost(depth, pick)
        return depth

    def _noise_banks(self) -> tuple[np.ndarray, np.ndarray]:
        """Per-pixel draws, cycled at random: the pixel-scale noise (unit std, smoothed over
        `pixel_noise_width`), and uniforms for which pixels keep depth and which by an edge
        fly."""
        if self._banks is None:
            rng = self._bank_rng
            noise = rng.standard_normal((self._size, *self._shape), dtype=_FLOAT)
            width = float(self.p.pixel_noise_width)
            if width > 0.0:
                for entry in noise:
                    smooth = cv2.GaussianBlur(entry, (0, 0), width)
                    np.multiply(smooth, _FLOAT(1.0 / smooth.std()), out=entry)
            self._banks = (noise, rng.random((self._size, *self._shape), dtype=_FLOAT))
        return self._banks

    def _waves_at(self, time: float) -> np.ndarray:
        """The waves (px of disparity) at `time`: one pattern every `wave_period` seconds,
        blended from each to the next with weights whose squares sum to one, so the
        waves' spread stays the same while they drift."""
        period = float(self.p.wave_period)
        phase = max(time, 0.0) / period
        k = int(math.floor(phase))
        a = (phase - k) * math.pi / 2.0
        for old in [key for key in self._waves if key < k]:
            del self._waves[old]
        return _FLOAT(math.cos(a)) * self._wave_pattern(k) \
            + _FLOAT(math.sin(a)) * self._wave_pattern(k + 1)

    def _wave_pattern(self, k: int) -> np.ndarray:
        if k not in self._waves:
            h, w = self._shape
            cell = int(self.p.wave_cell)
            rng = np.random.default_rng([self.seed, 4, k])
            coarse = rng.standard_normal((h // cell + 3, w // cell + 3)).astype(_FLOAT)
            big = cv2.resize(coarse, ((w // cell + 3) * cell, (h // cell + 3) * cell),
                             interpolation=cv2.INTER_CUBIC)
            u0, v0 = int(rng.integers(cell)), int(rng.integers(cell))
            pattern = big[v0 + cell:v0 + cell + h, u0 + cell:u0 + cell + w]
            self._waves[k] = pattern * _FLOAT(float(self.p.wave_noise) / float(pattern.std()))
        return self._waves[k]

    def _ghost(self, depth: np.ndarray, pick: np.random.Generator) -> None:
        """A round cluster of false depth at a random place and range."""
        h, w = depth.shape
        r_low, r_high = self.p.ghost_radius
        z_low, z_high = self.p.ghost_depth
        radius = float(pick.uniform(r_low, r_high))
        u, v, z = pick.uniform(0, w), pick.uniform(0, h), float(pick.uniform(z_low, z_high))
        rows, cols = np.ogrid[:h, :w]
        inside = (rows - v) ** 2 + (cols - u) ** 2 <= radius * radius
        unit = float(self.p.depth_unit)
        depth[inside] = np.float32(round(z / unit) * unit)


def _floor_rays(camera: CameraModel, params: Config
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per pixel, fixed by the camera's mount: the share of floor seen there that gives
    depth for how flat it is seen, and where the ray meets the floor, ahead and to the
    left of the camera (m; NaN above the horizon)."""
    s, c = math.sin(camera.pitch), math.cos(camera.pitch)
    xn, yn = camera.normalised_columns(), camera.normalised_rows()
    fwd = (c - s * yn)[:, None].astype(np.float64)
    left = np.broadcast_to(-xn[None, :], (len(yn), len(xn))).astype(np.float64)
    up = (-s - c * yn)[:, None].astype(np.float64)
    slant = -up / np.sqrt(fwd * fwd + left * left + up * up)
    low = math.sin(math.radians(float(params.grazing_lost)))
    full = math.sin(math.radians(float(params.grazing_full)))
    share = np.clip((slant - low) / max(full - low, 1e-9), 0.0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(up < 0.0, camera.mount_z / -up, np.nan)
    ahead = np.broadcast_to(t * fwd, left.shape)  # the same along a row: rays share fwd(v)
    return tuple(np.ascontiguousarray(a, dtype=_FLOAT) for a in (share, ahead, t * left))


def _reflectance(material: Colour, params: Config) -> float:
    """A paint's near-infrared reflectance; an HSV colour's is its value's share."""
    if isinstance(material, str):
        return float(getattr(params.reflectance, material))
    return float(material[2]) / 255.0


def _shiny_patches(params: Config, area: tuple[float, float, float, float],
                   rng: np.random.Generator) -> np.ndarray:
    """(N, 3) discs of polished floor, x, y and radius, inside `area` (x0, x1, y0, y1)."""
    x0, x1, y0, y1 = area
    n = int(params.shiny_patches)
    r_low, r_high = params.shiny_radius
    return np.column_stack((rng.uniform(x0, x1, n), rng.uniform(y0, y1, n),
                            rng.uniform(r_low, r_high, n))).astype(np.float64).reshape(n, 3)


_JIT = {"cache": True, "error_model": "numpy", "nogil": True}


@compiled(**_JIT, warm=[(*[array("float32", 2)] * 2, "float64", array("float32", 2))])
def _ideal_depth(distance, noise, depth_max, depth):  # pragma: no cover - compiled
    """True depth plus noise growing with the square of the distance, none beyond range.
    Row views and a select, so the compiler vectorises the row."""
    h, w = distance.shape
    for v in range(h):
        distance_row, noise_row, depth_row = distance[v], noise[v], depth[v]
        for u in range(w):
            d = distance_row[u]
            noisy = d + d * d * noise_row[u]
            depth_row[u] = noisy if d <= depth_max else np.float32(np.nan)


@compiled(**_JIT, warm=[(
    array("float32", 2), array("uint8", 2), array("float32", 1), *[array("float32", 2)] * 7,
    array("float64", 1), array("float64", 2), array("float64", 1), array("float32", 2))])
def _stereo_depth(distance, material, reflectance, noise, uniform, mix, waves, floor_share,
                  floor_ahead, floor_aside, imager_columns, shiny, s,
                  depth):  # pragma: no cover - compiled
    """Steps 1-4 of the module's list, row by row (the baseline is horizontal, so every
    artefact but the waves lives within a row). `uniform` draws which pixels keep depth,
    `mix` which pixels by an edge fly and to where, and which lose it on a shiny patch;
    `floor_share`: the share of floor pixels that give depth for how flat they are seen;
    `floor_ahead`, `floor_aside`: where each pixel's ray meets the floor, in the camera's
    level frame; `s`: the settings `StereoDepth.measure` packs, in its order."""
    fb, to_colour, search, step, noise_std, offset, unit, depth_max = \
        s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]
    jump, window, flying, thin_lost, thin_full = s[8], int(s[9]), s[10], s[11], s[12]
    r_lost, r_full, return_range, shiny_loss = s[13], s[14], s[15], s[16]
    cam_x, cam_y, cos_yaw, sin_yaw = s[17], s[18], s[19], s[20]
    h, w = distance.shape
    range2_fb2 = return_range * return_range / (fb * fb)
    per_step, per_flying = 1.0 / step, 1.0 / max(flying, 1e-9)
    fb_units = fb / step / unit  # depth in units from disparity in steps
    r_span = 1.0 / (r_full - r_lost)
    thin_span = 1.0 / max(thin_full - thin_lost, 1e-9)
    disparity = np.empty(w)  # true, depth-imager px; 0: nothing there
    keep = np.empty(w)  # the chance the pixel gives depth, from the geometry
    lo = np.empty(w)  # the nearest and farthest disparity its match window sees
    hi = np.empty(w)
    for v in range(h):
        for u in range(w):
            z = distance[v, u]
            d = fb / z if (z > 0.0 and z < np.inf) else 0.0
            disparity[u] = d
            keep[u] = 1.0
            lo[u] = d
            hi[u] = d
        # 1. Occlusion: the right imager sees pixel u at u - d (colour px); a pixel to the
        # right landing at or left of that hides it. Scanned right to left.
        nearest_right = np.inf
        for u in range(w - 1, -1, -1):
            d = disparity[u]
            if d == 0.0:
                continue
            seen_at = u - d * to_colour
            if seen_at > nearest_right + 0.5 or d > search or imager_columns[u] < d:
                keep[u] = 0.0
            nearest_right = min(nearest_right, seen_at)
        # 2. Thin foreground runs, from a rise of the disparity to the next fall; 3. the
        # match windows that straddle an edge.
        start = -1
        for u in range(1, w):
            a, b = disparity[u - 1], disparity[u]
            rise = b - a
            if rise > jump:
                start = u
            elif rise < -jump and start >= 0:
                width = (u - start) / to_colour
                if width < thin_full:
                    share = max(0.0, (width - thin_lost) * thin_span)
                    for q in range(start, u):
                        keep[q] *= share
                start = -1
            if (rise > jump or rise < -jump) and a > 0.0 and b > 0.0:
                near, far = max(a, b), min(a, b)
                for q in range(max(0, u - window), min(w, u + window)):
                    lo[q] = min(lo[q], far)
                    hi[q] = max(hi[q], near)
        # 2-4, branch-free (every choice a select) so the compiler vectorises the row;
        # only a floor pixel looks for the shiny patches.
        for u in range(w):
            d = disparity[u]
            m = material[v, u]
            signal = reflectance[m] * min(1.0, range2_fb2 * d * d)  # (range / z)^2
            chance = keep[u] * min(1.0, max(0.0, (signal - r_lost) * r_span))
            chance *= floor_share[v, u] if m == _FLOOR else 1.0
            span = hi[u] - lo[u]
            flies = (span > jump) & (mix[v, u] < flying)
            d = lo[u] + span * (mix[v, u] * per_flying) if flies else d
            steps = np.rint((d + offset + waves[v, u] + noise_std * noise[v, u]) * per_step)
            z_out = np.rint(fb_units / steps) * unit
            valid = (disparity[u] > 0.0) & (uniform[v, u] < chance) & (steps > 0.0) \
                & (z_out <= depth_max)
            depth[v, u] = z_out if valid else np.nan
        if shiny.shape[0]:
            for u in range(w):
                if material[v, u] != _FLOOR or not depth[v, u] < np.inf:
                    continue
                ahead, aside = floor_ahead[v, u], floor_aside[v, u]
                fx = cam_x + cos_yaw * ahead - sin_yaw * aside
                fy = cam_y + sin_yaw * ahead + cos_yaw * aside
                for k in range(shiny.shape[0]):
                    dx, dy = fx - shiny[k, 0], fy - shiny[k, 1]
                    if dx * dx + dy * dy <= shiny[k, 2] * shiny[k, 2]:
                        if mix[v, u] < shiny_loss:
                            depth[v, u] = np.nan
                        break
