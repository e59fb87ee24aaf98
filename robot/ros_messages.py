"""ROS 1 messages as the lab robot's driver hands them over, and numpy views of them.

`robolab_turtlebot` keeps the newest message of each topic (`rgb_msg`, `pc_msg`, `odom`)
and converts it anew on every call: its cloud goes through
`sensor_msgs.point_cloud2.read_points`, a Python loop over all 307,200 points. Read
here straight from the message's bytes with numpy, by its fields, `point_step` and
`row_step`, a conversion costs a few milliseconds. The dataclasses have the standard
messages' field names, so the fake robolab and the tests build what the driver sends.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field

import numpy as np

from franklin_bt.robot.interface import Stamp

FLOAT32, FLOAT64 = 7, 8  # sensor_msgs/PointField datatypes
_FIELD_TYPES = {FLOAT32: "f4", FLOAT64: "f8"}
_STRUCT_TYPES = {FLOAT32: "f", FLOAT64: "d"}
_IMAGE_CHANNELS = {"bgr8": 3, "rgb8": 3, "bgra8": 4, "rgba8": 4, "mono8": 1}
CLOUD_SHAPES = ((480, 640), (360, 480))  # the D435 sizes the lab runs its camera at


@dataclass
class Time:
    """genpy's Time: whole seconds and nanoseconds."""

    secs: int = 0
    nsecs: int = 0

    @classmethod
    def from_sec(cls, t: float) -> Time:
        secs = math.floor(t)
        return cls(int(secs), int(round((t - secs) * 1e9)))

    def to_sec(self) -> float:
        return self.secs + self.nsecs * 1e-9


@dataclass
class Header:
    seq: int = 0
    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
class PointField:
    name: str
    offset: int
    datatype: int
    count: int = 1


@dataclass
class PointCloud2:
    header: Header
    height: int
    width: int
    fields: list[PointField]
    is_bigendian: bool
    point_step: int
    row_step: int
    data: bytes
    is_dense: bool = False


@dataclass
class Image:
    header: Header
    height: int
    width: int
    encoding: str
    is_bigendian: int
    step: int
    data: bytes


@dataclass
class Point:
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0


@dataclass
class Quaternion:
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    w: float = 1.0


@dataclass
class Pose:
    position: Point = field(default_factory=Point)
    orientation: Quaternion = field(default_factory=Quaternion)


@dataclass
class PoseWithCovariance:
    pose: Pose = field(default_factory=Pose)


@dataclass
class Odometry:
    header: Header = field(default_factory=Header)
    child_frame_id: str = "base_footprint"
    pose: PoseWithCovariance = field(default_factory=PoseWithCovariance)


# -- reading -------------------------------------------------------------------------

def stamp_of(msg) -> Stamp | None:
    """The message's `header.stamp` and `header.seq`; None for a message without one."""
    header = getattr(msg, "header", None)
    if header is None:
        return None
    stamp = header.stamp
    seconds = stamp.to_sec() if hasattr(stamp, "to_sec") else stamp.secs + stamp.nsecs * 1e-9
    return Stamp(float(seconds), int(header.seq))


