"""A mission recorded as a ROS 1 bag of standard messages (docs/recording-format.md).

The writer takes what `RecordingTurtlebot` hands it, as the folder writer does, and each
message goes into the bag at the time the tree first received it (the message's own
stamp in its header):

    <colour>/compressed            sensor_msgs/CompressedImage   JPEG
    <colour_info>                  sensor_msgs/CameraInfo        with each frame
    <depth>/compressedDepth        sensor_msgs/CompressedImage   16UC1 mm, PNG
    <depth_info>                   sensor_msgs/CameraInfo        the cloud's pinhole model
    <odometry>                     nav_msgs/Odometry
    <bumper>, <button>             kobuki_msgs/BumperEvent, ButtonEvent
    <velocity>, <sound>            geometry_msgs/Twist, kobuki_msgs/Sound
    <reset_odometry>               std_msgs/Empty
    <tf>                           tf2_msgs/TFMessage            the camera's mount, once
    <ticks>, <run>                 std_msgs/String               JSON: the tree, the run

(topic names from the config's `bag` section). The organised cloud is stored as its depth
and its pinhole model, fitted to the first cloud (the simulator's cloud is offset from
colour by its registration shift, so the colour camera's K would not do): each point is
rebuilt from its depth to well under a millimetre. Encoding runs on a writer thread, as
for the folder format.
"""

from __future__ import annotations

import json
import math
import queue
import threading
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from rosbags.rosbag1 import Writer

from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.robot.bag_types import (
    BUTTON_EVENT_DEFINITION,
    BUTTON_EVENT_MD5,
    COMPRESSED_DEPTH_FORMAT,
    COMPRESSED_DEPTH_HEADER,
    header,
    msg,
    typestore,
)
from franklin_bt.robot.interface import Stamp
from franklin_bt.robot.recording import kept

_TYPES = {
    "colour": ("/compressed", "sensor_msgs/msg/CompressedImage"),
    "colour_info": ("", "sensor_msgs/msg/CameraInfo"),
    "depth": ("/compressedDepth", "sensor_msgs/msg/CompressedImage"),
    "depth_info": ("", "sensor_msgs/msg/CameraInfo"),
    "odometry": ("", "nav_msgs/msg/Odometry"),
    "bumper": ("", "kobuki_msgs/msg/BumperEvent"),
    "button": ("", "kobuki_msgs/msg/ButtonEvent"),
    "velocity": ("", "geometry_msgs/msg/Twist"),
    "sound": ("", "kobuki_msgs/msg/Sound"),
    "reset_odometry": ("", "std_msgs/msg/Empty"),
    "tf": ("", "tf2_msgs/msg/TFMessage"),
    "ticks": ("", "std_msgs/msg/String"),
    "run": ("", "std_msgs/msg/String"),
}


def require_new_bag(path: Path) -> None:
    """A bag is written new: checked before the robot is touched."""
    if path.exists():
        raise InputError(str(path), "--record", "exists: expected the name of a new .bag file")
    if not path.parent.is_dir() and path.parent.exists():
        raise InputError(str(path), "--record", "its folder is a file")


def fit_pinhole(cloud: np.ndarray) -> tuple[float, float, float, float] | None:
    """fx, fy, cx, cy of an organised cloud: each pixel's point lies on the ray
    x/z = (u - cx)/fx, y/z = (v - cy)/fy; fitted by least squares. None without depth."""
    z = cloud[..., 2]
    valid = np.isfinite(cloud).all(axis=-1) & (z > 0)  # a point may lack x or y alone
    sample = np.zeros_like(valid)
    sample[::4, ::4] = True  # a sample is plenty
    valid &= sample
    v, u = np.nonzero(valid)
    if len(u) < 100:
        return None
    out = []
    for pixel, ratio in ((u, cloud[..., 0][valid] / z[valid]),
                         (v, cloud[..., 1][valid] / z[valid])):
        a = np.stack([ratio.astype(np.float64), np.ones(len(ratio))], axis=1)
        (focal, centre), *_ = np.linalg.lstsq(a, pixel.astype(np.float64), rcond=None)
        out.append((focal, centre))
    (fx, cx), (fy, cy) = out
    return fx, fy, cx, cy


def depth_mm(cloud: np.ndarray) -> np.ndarray:
    """The cloud's z in whole millimetres, 0 where there is none (as the D435 gives it)."""
    z = np.asarray(cloud[..., 2], dtype=np.float32) * np.float32(1000.0)
    z = np.where(np.isfinite(z) & (z > 0), np.rint(z), 0.0)
    return np.minimum(z, 65535).astype(np.uint16)


