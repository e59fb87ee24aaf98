"""A ROS 1 bag read as a recording (replay.Recording's interface), for `franklin replay`.

It reads this project's bags (bag_recording) and bags made with `rosbag record` on the
lab robot, by the topic names of the config's `bag` section: colour as a JPEG
`<colour>/compressed` or a raw `<colour>` Image; the cloud as `<depth>/compressedDepth`
(PNG) or a raw 16UC1 `<depth>` Image, each with `<depth_info>`, or as the organised
`<cloud>` itself. Readings and events are read first; frames are decoded when the replay
reaches them, in time order, so a long bag never sits in memory.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from rosbags.rosbag1 import Reader, ReaderError

from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.robot.bag_types import seconds, typestore
from franklin_bt.robot.replay import Stream, event_stamp
from franklin_bt.robot.ros_messages import cloud_array, image_array, yaw_of

_COMPRESSED = "sensor_msgs/msg/CompressedImage"
_IMAGE = "sensor_msgs/msg/Image"


def cloud_from_depth(depth: np.ndarray, model: tuple[float, float, float, float]
                     ) -> np.ndarray:
    """The organised cloud of a 16UC1 depth image in mm: each pixel's point on its ray,
    NaN where the depth is 0 (none)."""
    fx, fy, cx, cy = model
    h, w = depth.shape
    z = np.where(depth > 0, depth.astype(np.float32) * np.float32(0.001), np.float32(np.nan))
    cloud = np.empty((h, w, 3), dtype=np.float32)
    cloud[..., 0] = z * ((np.arange(w) - cx) / fx).astype(np.float32)[None, :]
    cloud[..., 1] = z * ((np.arange(h) - cy) / fy).astype(np.float32)[:, None]
    cloud[..., 2] = z
    cloud.flags.writeable = False
    return cloud


def _model(info) -> tuple[float, float, float, float]:
    K = np.asarray(info.K, dtype=float)
    return float(K[0]), float(K[4]), float(K[2]), float(K[5])


class _Frames:
    """One topic's messages, decoded one by one in time order as the replay asks."""

    def __init__(self, path: Path, topic: str, decode: Callable[[Any], np.ndarray]) -> None:
        self.path, self.topic, self.decode = path, topic, decode
        self._reader: Reader | None = None
        self._messages: Iterator | None = None
        self._next = 0

    def get(self, index: int) -> np.ndarray | None:
        if self._messages is None or index < self._next:
            self.close()
            self._reader = Reader(self.path)
            self._reader.open()
            connections = [c for c in self._reader.connections if c.topic == self.topic]
            self._messages = self._reader.messages(connections=connections)
            self._next = 0
        for connection, _, raw in self._messages:
            self._next += 1
            if self._next - 1 == index:
                return self.decode(typestore().deserialize_ros1(raw, connection.msgtype))
        return None

    def close(self) -> None:
        if self._reader is not None:
            self._reader.close()
            self._reader = None


