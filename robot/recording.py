"""A mission's recording: what the robot saw and did, in open files (docs/recording-format.md).

`RecordingTurtlebot` wraps any robot (simulated or lab) and writes every reading the tree
takes, every command, event and sound, with its time stamp on the robot's clock:

    manifest.json      format, version, robot, tree, intrinsics, counts
    events.jsonl       one JSON object a line, in time order
    images/NNNNNN.npz  colour frames (`bgr`, uint8 480x640x3)
    clouds/NNNNNN.npz  organised clouds (`xyz`, int16 3x480x640 in `unit` metres, -32768 = none)
    ticks.jsonl        the tree's statuses and blackboard writes per tick (franklin run's log)

Frames are compressed by a writer thread so the control loop never waits on zlib. On the
real robot, if the writer falls behind by more than the configured queue, the oldest
waiting frame is dropped and counted in the manifest rather than delaying a tick; the
simulator waits for the writer instead and keeps every frame.
"""

from __future__ import annotations

import json
import queue
import threading
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.robot.interface import BumperEvent, ButtonEvent, Stamp, Turtlebot

FORMAT = "franklin-recording"
VERSION = 1
NO_POINT = np.iinfo(np.int16).min


def encode_cloud(cloud: np.ndarray, unit: float) -> np.ndarray:
    """(h, w, 3) float metres to (3, h, w) int16 in `unit`; NaN to NO_POINT. Planes, not
    interleaved: each compresses on its own far better."""
    planes = np.moveaxis(np.asarray(cloud, dtype=np.float32), -1, 0)
    scaled = np.rint(planes / unit)
    limit = np.iinfo(np.int16).max
    return np.where(np.isfinite(scaled) & (np.abs(scaled) <= limit), scaled,
                    NO_POINT).astype(np.int16)


def decode_cloud(xyz: np.ndarray, unit: float) -> np.ndarray:
    planes = np.where(xyz == NO_POINT, np.nan, xyz.astype(np.float32) * np.float32(unit))
    return np.ascontiguousarray(np.moveaxis(planes, 0, -1), dtype=np.float32)


def write_npz(path: Path, level: int, **arrays: np.ndarray) -> None:
    """np.savez_compressed at a chosen zlib level (numpy's own is fixed at 6)."""
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=level) as archive:
        for name, array in arrays.items():
            with archive.open(f"{name}.npy", "w") as handle:
                array = np.asarray(array)  # (ascontiguousarray would make a scalar 1-D)
                np.lib.format.write_array(handle, array if array.flags.c_contiguous else
                                          np.ascontiguousarray(array), allow_pickle=False)


def kept(array: np.ndarray) -> np.ndarray:
    """A frame for the writer thread: a robot's frames are read-only (simulated and lab
    alike) and kept as they are; anything writable is copied, as the tree may not be done
    with it."""
    return array if not array.flags.writeable else np.array(array, copy=True)


def require_empty(folder: Path) -> None:
    """A recording never mixes with another: checked before the robot is touched."""
    if folder.exists() and (not folder.is_dir() or any(folder.iterdir())):
        raise InputError(str(folder), "--record", "expected a new or empty folder for the "
                         "recording")


