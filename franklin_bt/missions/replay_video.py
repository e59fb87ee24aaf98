"""`franklin replay`: a recording re-run through the tree offline, drawn tick by tick.

Each picture: the camera view with what perception found in it, beside the robot's map
(obstacles, garage estimate, goal, path, the trail so far), over a strip with the time,
the command and the tree's active branch. Written as a video (.mp4, .avi) by OpenCV or
an animated image (.gif) by Pillow.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import IO

import cv2
import numpy as np

from franklin_bt.bt.runner import MissionRunner, RunOutcome
from franklin_bt.bt.tree_file import load_tree
from franklin_bt.bt.tree_paths import resolve_tree
from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.robot.replay import Recording, ReplayTurtlebot
from franklin_bt.viz.detection_drawing import camera_view
from franklin_bt.viz.live_view import check_target, open_live_view
from franklin_bt.viz.map_drawing import draw_map

VIDEO_CODECS = {".mp4": "mp4v", ".avi": "MJPG"}
FORMATS = (*VIDEO_CODECS, ".gif")
PANEL = (640, 480)  # width, height of the camera and the map panels
STRIP = 80  # px of text under them


RECORDING_ENDED = "the recording ended"  # the replay's end when the tree had not decided


@dataclass
class ReplayResult:
    outcome: RunOutcome
    pictures: int
    recorded_outcome: str  # how the recorded run ended, as its recorder wrote it
    robot: ReplayTurtlebot


def recorded_end(manifest: dict) -> str:
    """The recorded run's end: its outcome and reason ("failure (interrupted)"), or that a
    bag from `rosbag record` does not say."""
    outcome, reason = manifest.get("outcome"), manifest.get("reason")
    if outcome is None:
        return "not recorded (no franklin run topic)"
    return f"{outcome} ({reason})" if reason and reason != outcome else str(outcome)


class PictureSink:
    """Pictures of one size into a video or an animated image."""

    def __init__(self, path: Path, fps: float, size: tuple[int, int]) -> None:
        self.path, self.fps, self.size = path, fps, size
        self.count = 0
        self._gif: list = []
        self._video = None
        if path.suffix in VIDEO_CODECS:
            fourcc = cv2.VideoWriter_fourcc(*VIDEO_CODECS[path.suffix])
            self._video = cv2.VideoWriter(str(path), fourcc, fps, size)
            if not self._video.isOpened():
                raise InputError(str(path), "-o", "OpenCV cannot write this video here; "
                                 "try .gif or .avi")

    def add(self, picture: np.ndarray) -> None:
        self.count += 1
        if self._video is not None:
            self._video.write(picture)
            return
        from PIL import Image  # Pillow comes with matplotlib

        half = cv2.resize(picture, (self.size[0] // 2, self.size[1] // 2),
                          interpolation=cv2.INTER_AREA)  # a GIF keeps every frame in memory
        image = Image.fromarray(cv2.cvtColor(half, cv2.COLOR_BGR2RGB))
        self._gif.append(image.quantize(colors=128))

    def close(self) -> None:
        if self._video is not None:
            self._video.release()
        elif self._gif:
            self._gif[0].save(self.path, save_all=True, append_images=self._gif[1:],
                              duration=round(1000 / self.fps), loop=0)


def replay(folder: Path, out_file: Path, config: Config, *, tree: str | None = None,
           every: int = 1, stream: IO[str] | None = None,
           log_path: Path | None = None, view: str | None = None) -> ReplayResult:
    """Check everything first (recording, tree, output), then run and draw."""
    if out_file.suffix not in FORMATS:
        raise InputError(str(out_file), "-o", f"expected a file ending in {', '.join(FORMATS)}")
    if every < 1:
        raise InputError("franklin replay", "--every", "expected 1 or more ticks")
    check_target(view, int(config.view.viewer_port))
    recording = open_recording(folder, config)
    if tree is None and "tree" not in recording.manifest:
        raise InputError(str(folder), "--tree", "the recording names no tree (a bag from "
                         "`rosbag record`): give the tree to decide with")
    tree_path = resolve_tree(tree or recording.manifest["tree"])
    loaded = load_tree(tree_path, config)
    robot = ReplayTurtlebot(recording)
    size = (2 * PANEL[0], PANEL[1] + STRIP)
    sink = PictureSink(out_file, config.recording.video_fps / every, size)
    trail: list[tuple[float, float]] = []

    def draw(tick: int, now: float, active: str, board: dict) -> None:
        pose = board.get("pose")
        if pose is not None:
            trail.append((pose.x, pose.y))
        # From the first camera frame on: a replay opens on what the robot saw.
        if (tick - 1) % every == 0 and robot.get_rgb_image() is not None:
            sink.add(tick_picture(robot, board, trail, tick, now - recording.start, active))

    # Not a tick past the recording's last: there is nothing to see there.
    duration = recording.end - recording.start
    runner = MissionRunner(loaded, robot, config, time_limit=duration, out=stream,
                           log_paths=(log_path,) if log_path else (), after_tick=draw,
                           limit_reason=RECORDING_ENDED,
                           live=open_live_view(view, robot, config, f"replay {folder.name}",
                                               out=stream))
    try:
        outcome = runner.run()
    finally:
        sink.close()
    return ReplayResult(outcome, sink.count, recorded_end(recording.manifest), robot)


def open_recording(path: Path, config: Config):
    """A ROS 1 bag (FILE.bag) or a recording folder, read and checked."""
    if path.suffix.lower() == ".bag":
        from franklin_bt.robot.bag_replay import BagRecording
        return BagRecording(path, config)
    return Recording(path)


def tick_picture(robot: ReplayTurtlebot, board: dict, trail: list[tuple[float, float]],
                 tick: int, t: float, active: str) -> np.ndarray:
    camera = robot.get_rgb_image()
    camera = np.zeros((PANEL[1], PANEL[0], 3), np.uint8) if camera is None else \
        camera_view(camera, board.get("detections"))
    world_map, pose = board.get("map"), board.get("pose")
    panel = np.full((PANEL[1], PANEL[0], 3), 255, np.uint8)
    if world_map is not None and pose is not None:
        garage, goal = board.get("garage"), board.get("goal")
        grid = world_map.grid(pose, garage.pose if garage else None,
                              extra_points=(goal,) if goal else ())
        panel = letterbox(draw_map(world_map, grid, pose, garage, goal, board.get("path"),
                                   trail), PANEL)
    strip = np.full((STRIP, 2 * PANEL[0], 3), 255, np.uint8)
    linear, angular = board.get("cmd_sent") or (0.0, 0.0)
    lines = [f"t {t:6.1f} s   tick {tick}   cmd {linear:+.2f} m/s {angular:+.2f} rad/s",
             " / ".join(active.split("/")[-4:])]
    for row, text in enumerate(lines):
        cv2.putText(strip, text, (10, 28 + 30 * row), cv2.FONT_HERSHEY_SIMPLEX, 0.6,
                    (30, 30, 30), 1, cv2.LINE_AA)
    return np.vstack([np.hstack([cv2.resize(camera, PANEL), panel]), strip])


def letterbox(image: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Scaled to fit `size` (width, height), keeping its proportions, on white."""
    w, h = size
    scale = min(w / image.shape[1], h / image.shape[0])
    fitted = cv2.resize(image, (max(1, int(image.shape[1] * scale)),
                                max(1, int(image.shape[0] * scale))),
                        interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_NEAREST)
    out = np.full((h, w, 3), 255, np.uint8)
    y0, x0 = (h - fitted.shape[0]) // 2, (w - fitted.shape[1]) // 2
    out[y0:y0 + fitted.shape[0], x0:x0 + fitted.shape[1]] = fitted
    return out
