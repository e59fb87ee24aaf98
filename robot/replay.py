"""A recorded mission served through the robot interface, to re-run perception, the map
and the tree's decisions offline on what the robot really saw.

Open loop: commands are logged, not acted on, so the readings are exactly the recorded
ones whatever the replayed tree decides. Time starts where the recording did and
advances only when the runner sleeps; each reading is the newest one recorded at or
before the current time; bumper and button events reach their callbacks when the
clock passes their time stamps; once past the last event the robot is "shutting down".
"""

from __future__ import annotations

import bisect
import json
import math
import zipfile
import zlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from franklin_bt.core.config import Config, load_config
from franklin_bt.core.errors import InputError
from franklin_bt.core.input_files import read_bounded, read_npy
from franklin_bt.robot.interface import BumperEvent, ButtonEvent, Clock, Stamp, Turtlebot
from franklin_bt.robot.recording import FORMAT, VERSION, decode_cloud

_EPS = 1e-6  # s: a reading stamped at a tick's time belongs to that tick


@dataclass
class Stream:
    """Time-ordered readings of one kind, with their messages' stamps."""

    times: list[float]
    values: list[Any]
    stamps: list[Stamp]

    def at(self, t: float) -> Any:
        i = bisect.bisect_right(self.times, t + _EPS)
        return self.values[i - 1] if i else None

    def stamp_at(self, t: float) -> Stamp | None:
        i = bisect.bisect_right(self.times, t + _EPS)
        return self.stamps[i - 1] if i else None


