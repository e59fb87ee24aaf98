"""Ray-cast colour and depth for the simulated D435, fast enough for hundreds of missions.

Everything in the arena is a vertical prism on a flat floor, and the camera has no roll,
so a pixel's ray splits into a per-row part (forward and vertical) and a per-column part
(sideways). The floor's depth is then one value per row; each object is intersected only
inside the pixel box its bounding prism projects to. Paint texture is a per-material
pattern fixed to the sensor grid (one copy per object instead of a texture lookup per
pixel): it gives the real paint's colour statistics without costing a frame's budget.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from statistics import NormalDist

import cv2
import numpy as np

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D
from franklin_bt.core.lazy_jit import array, compiled
from franklin_bt.robot.sim.clutter import Colour, palette
from franklin_bt.robot.sim.depth_sensor import Capture, IdealDepth, StereoDepth
from franklin_bt.robot.sim.world import World

MATERIALS = ("floor", "room_wall", "background", "yellow", "violet", "red", "green", "blue")
_PLANCK_C2 = 1.438777e-2  # m K: h c / k, the second radiation constant
_FLOAT = np.float32
# Edges of a prism's bounding box whose 8 corners are listed x-major, then y, then z:
# corners joined by an edge differ in one bit of their index.
_PRISM_EDGES = tuple((i, i | bit) for i in range(8) for bit in (1, 2, 4) if not i & bit)


class Frame:
    """One camera frame: colour, and the depth it came with (before registration shift).

    A rendered frame is developed on first read: its colour when `bgr` is read, its depth
    and cloud when `depth` or `cloud()` is (`_Shot`), so a capture that only the colour
    topic carries never pays for the depth model and its cloud, nor a cloud for paint.
    """

    def __init__(self, index: int, time: float, bgr: np.ndarray | None,
                 depth: np.ndarray | None, camera: CameraModel, shift: tuple[int, int],
                 cloud: np.ndarray | None = None, shot: _Shot | None = None) -> None:
        self.index, self.time, self.camera, self.shift = index, time, camera, shift
        self._bgr, self._depth, self._cloud, self._shot = bgr, depth, cloud, shot

    @property
    def bgr(self) -> np.ndarray:
        if self._bgr is None:
            self._bgr = self._shot.colour()
            self._release_shot()
        return self._bgr

    @property
    def depth(self) -> np.ndarray:
        """float32 metres, NaN where the sensor gives none."""
        if self._depth is None:
            self._depth, self._cloud = self._shot.depth_and_cloud()
            self._release_shot()
        return self._depth

    def ground_truth_materials(self) -> np.ndarray:
        """What each pixel sees, as an index into the renderer's materials: the
        simulator's truth, for benchmarks. Read it before the frame's colour and depth."""
        if self._shot is None:
            raise RuntimeError("the frame is developed: its materials are no longer kept")
        return self._shot.material

    def _release_shot(self) -> None:
        if self._bgr is not None and self._depth is not None:
            self._shot = None

    def cloud(self) -> np.ndarray:
        """Organised cloud in the optical frame, offset from colour by the registration shift:
        `cloud[v, u]` is the point seen at colour pixel `(u - du, v - dv)`.

        Stored channel-planar (each of x, y, z contiguous) and viewed as (h, w, 3): three
        contiguous writes instead of interleaved ones. Read-only, like every frame array.
        """
        depth = self.depth  # a shot develops its cloud with its depth
        if self._cloud is None:
            self._cloud = _cloud_of(depth, self.camera, self.shift)
        return self._cloud

    def repeated(self, index: int, time: float) -> Frame:
        """A later frame carrying this one's picture and depth (a frozen camera): new array
        objects over the same data, as a driver republishing a stale image would give."""
        return Frame(index, time, self.bgr.view(), self.depth.view(), self.camera, self.shift,
                     self.cloud().view())

    def with_brightness(self, factor: float) -> Frame:
        bgr = cv2.convertScaleAbs(self.bgr, alpha=factor)
        bgr.flags.writeable = False
        return Frame(self.index, self.time, bgr, self._depth, self.camera, self.shift,
                     self._cloud, self._shot)

    def with_holes(self, holes: np.ndarray) -> Frame:
        depth = np.where(holes, np.float32(np.nan), self.depth)
        depth.flags.writeable = False
        return Frame(self.index, self.time, self._bgr, depth, self.camera, self.shift,
                     shot=self._shot)

    def depth_image(self) -> np.ndarray:
        mm = np.nan_to_num(self.depth * 1000.0, nan=0.0, posinf=0.0)
        return np.clip(mm, 0, 65535).astype(np.uint16)


def _add_grain(bgr: np.ndarray, brighter: np.ndarray, darker: np.ndarray, row: int) -> None:
    """bgr + brighter - darker, both grains read circularly from `row` on."""
    h = bgr.shape[0]
    for dst, src in ((slice(0, h - row), slice(row, h)), (slice(h - row, h), slice(0, row))):
        if dst.start != dst.stop:
            cv2.add(bgr[dst], brighter[src], dst=bgr[dst])
            cv2.subtract(bgr[dst], darker[src], dst=bgr[dst])


def _overlap(n: int, shift: int) -> tuple[slice, slice]:
    """Source and destination ranges of a 1-D shift by `shift` cells."""
    return slice(max(0, -shift), min(n, n - shift)), slice(max(0, shift), min(n, n + shift))


def _fill_border(image: np.ndarray, rows: slice, cols: slice) -> None:
    """NaN everywhere outside image[rows, cols]."""
    image[:rows.start] = np.nan
    image[rows.stop:] = np.nan
    image[:, :cols.start] = np.nan
    image[:, cols.stop:] = np.nan


def _cloud_of(depth: np.ndarray, camera: CameraModel, shift: tuple[int, int]) -> np.ndarray:
    """The organised cloud (h, w, 3 over x, y, z planes) of a depth image, read-only."""
    h, w = depth.shape
    planes = np.empty((3, h, w), dtype=_FLOAT)
    for plane in planes:
        _fill_border(plane, _overlap(h, shift[1])[1], _overlap(w, shift[0])[1])
    _cloud_planes(depth, camera.normalised_columns(), camera.normalised_rows(), shift[0],
                  shift[1], planes)
    cloud = np.moveaxis(planes, 0, -1)
    cloud.flags.writeable = False
    return cloud


@dataclass
class _Shot:
    """A capture's ray-cast scene (what each pixel sees, how far, how lit), developed into
    colour or depth when a reader first asks for one."""

    material: np.ndarray
    gain: np.ndarray
    distance: np.ndarray  # noise-free depth along the optical axis (m), inf: nothing
    textures: np.ndarray
    grain: tuple[np.ndarray, np.ndarray, int]  # brighter, darker, first row
    sensor: IdealDepth | StereoDepth
    capture: Capture
    seed: int
    camera: CameraModel
    shift: tuple[int, int]

    def colour(self) -> np.ndarray:
        bgr = np.empty((*self.material.shape, 3), dtype=np.uint8)
        _paint_pixels(self.material, self.gain, self.textures, bgr)
        # The sensor's grain, saturating as its counts do, from a random row of the bank's
        # entry on: two frames of a robot standing still never get the same grain.
        _add_grain(bgr, *self.grain)
        bgr.flags.writeable = False
        return bgr

    def depth_and_cloud(self) -> tuple[np.ndarray, np.ndarray]:
        pick = np.random.default_rng([self.seed, 5, self.capture.index])
        depth = self.sensor.measure(self.distance, self.material, self.capture, pick)
        depth.flags.writeable = False
        return depth, _cloud_of(depth, self.camera, self.shift)


def _texture(mean: np.ndarray, std: np.ndarray, shape: tuple[int, int], brightness: float,
             tint: np.ndarray | None, rng: np.random.Generator) -> np.ndarray:
    """A BGR paint pattern with an HSV mean and texture std, tinted by the light."""
    channels = []
    for k in range(3):
        white = rng.standard_normal(shape, dtype=np.float32)
        blotch = cv2.GaussianBlur(white, (0, 0), 3.0)
        blotch /= blotch.std() + 1e-6
        noise = 0.7 * blotch + 0.7 * white  # paint blotches plus grain, unit variance
        channels.append(mean[k] + std[k] * noise)
    hue = np.mod(channels[0], 180.0)
    sat = np.clip(channels[1], 0, 255)
    val = np.clip(channels[2] * brightness, 0, 255)
    hsv = np.stack((hue, sat, val), axis=-1).astype(np.uint8)
    bgr = cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR)
    if tint is not None:
        bgr = np.clip(bgr * tint + 0.5, 0, 255).astype(np.uint8)
    return bgr


def light_tint(temperature: float, reference: float, wavelengths_nm) -> np.ndarray | None:
    """Per-channel gains (B, G, R) of a camera balanced for a black body at `reference` K
    that sees one at `temperature` K: Planck's law at each filter's wavelength, relative to
    green. None when the two are the same (the paint as measured)."""
    if temperature == reference:
        return None
    lam = np.asarray(wavelengths_nm, dtype=float) * 1e-9

    def spectrum(kelvin: float) -> np.ndarray:
        radiance = lam ** -5 / np.expm1(_PLANCK_C2 / (lam * kelvin))
        return radiance / radiance[1]

    return (spectrum(temperature) / spectrum(reference)).astype(np.float32)


def _grain_bank(n: int, shape: tuple[int, ...], std: float, rng) -> list:
    """Rounded Gaussian grain, as its parts above and below zero (uint8 each, added with
    saturation by OpenCV). Drawn as random bytes through the normal's inverse CDF: a
    tenth of the cost of drawing seven million normals."""
    quantiles = (np.arange(256) + 0.5) / 256
    table = np.rint(np.array([NormalDist(0.0, std).inv_cdf(q) for q in quantiles]))
    plus = np.clip(table, 0, 255).astype(np.uint8)
    minus = np.clip(-table, 0, 255).astype(np.uint8)
    out = []
    for _ in range(n):
        codes = rng.integers(0, 256, size=shape, dtype=np.uint8)
        out.append((plus[codes], minus[codes]))
    return out


class Renderer:
    """Renders the frames of one world; textures and noise are drawn once, from the seed."""

    def __init__(self, world: World, config: Config, seed: int) -> None:
        self.world = world
        self.camera = CameraModel.from_config(config)
        self.seed = seed
        cam = self.camera
        xn, yn = cam.normalised_columns(), cam.normalised_rows()
        s, c = math.sin(cam.pitch), math.cos(cam.pitch)
        # Ray components in the camera's level frame: forward(v), left(u), up(v).
        self.ray_fwd = (c - s * yn).astype(_FLOAT)
        self.ray_left = (-xn).astype(_FLOAT)
        self.ray_up = (-s - c * yn).astype(_FLOAT)
        with np.errstate(divide="ignore"):
            t_floor = np.where(self.ray_up < 0, cam.mount_z / -self.ray_up, np.inf)
        self.t_floor = t_floor.astype(_FLOAT)
        self.first_floor_row = int(np.argmax(self.ray_up < 0)) if np.any(self.ray_up < 0) \
            else cam.height
        with np.errstate(divide="ignore"):
            t_top = (config.simulator.room_wall_height - cam.mount_z) / self.ray_up
        self.inv_room_top = np.where(self.ray_up > 0, 1.0 / t_top, 0.0).astype(_FLOAT)
        self.inv_floor = (1.0 / self.t_floor).astype(_FLOAT)
        shape = (cam.height, cam.width)
        rng = np.random.default_rng([seed, 1])
        sensors = world.sensors
        self._config = config
        self._texture_scale = sensors.colour_jitter / config.colours.texture_reference_jitter
        sim = config.simulator
        self._tint = light_tint(world.light.colour_temperature, sim.white_balance_reference,
                                sim.channel_wavelengths)
        # Every paint a world may show: the arena's first, then the lab's palette, then the
        # world's own HSV colours. Painted on first use (a world shows few of them), each
        # from its own random stream, so which are used does not change the others.
        named = [n for n in palette(config) if n not in MATERIALS]
        custom = sorted({c for item in world.clutter for s in item.solids()
                         for c in (s.side, s.cap) if isinstance(c, tuple)}
                        | {c for w in world.people for c in w.colours() if isinstance(c, tuple)})
        self.materials: list[Colour] = [*MATERIALS, *named, *custom]
        self.textures = np.zeros((len(self.materials), *shape, 3), dtype=np.uint8)
        self._painted: set[int] = set()
        azimuth = math.radians(sim.light_azimuth)
        self.light = (math.cos(azimuth), math.sin(azimuth))
        self.ambient = sim.ambient
        self._bank_rng = rng
        self.depth_sensor = self._depth_sensor()
        self.set_world(world)

    @functools.cached_property
    def _grain(self) -> np.ndarray:
        """The colour image's grain (no two real frames are the same pixel for pixel),
        drawn at the first render, not before a run's first tick."""
        sim, shape = self._config.simulator, (self.camera.height, self.camera.width)
        return _grain_bank(int(sim.noise_bank_size), (*shape, 3), sim.colour_noise,
                           self._bank_rng)

    def _depth_sensor(self) -> IdealDepth | StereoDepth:
        """The world's depth model (`sensors.depth_model`), each drawing from its own
        stream of the seed."""
        sensors, cam = self.world.sensors, self.camera
        size = int(self._config.simulator.noise_bank_size)
        if sensors.depth_model == "ideal":
            return IdealDepth(sensors, (cam.height, cam.width), size,
                              np.random.default_rng([self.seed, 6]))
        params = self._config.depth_camera.with_values(dict(sensors.depth_camera))
        return StereoDepth(params, float(sensors.depth_max), cam, self.materials,
                           self._floor_area(), size, self.seed)

    def _floor_area(self) -> tuple[float, float, float, float]:
        """Where the floor may show (x0, x1, y0, y1): the room, or a metre round the arena."""
        room = self.world.room
        if room is not None:
            return (room.centre_x - room.size_x / 2, room.centre_x + room.size_x / 2,
                    room.centre_y - room.size_y / 2, room.centre_y + room.size_y / 2)
        w = self.world
        xs = [w.garage_pose.x, w.robot_pose.x, *(ob.x for ob in w.obstacles)]
        ys = [w.garage_pose.y, w.robot_pose.y, *(ob.y for ob in w.obstacles)]
        return min(xs) - 1.0, max(xs) + 1.0, min(ys) - 1.0, max(ys) + 1.0

    def set_world(self, world: World) -> None:
        """The objects to draw (a fault may add one mid-run); textures and noise stay."""
        self.world = world
        self._prisms = self._build_prisms()
        self._face_gains = {id(p): self._box_face_gains(p[1]) for p in self._prisms
                            if p[0] == "box"}
        self._corners = np.array([self._prism_corners(p) for p in self._prisms],
                                 dtype=np.float64).reshape(-1, 8, 3)

    def _paint(self, materials: set[int]) -> None:
        """Each material's texture on its first sight, from its own random stream: which
        are painted, and when, does not change any of them."""
        colours = self._config.colours
        for k in materials - self._painted:
            material = self.materials[k]
            if isinstance(material, str):
                mean, std = getattr(colours, material), getattr(colours, material + "_std")
            else:
                mean, std = material, colours.custom_std
            self.textures[k] = _texture(np.array(mean, dtype=np.float32),
                                        np.array(std, dtype=np.float32) * self._texture_scale,
                                        self.textures.shape[1:3],
                                        self.world.sensors.brightness, self._tint,
                                        np.random.default_rng([self.seed, 1, k]))
            self._painted.add(k)

    def material(self, colour: Colour) -> int:
        return self.materials.index(colour)

    # -- setup ---------------------------------------------------------------------

    def _build_prisms(self) -> list[tuple]:
        """Boxes: ("box", frame, (x0, x1, y0, y1), z0, z1, pillar_from, side, pillar, cap);
        cylinders: ("cylinder", cx, cy, radius, z0, z1, side, cap); materials by index."""
        w, m = self.world, self.material
        g, pose = w.garage, w.garage_pose
        d2, w2, t = g.outer_depth / 2, g.outer_width / 2, g.wall_thickness
        pillar_from = d2 - g.pillar_depth
        yellow, violet = m("yellow"), m("violet")
        boxes = [
            ("box", pose, (-d2, -d2 + t, -w2, w2), 0.0, g.height, None, yellow, yellow, yellow),
            ("box", pose, (-d2 + t, d2, w2 - t, w2), 0.0, g.height, pillar_from, yellow, violet,
             yellow),
            ("box", pose, (-d2 + t, d2, -w2, -w2 + t), 0.0, g.height, pillar_from, yellow,
             violet, yellow),
        ]
        cylinders = [("cylinder", ob.x, ob.y, ob.radius, 0.0, ob.height, m(ob.colour),
                      m(ob.colour)) for ob in w.obstacles]
        clutter_boxes, clutter_cylinders = self._solid_prisms(
            [s for item in w.clutter for s in item.solids()])
        return boxes + clutter_boxes + cylinders + clutter_cylinders

    def _solid_prisms(self, solids) -> tuple[list[tuple], list[tuple]]:
        """Solids (clutter, walkers) as the boxes and cylinders of `_build_prisms`."""
        m = self.material
        boxes, cylinders = [], []
        for s in solids:
            if s.shape == "box":
                boxes.append(("box", s.frame, (-s.half_x, s.half_x, -s.half_y, s.half_y),
                              s.z0, s.z1, None, m(s.side), m(s.side), m(s.cap)))
            else:
                cylinders.append(("cylinder", s.frame.x, s.frame.y, s.half_x, s.z0, s.z1,
                                  m(s.side), m(s.cap)))
        return boxes, cylinders

    def shade(self, nx, ny):
        """Gain (0-255) of a vertical surface with world normal (nx, ny)."""
        lam = nx * self.light[0] + ny * self.light[1]
        return 255.0 * (self.ambient + (1.0 - self.ambient) * (0.5 + 0.5 * lam))

    def _box_face_gains(self, frame: Pose2D) -> tuple[float, float, float, float]:
        c, s = math.cos(frame.yaw), math.sin(frame.yaw)
        return (self.shade(-c, -s), self.shade(c, s), self.shade(s, -c), self.shade(-s, c))

    def _cap_gains(self) -> tuple[float, float]:
        """Gains (0-255) of upward and downward faces."""
        sim = self._config.simulator
        return 255.0 * sim.top_light, 255.0 * sim.underside_light

    # -- frame ---------------------------------------------------------------------

    def render(self, pose: Pose2D, index: int = 0, time: float = 0.0,
               moving: tuple = ()) -> Frame:
        """The frame seen from `pose`; `moving`: solids where they are at this moment
        (the walkers), drawn with the world's."""
        cam = self.camera
        ox, oy = pose.transform(cam.mount_x, cam.mount_y)
        prisms, corners, gains = self._prisms, self._corners, self._face_gains
        if moving:
            boxes, cylinders = self._solid_prisms(moving)
            extra = boxes + cylinders
            prisms = prisms + extra
            corners = np.concatenate((corners, np.array(
                [self._prism_corners(p) for p in extra], dtype=np.float64).reshape(-1, 8, 3)))
            gains = {**gains, **{id(p): self._box_face_gains(p[1]) for p in boxes}}
        boxes, cylinders = self._scene_rows(ox, oy, cam.mount_z, pose.yaw, prisms, corners,
                                            gains)
        self._paint(self._materials_in_view(boxes, cylinders))
        shape = (cam.height, cam.width)
        distance = np.empty(shape, dtype=_FLOAT)
        material = np.empty(shape, dtype=np.uint8)
        gain = np.empty(shape, dtype=np.uint8)
        rng = np.random.default_rng([self.seed, 2, index])
        grain = self._grain
        pick = rng.integers(len(grain), size=2)
        brighter, darker = grain[pick[1]]
        grain_row = int(rng.integers(cam.height))
        _cast(self.ray_fwd, self.ray_left, self.ray_up, self.t_floor, self.inv_floor,
              self.inv_room_top, self.first_floor_row, self._room_planes(ox, oy, pose.yaw),
              self._floor_light(ox, oy, pose.yaw), boxes, cylinders, cam.mount_z,
              self.light[0], self.light[1], self.ambient, distance, material, gain)
        shot = _Shot(material, gain, distance, self.textures, (brighter, darker, grain_row),
                     self.depth_sensor, Capture(index, time, ox, oy, pose.yaw), self.seed,
                     cam, self.world.sensors.registration_shift)
        return Frame(index, time, None, None, cam, shot.shift, shot=shot)

    def _floor_light(self, ox: float, oy: float, yaw: float) -> np.ndarray:
        """The floor's light gradient for the kernel: (gradient per m, the camera's
        distance along its direction, a, b, darkest), where a floor point at depth t seen
        along (fwd, left) lies `offset + t * (a * fwd + b * left)` along it."""
        light = self.world.light
        d = light.gradient_direction
        offset = ox * math.cos(d) + oy * math.sin(d)
        return np.array([light.gradient, offset, math.cos(yaw - d), math.sin(d - yaw),
                         self._config.simulator.darkest_floor])

    def _room_planes(self, ox: float, oy: float, yaw: float) -> np.ndarray:
        """Each room wall as (a, b): its inverse depth along a ray is a*fwd + b*left, since
        a plane's inverse distance is affine in the ray's components."""
        room = self.world.room
        if room is None:
            return np.empty((0, 2))
        x0, x1 = room.centre_x - room.size_x / 2, room.centre_x + room.size_x / 2
        y0, y1 = room.centre_y - room.size_y / 2, room.centre_y + room.size_y / 2
        walls = ((1.0, 0.0, x1 - ox), (-1.0, 0.0, ox - x0), (0.0, 1.0, y1 - oy),
                 (0.0, -1.0, oy - y0))
        c, s = math.cos(yaw), math.sin(yaw)
        return np.array([((nx * c + ny * s) / d, (-nx * s + ny * c) / d)
                         for nx, ny, d in walls])

    @staticmethod
    def _prism_corners(prism: tuple) -> list[tuple[float, float, float]]:
        """The 8 world corners of a prism's bounding box, x-major, then y, then z."""
        if prism[0] == "box":
            _, frame, (x0, x1, y0, y1), z0, z1, *_ = prism
            return [(*frame.transform(x, y), z) for x in (x0, x1) for y in (y0, y1)
                    for z in (z0, z1)]
        _, cx, cy, radius, z0, z1, *_ = prism
        return [(cx + sx * radius, cy + sy * radius, z) for sx in (-1, 1) for sy in (-1, 1)
                for z in (z0, z1)]

    def _materials_in_view(self, boxes: np.ndarray, cylinders: np.ndarray) -> set[int]:
        used = {self.material("floor"), self.material("background")}
        if self.world.room is not None:
            used.add(self.material("room_wall"))
        used.update(int(m) for m in boxes[:, 21:24].ravel())
        used.update(int(m) for m in cylinders[:, 11:13].ravel())
        return used

    def _scene_rows(self, ox, oy, oz, yaw, prisms, corners, gains
                    ) -> tuple[np.ndarray, np.ndarray]:
        """The objects in view as kernel rows: pixel box, then the object in its own frame."""
        boxes, cylinders = [], []
        pixel_boxes = self._pixel_boxes(corners, ox, oy, oz, yaw)
        caps = self._cap_gains()
        for prism, box in zip(prisms, pixel_boxes, strict=True):
            if box is None:
                continue
            if prism[0] == "box":
                _, frame, (x0, x1, y0, y1), z0, z1, pillar_from, side, pillar, cap = prism
                lx, ly = frame.inverse_transform(ox, oy)
                rel = yaw - frame.yaw
                boxes.append((*box, lx, ly, math.cos(rel), math.sin(rel), x0, x1, y0, y1,
                              z0, z1, math.inf if pillar_from is None else pillar_from - 1e-6,
                              *gains[id(prism)], *caps, side, pillar, cap))
            else:
                _, cx, cy, radius, z0, z1, side, cap = prism
                cylinders.append((*box, ox - cx, oy - cy, math.cos(yaw), math.sin(yaw),
                                  radius, z0, z1, side, cap, *caps))
        return (np.array(boxes, dtype=np.float64).reshape(-1, 24),
                np.array(cylinders, dtype=np.float64).reshape(-1, 15))

    def _pixel_boxes(self, corners_world: np.ndarray, ox, oy, oz, yaw) -> list:
        """Each prism's pixel box (v0, v1, u0, u1) from its 8 corners (P, 8, 3), or None out
        of view: all prisms projected at once, clipped at the near plane where a prism
        reaches behind the camera, as a GPU would."""
        cam = self.camera
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = corners_world[..., 0] - ox, corners_world[..., 1] - oy
        forward, left, up = c * dx + s * dy, -s * dx + c * dy, corners_world[..., 2] - oz
        sp, cp = math.sin(cam.pitch), math.cos(cam.pitch)
        xo = -left
        yo = -(sp * forward + cp * up)
        zo = cp * forward - sp * up
        near = 1e-3
        behind = zo <= near
        with np.errstate(divide="ignore", invalid="ignore"):
            u, v = cam.cx + cam.fx * xo / zo, cam.cy + cam.fy * yo / zo
        lows, highs = np.stack((v.min(axis=1), u.min(axis=1)), axis=1), \
            np.stack((v.max(axis=1), u.max(axis=1)), axis=1)
        out = []
        for k in range(len(corners_world)):
            if behind[k].all():
                out.append(None)
                continue
            if behind[k].any():
                x, y, z = _clipped_at(near, xo[k], yo[k], zo[k])
                uk, vk = cam.cx + cam.fx * x / z, cam.cy + cam.fy * y / z
                (v_low, u_low), (v_high, u_high) = (vk.min(), uk.min()), (vk.max(), uk.max())
            else:
                (v_low, u_low), (v_high, u_high) = lows[k], highs[k]
            u0, u1 = max(0, math.floor(u_low) - 1), min(cam.width, math.ceil(u_high) + 2)
            v0, v1 = max(0, math.floor(v_low) - 1), min(cam.height, math.ceil(v_high) + 2)
            out.append(None if u0 >= u1 or v0 >= v1 else (v0, v1, u0, u1))
        return out


