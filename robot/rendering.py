"""Ray-cast colour and depth for the simulated D435, fast enough for hundreds of missions.

Everything in the arena is a vertical prism on a flat floor, and the camera has no roll,
so a pixel's ray splits into a per-row part (forward and vertical) and a per-column part
(sideways). The floor's depth is then one value per row; each object is intersected only
inside the pixel box its bounding prism projects to. Paint texture is a per-material
pattern fixed to the sensor grid (one copy per object instead of a texture lookup per
pixel): it gives the real paint's colour statistics without costing a frame's budget.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np
from franklin_bt.robot.camera_model import CameraModel
from franklin_bt.robot.world import World

from franklin_bt.config import Config
from franklin_bt.geometry import Pose2D

MATERIALS = ("floor", "room_wall", "background", "yellow", "violet", "red", "green", "blue")
_FLOAT = np.float32


@dataclass
class Frame:
    """One camera frame: colour, and the depth it came with (before registration shift)."""

    index: int
    time: float
    bgr: np.ndarray
    depth: np.ndarray  # float32 metres, NaN where the sensor gives none
    camera: CameraModel
    shift: tuple[int, int]
    _cloud: np.ndarray | None = field(default=None, repr=False)

    def cloud(self) -> np.ndarray:
        """Organised cloud in the optical frame, offset from colour by the registration shift:
        `cloud[v, u]` is the point seen at colour pixel `(u - du, v - dv)`.

        Stored channel-planar (each of x, y, z contiguous) and viewed as (h, w, 3): three
        contiguous writes instead of interleaved ones. Read-only, like every frame array.
        """
        if self._cloud is None:
            h, w = self.depth.shape
            du, dv = self.shift
            src_v, dst_v = _overlap(h, dv)
            src_u, dst_u = _overlap(w, du)
            planes = np.empty((3, h, w), dtype=_FLOAT)
            for plane in planes:
                _fill_border(plane, dst_v, dst_u)
            z = self.depth[src_v, src_u]
            cam = self.camera
            np.multiply(z, cam.normalised_columns()[None, src_u], out=planes[0, dst_v, dst_u])
            np.multiply(z, cam.normalised_rows()[src_v, None], out=planes[1, dst_v, dst_u])
            planes[2, dst_v, dst_u] = z
            cloud = np.moveaxis(planes, 0, -1)
            cloud.flags.writeable = False
            self._cloud = cloud
        return self._cloud

    def depth_image(self) -> np.ndarray:
        mm = np.nan_to_num(self.depth * 1000.0, nan=0.0, posinf=0.0)
        return np.clip(mm, 0, 65535).astype(np.uint16)


def _overlap(n: int, shift: int) -> tuple[slice, slice]:
    """Source and destination ranges of a 1-D shift by `shift` cells."""
    return slice(max(0, -shift), min(n, n - shift)), slice(max(0, shift), min(n, n + shift))


def _fill_border(image: np.ndarray, rows: slice, cols: slice) -> None:
    """NaN everywhere outside image[rows, cols]."""
    image[:rows.start] = np.nan
    image[rows.stop:] = np.nan
    image[:, :cols.start] = np.nan
    image[:, cols.stop:] = np.nan


def _texture(config: Config, material: str, shape: tuple[int, int], scale: float,
             brightness: float, rng: np.random.Generator) -> np.ndarray:
    """A BGR paint pattern with the material's HSV mean and texture std."""
    colours = config.colours
    mean = np.array(getattr(colours, material), dtype=np.float32)
    std = np.array(getattr(colours, material + "_std"), dtype=np.float32) * scale
    channels = []
    for k in range(3):
        white = rng.standard_normal(shape).astype(np.float32)
        blotch = cv2.GaussianBlur(white, (0, 0), 3.0)
        blotch /= blotch.std() + 1e-6
        noise = 0.7 * blotch + 0.7 * white  # paint blotches plus grain, unit variance
        channels.append(mean[k] + std[k] * noise)
    hue = np.mod(channels[0], 180.0)
    sat = np.clip(channels[1], 0, 255)
    val = np.clip(channels[2] * brightness, 0, 255)
    hsv = np.stack((hue, sat, val), axis=-1).astype(np.uint8)
    bgra = cv2.cvtColor(cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR), cv2.COLOR_BGR2BGRA)
    return _packed(bgra)