class Recording:
    """A recording folder, read and checked before anything is replayed: the manifest and
    the event log within their sizes, every event well formed, frame files named inside
    the folder. A frame file found damaged when it is needed (truncated, corrupted, or an
    array of the wrong shape) is replayed as a dropped frame and listed in `damaged`; a
    last event line cut short (the recorder stopped mid-write) ends the replay there,
    with a warning in `damaged` too."""

    def __init__(self, folder: str | Path, limits: Config | None = None) -> None:
        self.folder = Path(folder)
        self.limits = limits or load_config().input
        self.damaged: list[str] = []
        manifest_path = self.folder / "manifest.json"
        if not manifest_path.is_file():
            raise InputError(str(folder), "manifest.json", "not a recording folder (no "
                             "manifest.json); record one with franklin run ... --record DIR")
        self.manifest = self._manifest(manifest_path)
        self.events = self._events(self.folder / "events.jsonl")
        self.unit = float(self.manifest["cloud_unit"])

    def _manifest(self, path: Path) -> dict[str, Any]:
        data = read_bounded(path, int(self.limits.file_bytes))
        try:
            manifest = json.loads(data)
        except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
            raise InputError(str(path), "", f"not valid JSON ({exc.__class__.__name__})",
                             getattr(exc, "lineno", None)) from None
        if not isinstance(manifest, dict):
            raise InputError(str(path), "", "expected a JSON object")
        if manifest.get("format") != FORMAT or manifest.get("version") != VERSION:
            raise InputError(str(path), "format", f"expected {FORMAT} version {VERSION}, got "
                             f"{manifest.get('format')!r} version {manifest.get('version')!r}")
        unit = manifest.get("cloud_unit")
        if isinstance(unit, bool) or not isinstance(unit, int | float) or \
                not math.isfinite(unit) or unit <= 0:
            raise InputError(str(path), "cloud_unit", f"expected a positive number, got {unit!r}")
        return manifest

    def _events(self, path: Path) -> list[dict[str, Any]]:
        data = read_bounded(path, int(self.limits.recording_events_bytes), "events.jsonl",
                            "input.recording_events_bytes")
        lines = data.split(b"\n")
        complete = lines[-1] == b""  # every event ends with a newline as it is written
        if complete:
            lines.pop()
        events = []
        for number, line in enumerate(lines, start=1):
            event = _event(line)
            if event is None:
                if number == len(lines) and not complete:  # cut short: replay up to it
                    self.damaged.append(f"{path}:{number}: the last event is cut short; the "
                                        "replay ends before it")
                    break
                raise InputError(str(path), "", "expected a JSON object with a finite t, a "
                                 "kind, and for frames a file name in the folder", number)
            events.append(event)
        return events

    @property
    def start(self) -> float:
        return float(self.manifest.get("start_time", self.events[0]["t"] if self.events
                                       else 0.0))

    @property
    def end(self) -> float:
        return float(self.events[-1]["t"]) if self.events else self.start

    def stream(self, kind: str, value: Callable[[dict[str, Any]], Any]) -> Stream:
        chosen = [e for e in self.events if e["kind"] == kind]
        return Stream([float(e["t"]) for e in chosen], [value(e) for e in chosen],
                      [event_stamp(e, i) for i, e in enumerate(chosen)])

    def load_image(self, name: str) -> np.ndarray | None:
        return self._member(name, "bgr", lambda s: len(s) == 3 and s[2] == 3, np.uint8)

    def load_cloud(self, name: str) -> np.ndarray | None:
        xyz = self._member(name, "xyz", lambda s: len(s) == 3 and s[0] == 3, np.int16)
        unit = self._member(name, "unit", lambda s: s == (), np.float64) \
            if xyz is not None else None
        return None if unit is None else decode_cloud(xyz, float(unit))

    def _member(self, name: str, member: str, fits: Callable[[tuple[int, ...]], bool],
                dtype: type) -> np.ndarray | None:
        """One array of a frame file, its shape and type read from its header before its
        data (a header may claim any size); None (a dropped frame) when the file is
        missing or damaged."""
        path = self.folder / name
        if not path.is_file():  # dropped by a writer that fell behind: a stale frame
            return None
        side = int(self.limits.frame_side)

        def check(shape: tuple[int, ...], fortran: bool, found: np.dtype) -> None:
            if not fits(shape) or found != np.dtype(dtype) or fortran or \
                    any(n > side for n in shape):
                raise ValueError(f"{member} is {found} {shape}, not a frame of "
                                 f"{np.dtype(dtype)} up to {side} px a side")

        try:
            with zipfile.ZipFile(path) as archive, archive.open(f"{member}.npy") as handle:
                return read_npy(handle, check)
        except (zipfile.BadZipFile, KeyError, ValueError, OSError, EOFError,
                zlib.error) as exc:
            self.damaged.append(f"{path}: damaged ({exc.__class__.__name__}: "
                                f"{str(exc)[:120]}); replayed as a dropped frame")
            return None


def _event(line: bytes) -> dict[str, Any] | None:
    """One event of the log, or None when it is not well formed."""
    try:
        event = json.loads(line)
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError):
        return None
    if not isinstance(event, dict) or not isinstance(event.get("kind"), str):
        return None
    t = event.get("t")
    if isinstance(t, bool) or not isinstance(t, int | float) or not math.isfinite(t):
        return None
    if "stamp" in event and not _stamp_fields_fit(event):
        return None
    if event["kind"] in ("image", "cloud"):
        name = event.get("file")
        if not isinstance(name, str) or not name or Path(name).is_absolute() or \
                ".." in Path(name).parts:
            return None  # a frame file lies inside the recording's folder
    return event


def _stamp_fields_fit(event: dict[str, Any]) -> bool:
    stamp, seq = event.get("stamp"), event.get("seq")
    return isinstance(stamp, int | float) and not isinstance(stamp, bool) and \
        math.isfinite(stamp) and isinstance(seq, int) and not isinstance(seq, bool)


def event_stamp(event: dict[str, Any], index: int) -> Stamp:
    """The message's stamp as recorded; a recording without stamps has the time the tree
    read it and its place in the log."""
    if "stamp" in event:
        return Stamp(float(event["stamp"]), int(event["seq"]))
    return Stamp(float(event["t"]), index)


