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
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from franklin_bt.robot.interface import BumperEvent, ButtonEvent, Clock, Turtlebot
from franklin_bt.robot.recording import FORMAT, VERSION, decode_cloud

from franklin_bt.errors import InputError

_EPS = 1e-6  # s: a reading stamped at a tick's time belongs to that tick


@dataclass
class Stream:
    """Time-ordered readings of one kind."""

    times: list[float]
    values: list[Any]

    def at(self, t: float) -> Any:
        i = bisect.bisect_right(self.times, t + _EPS)
        return self.values[i - 1] if i else None


class Recording:
    """A recording folder, read and checked."""

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        manifest_path = self.folder / "manifest.json"
        if not manifest_path.is_file():
            raise InputError(str(folder), "manifest.json", "not a recording folder (no "
                             "manifest.json); record one with franklin run ... --record DIR")
        try:
            self.manifest = json.loads(manifest_path.read_text())
        except json.JSONDecodeError as exc:
            raise InputError(str(manifest_path), "", f"not valid JSON ({exc.msg})",
                             exc.lineno) from None
        if self.manifest.get("format") != FORMAT or self.manifest.get("version") != VERSION:
            raise InputError(str(manifest_path), "format", f"expected {FORMAT} version "
                             f"{VERSION}, got {self.manifest.get('format')!r} version "
                             f"{self.manifest.get('version')!r}")
        self.events: list[dict[str, Any]] = []
        events_path = self.folder / "events.jsonl"
        with events_path.open(encoding="utf-8") as lines:
            for number, line in enumerate(lines, start=1):
                try:
                    event = json.loads(line)
                    float(event["t"]), str(event["kind"])
                except (json.JSONDecodeError, KeyError, TypeError, ValueError):
                    raise InputError(str(events_path), "", "expected a JSON object with "
                                     "t and kind", number) from None
                self.events.append(event)
        self.unit = float(self.manifest["cloud_unit"])

    @property
    def start(self) -> float:
        return float(self.manifest.get("start_time", self.events[0]["t"] if self.events
                                       else 0.0))

    @property
    def end(self) -> float:
        return float(self.events[-1]["t"]) if self.events else self.start

    def stream(self, kind: str, value: Callable[[dict[str, Any]], Any]) -> Stream:
        chosen = [e for e in self.events if e["kind"] == kind]
        return Stream([float(e["t"]) for e in chosen], [value(e) for e in chosen])

    def load_image(self, name: str) -> np.ndarray | None:
        path = self.folder / name
        if not path.is_file():  # dropped by a writer that fell behind: a stale frame
            return None
        with np.load(path, allow_pickle=False) as data:
            return data["bgr"]

    def load_cloud(self, name: str) -> np.ndarray | None:
        path = self.folder / name
        if not path.is_file():
            return None
        with np.load(path, allow_pickle=False) as data:
            return decode_cloud(data["xyz"], float(data["unit"]))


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
        self._loaded: dict[str, tuple[str | None, Any]] = {"image": (None, None),
                                                           "cloud": (None, None)}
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
        name = stream.at(self.clock.now())
        loaded_name = self._loaded[kind][0]
        if name is not None and name != loaded_name:
            fresh = load(name)
            if fresh is not None:
                self._loaded[kind] = (name, fresh)
        return self._loaded[kind][1]

    def cmd_velocity(self, linear: float = 0.0, angular: float = 0.0) -> None:
        self.commands.append((self.clock.now(), float(linear), float(angular)))

    def get_odometry(self) -> np.ndarray | None:
        odometry = self._odometry.at(self.clock.now())
        return None if odometry is None else odometry.copy()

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