class BagRecording:
    """A bag's readings and events, checked before anything is replayed."""

    def __init__(self, path: str | Path, config: Config) -> None:
        self.path = Path(path)
        self.damaged: list[str] = []
        topics = config.bag
        self.manifest: dict[str, Any] = {}
        self.events: list[dict[str, Any]] = []
        self.depth_model: tuple[float, float, float, float] | None = None
        try:
            reader = Reader(self.path)
            reader.open()
        except (ReaderError, OSError) as exc:
            raise InputError(str(path), "", f"not a ROS 1 bag ({str(exc)[:80]})") from None
        try:
            found = {c.topic: c.msgtype for c in reader.connections}
            colour = self._choose(found, ((topics.colour + "/compressed", _COMPRESSED),
                                          (topics.colour, _IMAGE)), "colour")
            cloud = self._choose(found, ((topics.depth + "/compressedDepth", _COMPRESSED),
                                         (topics.depth, _IMAGE),
                                         (topics.cloud, "sensor_msgs/msg/PointCloud2")),
                                 "depth or cloud")
            wanted = {topics.odometry, topics.bumper, topics.button, topics.run,
                      topics.colour_info, topics.depth_info, colour, cloud}
            self._read(reader, wanted, topics, colour, cloud)
        finally:
            reader.close()
        if not any(e["kind"] == "odometry" for e in self.events):
            raise InputError(str(path), topics.odometry, "no odometry in the bag (the topic is "
                             "set by bag.odometry in the config)")
        decode_colour = _decode_compressed if found[colour] == _COMPRESSED else image_array
        self._images = _Frames(self.path, colour, decode_colour)
        self._clouds = _Frames(self.path, cloud, self._cloud_decoder(found[cloud]))
        self.events.sort(key=lambda e: e["t"])

    def _choose(self, found: dict[str, str], options, what: str) -> str:
        for topic, msgtype in options:
            if found.get(topic) == msgtype:
                return topic
        listed = ", ".join(f"{t} ({m.split('/')[-1]})" for t, m in options)
        raise InputError(str(self.path), "", f"no {what} topic: expected one of {listed} "
                         "(names from the config's bag section)")

    def _read(self, reader: Reader, wanted: set[str], topics, colour: str, cloud: str) -> None:
        counts = {"image": 0, "cloud": 0}
        store = typestore()
        connections = [c for c in reader.connections if c.topic in wanted]
        for connection, timestamp, raw in reader.messages(connections=connections):
            t = timestamp * 1e-9
            topic = connection.topic
            message = store.deserialize_ros1(raw, connection.msgtype)
            if topic == topics.run:
                self.manifest.update(json.loads(message.data))
            elif topic == topics.odometry:
                p = message.pose.pose
                self._event(t, "odometry", message, value=[p.position.x, p.position.y,
                                                           yaw_of(p.orientation)])
            elif topic in (topics.bumper, topics.button):
                kind = "bumper" if topic == topics.bumper else "button"
                self.events.append({"t": t, "kind": kind, kind: int(getattr(message, kind)),
                                    "state": int(message.state)})
            elif topic == topics.colour_info:
                self.manifest.setdefault("rgb_K", np.asarray(message.K).reshape(3, 3).tolist())
            elif topic == topics.depth_info:
                self.depth_model = self.depth_model or _model(message)
            elif topic in (colour, cloud):
                kind = "image" if topic == colour else "cloud"
                self._event(t, kind, message, file=f"{kind}:{counts[kind]}")
                counts[kind] += 1
        self.manifest["counts"] = {"images": counts["image"], "clouds": counts["cloud"]}

    def _event(self, t: float, kind: str, message, **fields: Any) -> None:
        h = message.header
        self.events.append({"t": t, "kind": kind, "stamp": seconds(h.stamp), "seq": int(h.seq),
                            **fields})

    def _cloud_decoder(self, msgtype: str) -> Callable[[Any], np.ndarray]:
        if msgtype == "sensor_msgs/msg/PointCloud2":
            return cloud_array
        model = self.depth_model
        if model is None:
            raise InputError(str(self.path), "", "depth images without camera info: the "
                             "cloud cannot be rebuilt (bag.depth_info in the config)")
        if msgtype == _COMPRESSED:
            return lambda m: cloud_from_depth(_decode_depth(m), model)
        return lambda m: cloud_from_depth(
            np.frombuffer(bytes(m.data), "<u2" if not m.is_bigendian else ">u2")
            .reshape(m.height, m.step // 2)[:, :m.width], model)

    # -- Recording's interface -----------------------------------------------------

    @property
    def start(self) -> float:
        return float(self.manifest.get("start_time", self.events[0]["t"]))

    @property
    def end(self) -> float:
        return float(self.events[-1]["t"])

    def stream(self, kind: str, value: Callable[[dict[str, Any]], Any]) -> Stream:
        chosen = [e for e in self.events if e["kind"] == kind]
        return Stream([float(e["t"]) for e in chosen], [value(e) for e in chosen],
                      [event_stamp(e, i) for i, e in enumerate(chosen)])

    def load_image(self, name: str) -> np.ndarray | None:
        return self._load(self._images, name)

    def load_cloud(self, name: str) -> np.ndarray | None:
        return self._load(self._clouds, name)

    def _load(self, frames: _Frames, name: str) -> np.ndarray | None:
        try:
            return frames.get(int(name.split(":")[1]))
        except (ValueError, cv2.error) as exc:
            self.damaged.append(f"{self.path}: {name} damaged ({exc.__class__.__name__}); "
                                "replayed as a dropped frame")
            return None


def _decode_compressed(message) -> np.ndarray:
    image = cv2.imdecode(np.asarray(message.data, np.uint8), cv2.IMREAD_COLOR)
    if image is None:
        raise ValueError("not a JPEG or PNG image")
    image.flags.writeable = False
    return image


def _decode_depth(message) -> np.ndarray:
    if "compressedDepth" not in message.format:
        raise ValueError(f"format {message.format!r} is not compressedDepth")
    depth = cv2.imdecode(np.asarray(message.data[12:], np.uint8), cv2.IMREAD_UNCHANGED)
    if depth is None or depth.dtype != np.uint16 or depth.ndim != 2:
        raise ValueError("not a 16-bit PNG depth image")
    return depth