class ReplayClock(Clock):
    def __init__(self, robot: ReplayTurtlebot, start: float) -> None:
        self._robot = robot
        self.t = start

    def now(self) -> float:
        return self.t

    def sleep(self, seconds: float) -> None:
        self.t += max(0.0, seconds)
        self._robot.deliver_events(self.t)


class ReplayTurtlebot(Turtlebot):
    def __init__(self, recording: Recording) -> None:
        self.recording = recording
        self.clock = ReplayClock(self, recording.start)
        self._odometry = recording.stream("odometry", lambda e: np.array(e["value"], float))
        self._images = recording.stream("image", lambda e: e["file"])
        self._clouds = recording.stream("cloud", lambda e: e["file"])
        self._pending = [e for e in recording.events if e["kind"] in ("bumper", "button")]
        self._bumper_cbs: list[Callable[[BumperEvent], None]] = []
        self._button_cbs: list[Callable[[ButtonEvent], None]] = []
        self._loaded: dict[str, tuple[str | None, Any, Stamp | None]] = {
            "image": (None, None, None), "cloud": (None, None, None)}
        self.commands: list[tuple[float, float, float]] = []
        self.sounds: list[tuple[float, int]] = []
        K = recording.manifest.get("rgb_K")
        self._rgb_K = None if K is None else np.array(K, dtype=float)
        K = recording.manifest.get("depth_K")
        self._depth_K = None if K is None else np.array(K, dtype=float)

    def deliver_events(self, now: float) -> None:
        while self._pending and float(self._pending[0]["t"]) <= now + _EPS:
            event = self._pending.pop(0)
            if event["kind"] == "bumper":
                for cb in list(self._bumper_cbs):
                    cb(BumperEvent(int(event["bumper"]), int(event["state"])))
            else:
                for cb in list(self._button_cbs):
                    cb(ButtonEvent(int(event["button"]), int(event["state"])))

    def _frame(self, kind: str, stream: Stream, load: Callable[[str], Any]) -> Any:
        """The same array object for as long as the same frame is current, as a live
        robot hands it out: Perceive processes each frame once."""
        now = self.clock.now()
        name = stream.at(now)
        loaded_name = self._loaded[kind][0]
        if name is not None and name != loaded_name:
            fresh = load(name)
            if fresh is not None:
                self._loaded[kind] = (name, fresh, stream.stamp_at(now))
        return self._loaded[kind][1]

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        self.commands.append((self.clock.now(), float(linear), float(angular)))

    def get_odometry(self) -> np.ndarray | None:
        odometry = self._odometry.at(self.clock.now())
        return None if odometry is None else odometry.copy()

    def get_odometry_stamp(self) -> Stamp | None:
        return self._odometry.stamp_at(self.clock.now())

    def get_rgb_stamp(self) -> Stamp | None:
        return self._loaded["image"][2]

    def get_point_cloud_stamp(self) -> Stamp | None:
        return self._loaded["cloud"][2]

    def reset_odometry(self) -> None:
        """The recorded odometry already holds the reset's effect."""

    def get_rgb_image(self) -> np.ndarray | None:
        return self._frame("image", self._images, self.recording.load_image)

    def get_point_cloud(self) -> np.ndarray | None:
        return self._frame("cloud", self._clouds, self.recording.load_cloud)

    def get_depth_image(self) -> np.ndarray | None:
        return None  # not recorded: the trees use the registered cloud

    def get_rgb_K(self) -> np.ndarray | None:
        return self._rgb_K

    def get_depth_K(self) -> np.ndarray | None:
        return self._depth_K

    def register_bumper_event_cb(self, cb: Callable[[BumperEvent], None]) -> None:
        self._bumper_cbs.append(cb)

    def register_button_event_cb(self, cb: Callable[[ButtonEvent], None]) -> None:
        self._button_cbs.append(cb)

    def play_sound(self, sound_id: int = 0) -> None:
        self.sounds.append((self.clock.now(), int(sound_id)))

    def is_shutting_down(self) -> bool:
        return self.clock.now() > self.recording.end + _EPS