def _clipped_at(near: float, x: np.ndarray, y: np.ndarray, z: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A prism's corners in front of the plane z = near, and where its edges cross it."""
    behind = z <= near
    i, j = np.array([(i, j) for i, j in _PRISM_EDGES if behind[i] != behind[j]]).T
    crossing = (near - z[i]) / (z[j] - z[i])
    return tuple(np.concatenate((q[~behind], q[i] + (q[j] - q[i]) * crossing))
                 for q in (x, y, z))


# -- the kernel ----------------------------------------------------------------------
# Compiled passes over the pixels: floor and room walls everywhere, then each object inside
# its pixel box (nearest hit wins, as in a z-buffer), then paint and shade; depth_sensor.py
# makes the depth.
# Rows of `boxes`: v0 v1 u0 u1, camera (lx, ly) and ray rotation (cos, sin) in the box's
# frame, x0 x1 y0 y1, z0 z1, x where the pillar's paint starts, the gains of its -x +x -y
# +y faces, then of its top and bottom, its side, pillar and cap materials. Rows of
# `cylinders`: v0 v1 u0 u1, camera minus centre (px, py), yaw (cos, sin), radius, z0 z1,
# side and cap materials, top and bottom gains.

_FLOOR, _ROOM_WALL, _BACKGROUND = range(3)
_JIT = {"cache": True, "error_model": "numpy", "nogil": True}


@compiled(**_JIT, warm=[(
    *[array("float32", 1)] * 6, "int64", array("float64", 2), array("float64", 1),
    *[array("float64", 2)] * 2, *["float64"] * 4, array("float32", 2), *[array("uint8", 2)] * 2)])
def _cast(ray_fwd, ray_left, ray_up, t_floor, inv_floor, inv_room_top, first_floor_row,
          walls, floor_light, boxes, cylinders, oz, light_x, light_y, ambient, depth, material,
          gain):  # pragma: no cover - compiled; covered by its callers
    """What each pixel's ray meets first: its distance, material and lighting gain."""
    _floor_and_room(ray_fwd, ray_left, t_floor, inv_floor, inv_room_top, first_floor_row,
                    walls, depth, material, gain)
    if floor_light[0] > 0.0:
        _floor_gradient(ray_fwd, ray_left, t_floor, first_floor_row, floor_light, material,
                        gain)
    for k in range(boxes.shape[0]):
        _box(boxes[k], ray_fwd, ray_left, ray_up, oz, depth, material, gain)
    for k in range(cylinders.shape[0]):
        _cylinder(cylinders[k], ray_fwd, ray_left, ray_up, oz, light_x, light_y, ambient,
                  depth, material, gain)


@compiled(**_JIT, warm=[(*[array("uint8", 2)] * 2, array("uint8", 4), array("uint8", 3))])
def _paint_pixels(material, gain, textures, bgr):  # pragma: no cover - compiled
    h, w = material.shape
    for v in range(h):
        for u in range(w):
            m, g = material[v, u], gain[v, u]
            if g == 255:  # most pixels: floor, walls and background are not shaded
                for ch in range(3):
                    bgr[v, u, ch] = textures[m, v, u, ch]
            else:
                for ch in range(3):
                    bgr[v, u, ch] = (np.uint32(textures[m, v, u, ch]) * np.uint32(g) + 127) // 255


@compiled(**_JIT)
def _floor_and_room(ray_fwd, ray_left, t_floor, inv_floor, inv_room_top, first_floor_row,
                    walls, depth, material, gain):  # pragma: no cover - compiled
    """A room wall's inverse depth is affine in the ray's components; the wall a ray leaves
    the room by is the one with the largest."""
    h, w = depth.shape
    room = walls.shape[0] > 0
    for v in range(h):
        fwd = ray_fwd[v]
        below = _FLOOR if v >= first_floor_row else _BACKGROUND
        a0 = a1 = a2 = a3 = 0.0
        if room:
            a0, a1 = walls[0, 0] * fwd, walls[1, 0] * fwd
            a2, a3 = walls[2, 0] * fwd, walls[3, 0] * fwd
        for u in range(w):
            left = ray_left[u]
            d, m = t_floor[v], below
            if room:
                inverse = max(max(a0 + walls[0, 1] * left, a1 + walls[1, 1] * left),
                              max(a2 + walls[2, 1] * left, a3 + walls[3, 1] * left))
                if inverse > inv_floor[v]:
                    if inverse >= inv_room_top[v]:
                        d, m = 1.0 / inverse, _ROOM_WALL
                    else:
                        d, m = np.inf, _BACKGROUND
            depth[v, u] = d
            material[v, u] = m
            gain[v, u] = 255


@compiled(**_JIT)
def _floor_gradient(ray_fwd, ray_left, t_floor, first_floor_row, floor_light, material,
                    gain):  # pragma: no cover - compiled
    """The floor darker along the light's gradient, from the world's origin on."""
    slope, offset, a, b, darkest = (floor_light[0], floor_light[1], floor_light[2],
                                    floor_light[3], floor_light[4])
    h, w = material.shape
    for v in range(first_floor_row, h):
        t, along_fwd = t_floor[v], a * ray_fwd[v]
        for u in range(w):
            if material[v, u] == _FLOOR:
                along = offset + t * (along_fwd + b * ray_left[u])
                light = max(1.0 - slope * max(along, 0.0), darkest)
                gain[v, u] = int(255.0 * light)


@compiled(**_JIT)
def _between(z0, z1, oz, up):  # pragma: no cover - compiled
    """Ray parameters between which a ray from height `oz` rising by `up` is between the
    heights z0 and z1 (empty, lo > hi, when a level ray passes above or below)."""
    if up == 0:
        return (-np.inf, np.inf) if z0 <= oz <= z1 else (np.inf, -np.inf)
    t_a, t_b = (z0 - oz) / up, (z1 - oz) / up
    return min(t_a, t_b), max(t_a, t_b)


@compiled(**_JIT)
def _box(b, ray_fwd, ray_left, ray_up, oz, depth, material, gain):  # pragma: no cover
    """Slab test in the box's own frame; the slab that set the entry is the face hit.
    Branch-free (every store is a select), so the compiler vectorises the row."""
    lx, ly, c, s = b[4], b[5], b[6], b[7]
    x0, x1, y0, y1 = b[8] - lx, b[9] - lx, b[10] - ly, b[11] - ly
    pillar_from = b[14]
    g_minus_x, g_plus_x = np.uint8(b[15]), np.uint8(b[16])
    g_minus_y, g_plus_y = np.uint8(b[17]), np.uint8(b[18])
    side, pillar, cap = np.uint8(b[21]), np.uint8(b[22]), np.uint8(b[23])
    for v in range(int(b[0]), int(b[1])):
        fwd = ray_fwd[v]
        t_lo, t_hi = _between(b[12], b[13], oz, ray_up[v])
        g_cap = np.uint8(b[19]) if ray_up[v] < 0 else np.uint8(b[20])
        depth_row, gain_row, material_row = depth[v], gain[v], material[v]
        for u in range(int(b[2]), int(b[3])):
            left = ray_left[u]
            dx, dy = c * fwd - s * left, s * fwd + c * left
            inv_x, inv_y = 1.0 / dx, 1.0 / dy
            ta, tb = x0 * inv_x, x1 * inv_x
            tc, td = y0 * inv_y, y1 * inv_y
            tx_near, ty_near = min(ta, tb), min(tc, td)
            side_enter = max(tx_near, ty_near)
            enter = max(side_enter, t_lo)
            leave = min(min(max(ta, tb), max(tc, td)), t_hi)
            old = depth_row[u]
            hit = (enter <= leave) & (enter > 0.0) & (enter < old)
            through_cap = t_lo > side_enter
            face_x = g_minus_x if dx > 0 else g_plus_x
            face_y = g_minus_y if dy > 0 else g_plus_y
            face = face_x if tx_near >= ty_near else face_y
            face = g_cap if through_cap else face
            paint = pillar if lx + enter * dx >= pillar_from else side
            paint = cap if through_cap else paint
            depth_row[u] = enter if hit else old
            gain_row[u] = face if hit else gain_row[u]
            material_row[u] = paint if hit else material_row[u]


@compiled(**_JIT)
def _cylinder(c, ray_fwd, ray_left, ray_up, oz, light_x, light_y, ambient, depth, material,
              gain):  # pragma: no cover - compiled
    """Ray against the circle in the floor plane, clipped to the cylinder's heights."""
    radius = c[8]
    cc = c[4] * c[4] + c[5] * c[5] - radius * radius
    for v in range(int(c[0]), int(c[1])):
        fwd = ray_fwd[v]
        t_lo, t_hi = _between(c[9], c[10], oz, ray_up[v])
        g_cap = int(c[13]) if ray_up[v] < 0 else int(c[14])
        for u in range(int(c[2]), int(c[3])):
            left = ray_left[u]
            wx = c[6] * fwd - c[7] * left
            wy = c[7] * fwd + c[6] * left
            a = wx * wx + wy * wy
            half_b = c[4] * wx + c[5] * wy
            disc = half_b * half_b - a * cc
            if disc < 0:
                continue
            root = math.sqrt(disc)
            side_enter = (-half_b - root) / a
            enter = max(side_enter, t_lo)
            leave = min((-half_b + root) / a, t_hi)
            if enter <= leave and 0.0 < enter < depth[v, u]:
                depth[v, u] = enter
                if t_lo > side_enter:  # through the top or the bottom
                    gain[v, u] = g_cap
                    material[v, u] = int(c[12])
                    continue
                nx, ny = (c[4] + enter * wx) / radius, (c[5] + enter * wy) / radius
                lam = nx * light_x + ny * light_y
                gain[v, u] = int(255.0 * (ambient + (1.0 - ambient) * (0.5 + 0.5 * lam)))
                material[v, u] = int(c[11])


@compiled(**_JIT, warm=[(array("float32", 2, readonly=True), *[array("float32", 1)] * 2,
                         "int64", "int64", array("float32", 3))])
def _cloud_planes(depth, xn, yn, du, dv, planes):  # pragma: no cover - compiled
    """The organised cloud from the depth image: the point behind colour pixel (u, v) sits
    at (u + du, v + dv), offset by the registration shift."""
    h, w = depth.shape
    u0, u1 = max(0, -du), min(w, w - du)
    columns = xn[u0:u1]
    for v in range(max(0, -dv), min(h, h - dv)):
        x_row = planes[0, v + dv, u0 + du:u1 + du]
        y_row = planes[1, v + dv, u0 + du:u1 + du]
        z_row = planes[2, v + dv, u0 + du:u1 + du]
        d_row, y_factor = depth[v, u0:u1], yn[v]
        for i in range(u1 - u0):
            z = d_row[i]
            x_row[i] = z * columns[i]
            y_row[i] = z * y_factor
            z_row[i] = z