class BagWriter:
    def __init__(self, path: Path, config: Config, meta: dict[str, Any], *,
                 drop_when_behind: bool) -> None:
        self.path = Path(path)
        require_new_bag(self.path)
        if str(config.bag.colour_format) not in ("jpeg", "png"):
            raise InputError("config", "bag.colour_format", f"expected jpeg or png, got "
                             f"{config.bag.colour_format!r}")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.config = config
        self.topics = config.bag
        self.drop_when_behind = drop_when_behind
        self.meta = dict(meta)
        self.counts = {"images": 0, "clouds": 0, "dropped": 0}
        self.quality = int(config.bag.jpeg_quality)
        self.colour_format = str(config.bag.colour_format)
        self.png_level = int(config.bag.png_level)
        self.depth_model: tuple[float, float, float, float] | None = None
        self._lock = threading.Lock()
        self._writer = Writer(self.path)
        self._writer.open()
        store = typestore()
        self._connections = {}
        for key, (suffix, msgtype) in _TYPES.items():
            extra = {"msgdef": BUTTON_EVENT_DEFINITION, "md5sum": BUTTON_EVENT_MD5} \
                if key == "button" else {"typestore": store}
            self._connections[key] = (self._writer.add_connection(
                getattr(self.topics, key) + suffix, msgtype, **extra), msgtype)
        self._queue: queue.Queue = queue.Queue(maxsize=int(config.recording.queue_frames))
        self._thread = threading.Thread(target=self._write_frames, name="franklin-bag",
                                        daemon=True)
        self._thread.start()
        start = float(self.meta.get("start_time", 0.0))
        self._write(start, "run", msg("std_msgs/msg/String", data=json.dumps(self.meta)))
        self._write(start, "tf", self._mount(start))

    # -- the RecordingWriter interface ----------------------------------------------

    def event(self, t: float, kind: str, **fields: Any) -> None:
        if kind == "cmd":
            vector = "geometry_msgs/msg/Vector3"
            message = msg("geometry_msgs/msg/Twist",
                          linear=msg(vector, x=fields["linear"], y=0.0, z=0.0),
                          angular=msg(vector, x=0.0, y=0.0, z=fields["angular"]))
            self._write(t, "velocity", message)
        elif kind == "odometry":
            self._write(t, "odometry", self._odometry(t, fields))
        elif kind in ("bumper", "button"):
            self._write(t, kind, msg(f"kobuki_msgs/msg/{kind.capitalize()}Event",
                                   **{kind: int(fields[kind]), "state": int(fields["state"])}))
        elif kind == "sound":
            self._write(t, "sound", msg("kobuki_msgs/msg/Sound", value=int(fields["id"])))
        elif kind == "reset_odometry":
            self._write(t, "reset_odometry",
                      msg("std_msgs/msg/Empty", structure_needs_at_least_one_member=0))

    def frame(self, t: float, kind: str, array: np.ndarray, stamp: Stamp | None) -> None:
        with self._lock:
            self.counts[kind + "s"] += 1
        item = (t, kind, kept(array), stamp)
        if not self.drop_when_behind:
            self._queue.put(item)
            return
        try:
            self._queue.put_nowait(item)
        except queue.Full:
            with self._lock:
                self.counts["dropped"] += 1

    def tick_sink(self) -> TickTopic:
        """A file-like sink for the tick log: each line one message on the ticks topic."""
        return TickTopic(self)

    def close(self, **summary: Any) -> None:
        self._queue.put(None)
        self._thread.join()
        end = float(summary.pop("end_time", self.meta.get("start_time", 0.0)))
        final = {**self.meta, **summary, "counts": self.counts}
        self._write(end, "run", msg("std_msgs/msg/String", data=json.dumps(final)))
        self._writer.close()

    # -- messages ------------------------------------------------------------------

    def _write(self, t: float, key: str, message: Any) -> None:
        connection, msgtype = self._connections[key]
        data = typestore().serialize_ros1(message, msgtype)
        with self._lock:
            self._writer.write(connection, max(0, round(t * 1e9)), data)

    def _odometry(self, t: float, fields: dict[str, Any]):
        x, y, yaw = fields["value"]
        stamp = fields.get("stamp", t)
        point = msg("geometry_msgs/msg/Point", x=float(x), y=float(y), z=0.0)
        q = msg("geometry_msgs/msg/Quaternion", x=0.0, y=0.0, z=math.sin(yaw / 2.0),
                w=math.cos(yaw / 2.0))
        pose = msg("geometry_msgs/msg/PoseWithCovariance",
                   pose=msg("geometry_msgs/msg/Pose", position=point, orientation=q),
                   covariance=np.zeros(36))
        vector = msg("geometry_msgs/msg/Vector3", x=0.0, y=0.0, z=0.0)
        twist = msg("geometry_msgs/msg/TwistWithCovariance",
                    twist=msg("geometry_msgs/msg/Twist", linear=vector, angular=vector),
                    covariance=np.zeros(36))
        return msg("nav_msgs/msg/Odometry", header=header(stamp, fields.get("seq", 0), "odom"),
                   child_frame_id=self.topics.base_frame, pose=pose, twist=twist)

    def _mount(self, t: float):
        """base -> camera optical frame: mount offset, then the pitch down, then the
        optical axes (x right, y down, z forward)."""
        camera = self.config.camera
        pitch = math.radians(float(camera.pitch))
        # base (x fwd, y left, z up) from optical: z_opt = forward pitched down, x_opt =
        # right, y_opt = down; as a rotation matrix, then a quaternion.
        forward = np.array([math.cos(pitch), 0.0, -math.sin(pitch)])
        right = np.array([0.0, -1.0, 0.0])
        down = np.cross(forward, right)
        q = _quaternion(np.stack([right, down, forward], axis=1))
        transform = msg("geometry_msgs/msg/Transform",
                        translation=msg("geometry_msgs/msg/Vector3", x=float(camera.mount_x),
                                        y=float(camera.mount_y), z=float(camera.mount_z)),
                        rotation=msg("geometry_msgs/msg/Quaternion", x=q[0], y=q[1], z=q[2],
                                     w=q[3]))
        stamped = msg("geometry_msgs/msg/TransformStamped",
                      header=header(t, 0, self.topics.base_frame),
                      child_frame_id=self.topics.camera_frame, transform=transform)
        return msg("tf2_msgs/msg/TFMessage", transforms=[stamped])

    def _camera_info(self, t: float, seq: int, shape: tuple[int, int], frame: str,
                     model: tuple[float, float, float, float]):
        fx, fy, cx, cy = model
        return msg("sensor_msgs/msg/CameraInfo", header=header(t, seq, frame),
                   height=int(shape[0]), width=int(shape[1]), distortion_model="plumb_bob",
                   D=np.zeros(5), K=np.array([fx, 0, cx, 0, fy, cy, 0, 0, 1], float),
                   R=np.eye(3).ravel(), P=np.array([fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0],
                                                   float),
                   binning_x=0, binning_y=0,
                   roi=msg("sensor_msgs/msg/RegionOfInterest", x_offset=0, y_offset=0,
                           height=0, width=0, do_rectify=False))

    def _write_frames(self) -> None:
        while (item := self._queue.get()) is not None:
            t, kind, array, stamp = item
            seq = stamp.seq if stamp is not None else 0
            stamped = stamp.time if stamp is not None else t
            frame_id = self.topics.camera_frame
            if kind == "image":
                if self.colour_format == "png":
                    _, data = cv2.imencode(".png", array,
                                            [cv2.IMWRITE_PNG_COMPRESSION, self.png_level])
                else:
                    _, data = cv2.imencode(".jpg", array,
                                            [cv2.IMWRITE_JPEG_QUALITY, self.quality])
                self._write(t, "colour", msg("sensor_msgs/msg/CompressedImage",
                                             header=header(stamped, seq, frame_id),
                                             format=self.colour_format, data=data.ravel()))
                K = self.meta.get("rgb_K")
                if K is not None:
                    self._write(t, "colour_info", self._camera_info(
                        stamped, seq, array.shape[:2], frame_id,
                        (K[0][0], K[1][1], K[0][2], K[1][2])))
                continue
            if self.depth_model is None:
                self.depth_model = fit_pinhole(array)
            _, png = cv2.imencode(".png", depth_mm(array), [
                cv2.IMWRITE_PNG_COMPRESSION, self.png_level,
                cv2.IMWRITE_PNG_STRATEGY, cv2.IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY])
            data = np.frombuffer(COMPRESSED_DEPTH_HEADER + png.tobytes(), np.uint8)
            self._write(t, "depth", msg("sensor_msgs/msg/CompressedImage",
                                        header=header(stamped, seq, frame_id),
                                        format=COMPRESSED_DEPTH_FORMAT, data=data))
            if self.depth_model is not None:
                self._write(t, "depth_info", self._camera_info(stamped, seq, array.shape[:2],
                                                               frame_id, self.depth_model))


class TickTopic:
    """The tick log's lines as messages, each at its tick's time."""

    def __init__(self, writer: BagWriter) -> None:
        self.writer = writer

    def write(self, text: str) -> None:
        line = text.rstrip("\n")
        self.writer._write(float(json.loads(line)["t"]), "ticks",
                         msg("std_msgs/msg/String", data=line))

    def close(self) -> None:
        """The bag closes with the writer."""


def _quaternion(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """x, y, z, w of a rotation matrix (its trace is positive for the camera's mount)."""
    m = rotation
    w = math.sqrt(max(0.0, 1.0 + m[0, 0] + m[1, 1] + m[2, 2])) / 2.0
    return ((m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w),
            (m[1, 0] - m[0, 1]) / (4 * w), w)