def _packed(bgra: np.ndarray) -> np.ndarray:
    """BGRA pixels as one uint32 each, so a masked copy is one 2-D operation."""
    return np.ascontiguousarray(bgra).view(np.uint32).reshape(bgra.shape[:2])


def _unpacked(pixels: np.ndarray) -> np.ndarray:
    return pixels.view(np.uint8).reshape((*pixels.shape, 4))


class Renderer:
    """Renders the frames of one world; textures and noise are drawn once, from the seed."""

    def __init__(self, world: World, config: Config, seed: int) -> None:
        self.world = world
        self.camera = CameraModel.from_config(config)
        self.seed = seed
        cam = self.camera
        self.xn = cam.normalised_columns()
        self.yn = cam.normalised_rows()
        s, c = math.sin(cam.pitch), math.cos(cam.pitch)
        # Ray components in the camera's level frame: forward(v), left(u), up(v).
        self.ray_fwd = (c - s * self.yn).astype(_FLOAT)
        self.ray_left = (-self.xn).astype(_FLOAT)
        self.ray_up = (-s - c * self.yn).astype(_FLOAT)
        with np.errstate(divide="ignore"):
            t_floor = np.where(self.ray_up < 0, cam.mount_z / -self.ray_up, np.inf)
        self.t_floor = t_floor.astype(_FLOAT)
        self.first_floor_row = int(np.argmax(self.ray_up < 0)) if np.any(self.ray_up < 0) \
            else cam.height
        # Farthest horizontal reach of a floor hit in each row (over all columns).
        self.floor_reach = self.t_floor * np.sqrt(self.ray_fwd ** 2
                                                  + float(np.max(self.ray_left ** 2)))
        with np.errstate(divide="ignore"):
            t_top = (config.simulator.room_wall_height - cam.mount_z) / self.ray_up
        self.inv_room_top = np.where(self.ray_up > 0, 1.0 / t_top, 0.0).astype(_FLOAT)
        self.inv_floor = (1.0 / self.t_floor).astype(_FLOAT)
        shape = (cam.height, cam.width)
        rng = np.random.default_rng([seed, 1])
        sensors = world.sensors
        scale = sensors.colour_jitter / config.colours.texture_reference_jitter
        self.textures = {m: _texture(config, m, shape, scale, sensors.brightness, rng)
                         for m in MATERIALS}
        sim = config.simulator
        azimuth = math.radians(sim.light_azimuth)
        self.light = (math.cos(azimuth), math.sin(azimuth))
        self.ambient = sim.ambient
        self.noise_bank = self._noise_bank(int(sim.noise_bank_size), shape, sensors, rng)
        self._prisms = self._build_prisms()
        self._face_gains = {id(p): self._box_face_gains(p[1]) for p in self._prisms
                            if p[0] == "box"}
        heights = {p[3] if p[0] == "box" else p[4] for p in self._prisms}
        self._height_intervals = {h: self._rows_within_height(h, cam.mount_z) for h in heights}

    # -- setup ---------------------------------------------------------------------

    @staticmethod
    def _noise_bank(n: int, shape: tuple[int, int], sensors, rng) -> np.ndarray:
        """Unit depth noise already scaled by the sensor's std at 1 m, NaN at dropouts."""
        bank = rng.standard_normal((n, *shape)).astype(_FLOAT) * _FLOAT(sensors.depth_noise)
        bank[rng.random((n, *shape)) < sensors.depth_dropout] = np.nan
        return bank

    def _build_prisms(self) -> list[tuple]:
        w = self.world
        g, pose = w.garage, w.garage_pose
        d2, w2, t = g.outer_depth / 2, g.outer_width / 2, g.wall_thickness
        pillar_from = d2 - g.pillar_depth
        boxes = [
            ("box", pose, (-d2, -d2 + t, -w2, w2), g.height, None),
            ("box", pose, (-d2 + t, d2, w2 - t, w2), g.height, pillar_from),
            ("box", pose, (-d2 + t, d2, -w2, -w2 + t), g.height, pillar_from),
        ]
        cylinders = [("cylinder", ob.x, ob.y, ob.radius, ob.height, ob.colour)
                     for ob in w.obstacles]
        return boxes + cylinders

    def shade(self, nx, ny):
        """Gain (0-255) of a vertical surface with world normal (nx, ny)."""
        lam = nx * self.light[0] + ny * self.light[1]
        return 255.0 * (self.ambient + (1.0 - self.ambient) * (0.5 + 0.5 * lam))

    def _box_face_gains(self, frame: Pose2D) -> tuple[float, float, float, float]:
        c, s = math.cos(frame.yaw), math.sin(frame.yaw)
        return (self.shade(-c, -s), self.shade(c, s), self.shade(s, -c), self.shade(-s, c))

    # -- frame ---------------------------------------------------------------------

    def render(self, pose: Pose2D, index: int = 0, time: float = 0.0) -> Frame:
        cam = self.camera
        h, w = cam.height, cam.width
        cos_y, sin_y = math.cos(pose.yaw), math.sin(pose.yaw)
        ox, oy = pose.transform(cam.mount_x, cam.mount_y)
        oz = cam.mount_z

        depth = np.empty((h, w), dtype=_FLOAT)
        depth[:] = self.t_floor[:, None]
        pixels = np.empty((h, w), dtype=np.uint32)
        f0 = self.first_floor_row
        pixels[:f0] = self.textures["background"][:f0]
        pixels[f0:] = self.textures["floor"][f0:]
        if self.world.room is not None:
            self._render_room(depth, pixels, ox, oy, cos_y, sin_y)
        gain = np.full((h, w), 255, dtype=np.uint8)
        painted = [box for prism in self._prisms
                   if (box := self._render_prism(prism, depth, pixels, gain, ox, oy, oz,
                                                 pose.yaw)) is not None]
        if painted:  # shade only the rows and columns objects were painted in
            rows = slice(min(r.start for r, _ in painted), max(r.stop for r, _ in painted))
            cols = slice(min(c.start for _, c in painted), max(c.stop for _, c in painted))
            region = _unpacked(pixels)[rows, cols]
            region[:] = cv2.multiply(region, cv2.cvtColor(gain[rows, cols], cv2.COLOR_GRAY2BGRA),
                                     scale=1.0 / 255.0)
        bgr = cv2.cvtColor(_unpacked(pixels), cv2.COLOR_BGRA2BGR)
        bgr.flags.writeable = False

        sensors = self.world.sensors
        noise = self.noise_bank[np.random.default_rng([self.seed, 2, index]).integers(
            len(self.noise_bank))]
        with np.errstate(invalid="ignore"):
            noisy = depth * depth
            noisy *= noise
            noisy += depth
            np.copyto(noisy, np.nan, where=~(depth <= sensors.depth_max))
        return Frame(index, time, bgr, noisy, cam, sensors.registration_shift)

    def _world_rays(self, rows: slice, cols: slice, cos_y: float, sin_y: float):
        fwd = self.ray_fwd[rows, None]
        left = self.ray_left[None, cols]
        return cos_y * fwd - sin_y * left, sin_y * fwd + cos_y * left

    def _render_room(self, depth, pixels, ox, oy, cos_y, sin_y) -> None:
        """Room walls by inverse depth: for a plane it is affine in the ray components, so
        each wall costs one broadcast add, and the wall the ray leaves by is the maximum."""
        room = self.world.room
        x0, x1 = room.centre_x - room.size_x / 2, room.centre_x + room.size_x / 2
        y0, y1 = room.centre_y - room.size_y / 2, room.centre_y + room.size_y / 2
        walls = ((1.0, 0.0, x1 - ox), (-1.0, 0.0, ox - x0), (0.0, 1.0, y1 - oy),
                 (0.0, -1.0, oy - y0))
        # Rows whose floor hit is nearer than the nearest wall in every column see floor only.
        below = np.nonzero(self.floor_reach < min(w[2] for w in walls))[0]
        last = int(below[0]) if below.size else self.camera.height
        if last == 0:
            return
        rows = slice(0, last)
        inverse = None
        for nx, ny, distance in walls:
            # Wall normal in the camera's level frame, divided by the wall's distance.
            a = (nx * cos_y + ny * sin_y) / distance
            b = (-nx * sin_y + ny * cos_y) / distance
            inv = (a * self.ray_fwd[rows])[:, None] + (b * self.ray_left)[None, :]
            inverse = inv if inverse is None else np.maximum(inverse, inv, out=inverse)
        floor = depth[rows]
        in_front = inverse > self.inv_floor[rows, None]
        wall = in_front & (inverse >= self.inv_room_top[rows, None])
        over = in_front & ~wall
        np.copyto(floor, np.reciprocal(inverse), where=wall)
        np.copyto(floor, np.inf, where=over)
        np.copyto(pixels[rows], self.textures["room_wall"][rows], where=wall)
        np.copyto(pixels[rows], self.textures["background"][rows], where=over)

    def _pixel_box(self, corners_world: np.ndarray, ox, oy, oz, yaw) -> tuple[slice, slice] | None:
        cam = self.camera
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = corners_world[:, 0] - ox, corners_world[:, 1] - oy
        level = np.stack((c * dx + s * dy, -s * dx + c * dy, corners_world[:, 2] - oz), axis=1)
        sp, cp = math.sin(cam.pitch), math.cos(cam.pitch)
        xo = -level[:, 1]
        yo = -(sp * level[:, 0] + cp * level[:, 2])
        zo = cp * level[:, 0] - sp * level[:, 2]
        if np.all(zo <= 1e-3):
            return None
        if np.any(zo <= 1e-3):
            return slice(0, cam.height), slice(0, cam.width)
        u = cam.cx + cam.fx * xo / zo
        v = cam.cy + cam.fy * yo / zo
        u0, u1 = max(0, math.floor(u.min()) - 1), min(cam.width, math.ceil(u.max()) + 2)
        v0, v1 = max(0, math.floor(v.min()) - 1), min(cam.height, math.ceil(v.max()) + 2)
        if u0 >= u1 or v0 >= v1:
            return None
        return slice(v0, v1), slice(u0, u1)

    def _rows_within_height(self, height: float, oz: float) -> tuple[np.ndarray, np.ndarray]:
        """Per row, the ray parameters between which the ray is between floor and `height`."""
        up = self.ray_up
        with np.errstate(divide="ignore"):
            t_a = (0.0 - oz) / up
            t_b = (height - oz) / up
        t_lo = np.where(up < 0, t_b, np.where(up > 0, t_a, -np.inf))
        t_hi = np.where(up < 0, t_a, np.where(up > 0, t_b, np.inf))
        return t_lo.astype(_FLOAT)[:, None], t_hi.astype(_FLOAT)[:, None]

    def _render_prism(self, prism, depth, pixels, gain, ox, oy, oz, yaw):
        """Draws one object; returns the pixel box it painted in, or None."""
        if prism[0] == "box":
            return self._render_box(prism, depth, pixels, gain, ox, oy, oz, yaw)
        return self._render_cylinder(prism, depth, pixels, gain, ox, oy, oz, yaw)

    def _render_box(self, prism, depth, pixels, gain, ox, oy, oz, yaw) -> None:
        _, frame, (x0, x1, y0, y1), height, pillar_from = prism
        corners = np.array([(*frame.transform(x, y), z) for x in (x0, x1) for y in (y0, y1)
                            for z in (0.0, height)])
        box = self._pixel_box(corners, ox, oy, oz, yaw)
        if box is None:
            return None
        rows, cols = box
        lx, ly = frame.inverse_transform(ox, oy)
        rel = yaw - frame.yaw
        dxl, dyl = self._world_rays(rows, cols, math.cos(rel), math.sin(rel))
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_x, inv_y = 1.0 / dxl, 1.0 / dyl
            ta, tb = (x0 - lx) * inv_x, (x1 - lx) * inv_x
            tc, td = (y0 - ly) * inv_y, (y1 - ly) * inv_y
        tx_near, tx_far = np.minimum(ta, tb), np.maximum(ta, tb)
        ty_near, ty_far = np.minimum(tc, td), np.maximum(tc, td)
        t_lo, t_hi = (t[rows] for t in self._height_intervals[height])
        enter = np.maximum(np.maximum(tx_near, ty_near), t_lo)
        leave = np.minimum(np.minimum(tx_far, ty_far), t_hi)
        d = depth[rows, cols]
        hit = (enter <= leave) & (enter > 0) & (enter < d)
        if not hit.any():
            return None
        d[hit] = enter[hit]
        # Which face: the slab that set the entry; its outward normal faces the ray.
        g_minus_x, g_plus_x, g_minus_y, g_plus_y = self._face_gains[id(prism)]
        shade = np.where(tx_near >= ty_near, np.where(dxl > 0, g_minus_x, g_plus_x),
                         np.where(dyl > 0, g_minus_y, g_plus_y))
        if pillar_from is None:
            self._paint(pixels, gain, rows, cols, hit, "yellow", shade)
        else:
            with np.errstate(invalid="ignore"):  # rays that miss have infinite entry
                hit_x = lx + enter * dxl
            pillar = hit & (hit_x >= pillar_from - 1e-6)
            self._paint(pixels, gain, rows, cols, hit & ~pillar, "yellow", shade)
            self._paint(pixels, gain, rows, cols, pillar, "violet", shade)
        return box

    def _render_cylinder(self, prism, depth, pixels, gain, ox, oy, oz, yaw) -> None:
        _, cx, cy, radius, height, colour = prism
        corners = np.array([(cx + sx * radius, cy + sy * radius, z) for sx in (-1, 1)
                            for sy in (-1, 1) for z in (0.0, height)])
        box = self._pixel_box(corners, ox, oy, oz, yaw)
        if box is None:
            return None
        rows, cols = box
        wx, wy = self._world_rays(rows, cols, math.cos(yaw), math.sin(yaw))
        px, py = ox - cx, oy - cy
        a = wx * wx + wy * wy
        b = 2.0 * (px * wx + py * wy)
        cc = px * px + py * py - radius * radius
        disc = b * b - 4.0 * a * cc
        with np.errstate(invalid="ignore"):
            root = np.sqrt(disc)
        t0 = (-b - root) / (2.0 * a)
        t1 = (-b + root) / (2.0 * a)
        t_lo, t_hi = (t[rows] for t in self._height_intervals[height])
        enter = np.maximum(t0, t_lo)
        leave = np.minimum(t1, t_hi)
        d = depth[rows, cols]
        hit = (disc >= 0) & (enter <= leave) & (enter > 0) & (enter < d)
        if not hit.any():
            return None
        d[hit] = enter[hit]
        nx = (px + enter * wx) / radius
        ny = (py + enter * wy) / radius
        self._paint(pixels, gain, rows, cols, hit, colour, self.shade(nx, ny))
        return box

    def _paint(self, pixels, gain, rows, cols, mask, material, shade) -> None:
        """Lay unshaded paint and its brightness; render() applies all gains in one pass."""
        np.copyto(pixels[rows, cols], self.textures[material][rows, cols], where=mask)
        np.copyto(gain[rows, cols], shade, where=mask, casting="unsafe")