def yaw_of(q) -> float:
    """Heading of a quaternion about z (the robot drives on a flat floor)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def cloud_array(msg, shapes: tuple[tuple[int, int], ...] = CLOUD_SHAPES) -> np.ndarray:
    """An organised (h, w, 3) float32 array of the cloud's x, y, z, NaN kept, read by the
    message's own layout: a view of the message's buffer where x, y, z are neighbouring
    float32 words in the machine's byte order (the realsense driver's layout), a copy
    otherwise. An unorganised cloud (height 1) of a known camera size is laid out in that
    size. ValueError names what does not fit."""
    fields = {f.name: f for f in msg.fields}
    missing = [name for name in "xyz" if name not in fields]
    if missing:
        raise ValueError(f"PointCloud2 has no field {', '.join(missing)}")
    types = [fields[name].datatype for name in "xyz"]
    if any(t not in _FIELD_TYPES for t in types):
        raise ValueError(f"PointCloud2 x, y, z datatypes {types}: expected FLOAT32 (7) or "
                         "FLOAT64 (8)")
    order = ">" if msg.is_bigendian else "<"
    height, width, row_step = int(msg.height), int(msg.width), int(msg.row_step)
    if row_step < width * msg.point_step or len(msg.data) < height * row_step:
        raise ValueError(f"PointCloud2 data of {len(msg.data)} bytes does not hold {height} "
                         f"rows of {row_step} bytes with {width} points of {msg.point_step}")
    shape = camera_shape(width, shapes) if height == 1 else None
    words = _float32_words(msg, [fields[name].offset for name in "xyz"], types, order)
    if words is not None:  # x, y, z side by side in the machine's float32: no copy
        words = words if shape is None else words.reshape(*shape, words.shape[-1])
        first = fields["x"].offset // 4
        cloud = words[..., first:first + 3]
        cloud.flags.writeable = False
        return cloud
    layout = np.dtype({"names": list("xyz"),
                       "formats": [order + _FIELD_TYPES[t] for t in types],
                       "offsets": [fields[name].offset for name in "xyz"],
                       "itemsize": msg.point_step})
    rows = np.frombuffer(msg.data, np.uint8, count=height * row_step).reshape(height, row_step)
    points = rows[:, :width * msg.point_step].view(layout).reshape(height, width)
    if shape is not None:
        points = points.reshape(shape)
    cloud = np.empty((*points.shape, 3), dtype=np.float32)
    for k, name in enumerate("xyz"):
        cloud[..., k] = points[name]
    cloud.flags.writeable = False
    return cloud


def _float32_words(msg, offsets: list[int], types: list[int], order: str
                   ) -> np.ndarray | None:
    """The message's buffer as (height, width, point_step / 4) float32 words, where x, y
    and z are three neighbouring float32 words in the machine's byte order (as the
    realsense driver lays them out): the cloud is then a view of it. None otherwise."""
    native = np.dtype(order + "f4").isnative
    step, row_step = int(msg.point_step), int(msg.row_step)
    if not native or any(t != FLOAT32 for t in types) or offsets[0] % 4 or \
            offsets != [offsets[0], offsets[0] + 4, offsets[0] + 8] or step % 4 or row_step % 4:
        return None
    height, width = int(msg.height), int(msg.width)
    words = np.frombuffer(msg.data, np.float32, count=height * row_step // 4)
    return words.reshape(height, row_step // 4)[:, :width * step // 4].reshape(
        height, width, step // 4)


def camera_shape(points: int, shapes: tuple[tuple[int, int], ...] = CLOUD_SHAPES
                 ) -> tuple[int, int] | None:
    """The camera size a cloud of this many points is organised in, if one fits."""
    return next((shape for shape in shapes if shape[0] * shape[1] == points), None)


def image_array(msg) -> np.ndarray:
    """An (h, w, 3) uint8 BGR view of a colour image, read by its encoding and `step`."""
    channels = _IMAGE_CHANNELS.get(msg.encoding)
    if channels is None:
        raise ValueError(f"Image encoding {msg.encoding!r}: expected one of "
                         f"{', '.join(_IMAGE_CHANNELS)}")
    height, width, step = int(msg.height), int(msg.width), int(msg.step)
    if step < width * channels or len(msg.data) < height * step:
        raise ValueError(f"Image data of {len(msg.data)} bytes does not hold {height} rows of "
                         f"{step} bytes")
    rows = np.frombuffer(msg.data, np.uint8, count=height * step).reshape(height, step)
    pixels = rows[:, :width * channels].reshape(height, width, channels)
    if msg.encoding == "bgr8":
        bgr = pixels
    elif msg.encoding == "mono8":
        bgr = np.repeat(pixels, 3, axis=2)
    elif msg.encoding in ("rgb8", "rgba8"):
        bgr = np.ascontiguousarray(pixels[..., 2::-1])
    else:
        bgr = np.ascontiguousarray(pixels[..., :3])
    bgr.flags.writeable = False
    return bgr


def read_points_one_by_one(msg) -> list[tuple[float, float, float]]:
    """x, y, z of every point, unpacked one point at a time in Python: the way
    `sensor_msgs.point_cloud2.read_points(msg, skip_nans=False, field_names=("x", "y",
    "z"))` does it, and so what robolab's `get_point_cloud()` costs."""
    fields = {f.name: f for f in msg.fields}
    order = ">" if msg.is_bigendian else "<"
    fmt, at = order, 0
    for f in sorted((fields[n] for n in "xyz"), key=lambda f: f.offset):
        fmt += "x" * (f.offset - at) + _STRUCT_TYPES[f.datatype]
        at = f.offset + struct.calcsize(_STRUCT_TYPES[f.datatype])
    unpack_from = struct.Struct(fmt).unpack_from
    data, points = msg.data, []
    for v in range(msg.height):
        offset = v * msg.row_step
        for _ in range(msg.width):
            points.append(unpack_from(data, offset))
            offset += msg.point_step
    return points


def robolab_cloud(msg) -> np.ndarray:
    """The cloud as robolab's `get_point_cloud()` makes it: every point unpacked in Python
    (`read_points_one_by_one`), then shaped as the camera's image where a size fits."""
    points = np.array(read_points_one_by_one(msg))
    shape = camera_shape(len(points))
    return points if shape is None else points.reshape(*shape, 3)


# -- building (what the driver publishes) --------------------------------------------

def header(t: float, seq: int, frame_id: str) -> Header:
    return Header(seq, Time.from_sec(t), frame_id)


def cloud_message(cloud: np.ndarray, t: float, seq: int,
                  frame_id: str = "camera_color_optical_frame") -> PointCloud2:
    """An organised cloud as the realsense driver lays it out: x, y, z, then rgb, in 32
    bytes a point (PCL's PointXYZRGB); the rgb field is left zero."""
    height, width = cloud.shape[:2]
    points = np.zeros((height, width, 8), dtype="<f4")
    points[..., :3] = cloud
    fields = [PointField(name, 4 * k, FLOAT32) for k, name in enumerate("xyz")]
    fields.append(PointField("rgb", 16, FLOAT32))
    return PointCloud2(header(t, seq, frame_id), height, width, fields, False, 32,
                       32 * width, points.tobytes(), False)


def image_message(bgr: np.ndarray, t: float, seq: int,
                  frame_id: str = "camera_color_optical_frame") -> Image:
    height, width = bgr.shape[:2]
    return Image(header(t, seq, frame_id), height, width, "bgr8", 0, 3 * width,
                 np.ascontiguousarray(bgr).tobytes())


def odometry_message(x: float, y: float, yaw: float, t: float, seq: int) -> Odometry:
    orientation = Quaternion(0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))
    return Odometry(header(t, seq, "odom"), "base_footprint",
                    PoseWithCovariance(Pose(Point(x, y, 0.0), orientation)))