class RecordingWriter:
    def __init__(self, folder: Path, config: Config, meta: dict[str, Any], *,
                 drop_when_behind: bool) -> None:
        """`drop_when_behind`: a real robot's loop must never wait for the disk; a
        simulated one can, and then every frame is kept."""
        self.folder = Path(folder)
        self.drop_when_behind = drop_when_behind
        require_empty(self.folder)
        for sub in ("images", "clouds"):
            (self.folder / sub).mkdir(parents=True, exist_ok=True)
        rec = config.recording
        self.level = int(rec.compress_level)
        self.unit = float(rec.cloud_unit)
        self.meta = {"format": FORMAT, "version": VERSION, "cloud_unit": self.unit, **meta}
        self.counts = {"images": 0, "clouds": 0, "dropped": 0}
        self._events = (self.folder / "events.jsonl").open("w", encoding="utf-8")
        self._lock = threading.Lock()
        self._queue: queue.Queue = queue.Queue(maxsize=int(rec.queue_frames))
        self._thread = threading.Thread(target=self._write_frames, name="franklin-recorder",
                                        daemon=True)
        self._thread.start()
        self._write_manifest()

    def event(self, t: float, kind: str, **fields: Any) -> None:
        with self._lock:
            self._events.write(json.dumps({"t": round(t, 6), "kind": kind, **fields}) + "\n")

    def frame(self, t: float, kind: str, array: np.ndarray, stamp: Stamp | None) -> None:
        """A new colour image (kind "image") or cloud ("cloud"), seen at time t."""
        with self._lock:
            index = self.counts[kind + "s"]
            self.counts[kind + "s"] += 1
        name = f"{kind}s/{index:06d}.npz"
        self.event(t, kind, file=name, **stamp_fields(stamp))
        item = (name, kind, kept(array))
        if not self.drop_when_behind:
            self._queue.put(item)
            return
        while True:
            try:
                self._queue.put_nowait(item)
                return
            except queue.Full:
                try:
                    self._queue.get_nowait()
                    self.counts["dropped"] += 1
                except queue.Empty:
                    pass

    def _write_frames(self) -> None:
        while (item := self._queue.get()) is not None:
            name, kind, array = item
            if kind == "image":
                write_npz(self.folder / name, self.level, bgr=array)
            else:
                write_npz(self.folder / name, self.level, xyz=encode_cloud(array, self.unit),
                          unit=np.float64(self.unit))

    def _write_manifest(self) -> None:
        manifest = {**self.meta, "counts": self.counts}
        (self.folder / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")

    def close(self, **summary: Any) -> None:
        self._queue.put(None)
        self._thread.join()
        with self._lock:
            self._events.close()
        self.meta.update(summary)
        self._write_manifest()


def stamp_fields(stamp: Stamp | None) -> dict[str, Any]:
    return {} if stamp is None else {"stamp": round(stamp.time, 6), "seq": int(stamp.seq)}


class _Closed:
    """The writer of a recording already closed: a robot outliving its recording (the
    simulator's button still coming up after the run) goes on unrecorded."""

    def event(self, t: float, kind: str, **fields: Any) -> None:
        pass

    def frame(self, t: float, kind: str, array: np.ndarray, stamp: Stamp | None) -> None:
        pass


class RecordingTurtlebot(Turtlebot):
    """Any robot, with everything the tree reads and does written to a recording."""

    def __init__(self, inner: Turtlebot, writer: RecordingWriter) -> None:
        self.inner = inner
        self.clock = inner.clock
        self.writer = writer
        self._last: dict[str, Any] = {}
        self._shutdown_logged = False

    def close(self, **summary: Any) -> None:
        """Closes the recording with its summary; the robot goes on unrecorded."""
        writer, self.writer = self.writer, _Closed()
        writer.close(**summary)

    def _now(self) -> float:
        return self.clock.now()

    def _new(self, kind: str, value: Any, stamp: Stamp | None) -> bool:
        """True the first time a reading is handed out: a new stamp where the robot gives
        them; otherwise a new array object (the same odometry values: one reading)."""
        if value is None:
            return False
        if stamp is not None:
            identity: Any = stamp
        elif kind == "odometry":
            identity = tuple(float(v) for v in value)
        else:
            identity = id(value)
        if self._last.get(kind) == identity:
            return False
        self._last[kind] = identity
        return True

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        self.inner.cmd_velocity(linear, angular)
        self.writer.event(self._now(), "cmd", linear=float(linear), angular=float(angular))

    def get_odometry(self) -> np.ndarray | None:
        odometry = self.inner.get_odometry()
        stamp = self.inner.get_odometry_stamp()
        if self._new("odometry", odometry, stamp):
            self.writer.event(self._now(), "odometry", value=[float(v) for v in odometry],
                              **stamp_fields(stamp))
        return odometry

    def get_odometry_stamp(self) -> Stamp | None:
        return self.inner.get_odometry_stamp()

    def get_rgb_stamp(self) -> Stamp | None:
        return self.inner.get_rgb_stamp()

    def get_point_cloud_stamp(self) -> Stamp | None:
        return self.inner.get_point_cloud_stamp()

    def reset_odometry(self) -> None:
        self.inner.reset_odometry()
        self.writer.event(self._now(), "reset_odometry")

    def get_rgb_image(self) -> np.ndarray | None:
        image = self.inner.get_rgb_image()
        stamp = self.inner.get_rgb_stamp()
        if self._new("image", image, stamp):
            self.writer.frame(self._now(), "image", image, stamp)
        return image

    def get_point_cloud(self) -> np.ndarray | None:
        cloud = self.inner.get_point_cloud()
        stamp = self.inner.get_point_cloud_stamp()
        if self._new("cloud", cloud, stamp):
            self.writer.frame(self._now(), "cloud", cloud, stamp)
        return cloud

    def get_depth_image(self) -> np.ndarray | None:
        return self.inner.get_depth_image()

    def get_rgb_K(self) -> np.ndarray | None:
        return self.inner.get_rgb_K()

    def get_depth_K(self) -> np.ndarray | None:
        return self.inner.get_depth_K()

    def register_bumper_event_cb(self, cb: Callable[[BumperEvent], None]) -> None:
        def recorded(event: BumperEvent) -> None:
            self.writer.event(self._now(), "bumper", bumper=event.bumper, state=event.state)
            cb(event)

        self.inner.register_bumper_event_cb(recorded)

    def register_button_event_cb(self, cb: Callable[[ButtonEvent], None]) -> None:
        def recorded(event: ButtonEvent) -> None:
            self.writer.event(self._now(), "button", button=event.button, state=event.state)
            cb(event)

        self.inner.register_button_event_cb(recorded)

    def play_sound(self, sound_id: int = 0) -> None:
        self.inner.play_sound(sound_id)
        self.writer.event(self._now(), "sound", id=int(sound_id))

    def is_shutting_down(self) -> bool:
        down = self.inner.is_shutting_down()
        if down and not self._shutdown_logged:
            self._shutdown_logged = True
            self.writer.event(self._now(), "shutdown")
        return down


def intrinsics(robot: Turtlebot) -> dict[str, Any]:
    """The camera matrices for the manifest (None where the robot gives none)."""
    def listed(K: np.ndarray | None) -> list | None:
        return None if K is None else np.asarray(K, dtype=float).round(6).tolist()

    return {"rgb_K": listed(robot.get_rgb_K()), "depth_K": listed(robot.get_depth_K())}
