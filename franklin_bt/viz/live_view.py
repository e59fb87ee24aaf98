"""A run shown live in Rerun (`franklin run --view`, `franklin replay --view`): what the
robot sees, believes and does, on the mission's clock (the `view` extra, `rerun-sdk`).

The tick only takes a snapshot, at most `view.rate` times a second of the mission's
clock: references to the newest frame and cloud (read-only arrays), the pose and the
command, the tree's statuses, and the map's landmarks, layer cells and forbidden cells
copied when the map has changed. A thread of its own turns snapshots into Rerun's
archetypes and logs them; it keeps only the newest snapshot waiting, so a slow viewer
costs views, never ticks. Rerun's SDK sends on threads of its own too.

The entity paths, and what each shows: docs/live-view.md.
"""

from __future__ import annotations

import math
import os
import queue
import socket
import sys
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import cv2
import numpy as np
import py_trees
from py_trees.common import Status

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.interface import Turtlebot
from franklin_bt.viz.run_figures import COLOURS

_MARKS = {Status.SUCCESS: "ok", Status.FAILURE: "FAILED", Status.RUNNING: "running",
          Status.INVALID: ""}
# The report pictures' colours (viz.run_figures), one meaning each, as RGB bytes.
_RGB = {name: tuple(int(hex_code[k:k + 2], 16) for k in (1, 3, 5))
        for name, hex_code in COLOURS.items()}


def require_rerun():
    try:
        import rerun
    except ImportError:
        raise InputError("--view", "", "needs rerun-sdk: pip install 'franklin_bt[view]'") \
            from None
    return rerun


@dataclass
class _Snapshot:
    time: float
    image: np.ndarray | None
    cloud: np.ndarray | None
    pose: Pose2D | None
    truth: Pose2D | None
    detections: Any
    goal: tuple[float, float] | None
    path: np.ndarray | None
    command: tuple[float, float]
    tree: str
    map: dict[str, Any] | None = field(default=None)  # only when the map changed


def check_target(target: str | None, port: int) -> None:
    """`--view`'s value refused before anything runs: the SDK missing, a file that is not
    .rrd, or (no value: a viewer) no viewer listening and no display to start one on."""
    if target is None:
        return
    require_rerun()
    if target and Path(target).suffix != ".rrd":
        raise InputError(target, "--view", "expected a file ending in .rrd, or no value for "
                         "a viewer")
    if not target and not _listening(port) and sys.platform.startswith("linux") and \
            not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise InputError("--view", "", f"no Rerun viewer listens on 127.0.0.1:{port} and "
                         "there is no display to start one on: start `rerun` where you "
                         "watch, or give --view FILE.rrd")


def _listening(port: int) -> bool:
    with socket.socket() as probe:
        probe.settimeout(0.2)
        return probe.connect_ex(("127.0.0.1", port)) == 0


def open_live_view(target: str | None, robot: Turtlebot, config: Config, name: str,
                   truth: Callable[[], Pose2D] | None = None,
                   out: IO[str] | None = None) -> LiveView | None:
    """The live view `--view` asked for, or None; where it goes is said on `out`."""
    if target is None:
        return None
    check_target(target, int(config.view.viewer_port))
    return LiveView(target, robot, config, name=name, truth=truth,
                    say=lambda text: print(text, file=out) if out is not None else None)


class LiveView:
    """Snapshots from the tick, logged to Rerun on a thread of its own."""

    def __init__(self, target: str, robot: Turtlebot, config: Config, *, name: str,
                 truth: Callable[[], Pose2D] | None = None,
                 say: Callable[[str], None] = print) -> None:
        rr = require_rerun()
        self.rr, self.say = rr, say
        self.p = config.view
        self.robot, self.truth = robot, truth
        self.camera = CameraModel.from_config(config)
        self.robot_radius = float(config.robot.radius)
        self.stream = rr.RecordingStream(f"franklin {name}")
        say(self._open(target))
        self.stream.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        circle = [[self.robot_radius * math.cos(a), self.robot_radius * math.sin(a), 0.0]
                  for a in np.linspace(0.0, 2 * math.pi, 33)]
        self.stream.log("world/robot/body", rr.LineStrips3D(
            [circle, [[0, 0, 0], [self.robot_radius, 0, 0]]], colors=[(90, 90, 90)]),
            static=True)
        self._next = -math.inf
        self._skipped: tuple | None = None  # the last tick, when it was not shown
        self._map_version: tuple | None = None
        self._believed: list[list[float]] = []
        self._true: list[list[float]] = []
        self._queue: queue.Queue = queue.Queue(maxsize=1)
        self.dropped = 0
        self._thread = threading.Thread(target=self._log_snapshots, name="franklin-view",
                                        daemon=True)
        self._thread.start()

    def _open(self, target: str) -> str:
        """A file, a running viewer, or a new one; says which."""
        if target:
            self.stream.save(target)
            return f"view: writing {target} (open it with `rerun {target}`)"
        port = int(self.p.viewer_port)
        if _listening(port):
            self.stream.connect_grpc(f"rerun+http://127.0.0.1:{port}/relay")
            return f"view: connected to the Rerun viewer on 127.0.0.1:{port}"
        self.stream.spawn(port=port)
        return f"view: started a Rerun viewer on 127.0.0.1:{port}"

    # -- the tick's side: a snapshot, seldom and cheap ---------------------------------

    def tick(self, now: float, root: py_trees.behaviour.Behaviour,
             board: dict[str, Any]) -> None:
        if now < self._next:
            self._skipped = (now, root, board)
            return
        self._skipped = None
        self._next = now + 1.0 / float(self.p.rate)
        snapshot = _Snapshot(
            now, self.robot.get_rgb_image(), self.robot.get_point_cloud(), board.get("pose"),
            self.truth() if self.truth else None, board.get("detections"), board.get("goal"),
            board.get("path"), board.get("cmd_sent") or (0.0, 0.0), tree_text(root),
            self._map_snapshot(board))
        try:
            self._queue.put_nowait(snapshot)
        except queue.Full:  # the viewer is behind: the older view goes, the map with it
            try:
                older = self._queue.get_nowait()
                self.dropped += 1
                if snapshot.map is None and older.map is not None:
                    snapshot.map = older.map
            except queue.Empty:
                pass
            self._queue.put_nowait(snapshot)

    def _map_snapshot(self, board: dict[str, Any]) -> dict[str, Any] | None:
        world_map, pose, garage = board.get("map"), board.get("pose"), board.get("garage")
        if world_map is None or pose is None:
            return None
        garage_pose = garage.pose if garage is not None else None
        version = (world_map.version, world_map.layer.version, garage_pose)
        if version == self._map_version:
            return None
        self._map_version = version
        grid = world_map.grid(pose, garage_pose)
        return {"landmarks": [(lm.colour, lm.x, lm.y) for lm in world_map.obstacles],
                "radius": world_map.obstacle_radius,
                "layer": np.array(world_map.layer_points(garage_pose)),
                "forbidden": grid.points(np.argwhere(~grid.free)),
                "resolution": grid.resolution,
                "garage": None if garage_pose is None else
                [rect.corners() for rect in world_map.garage_shape.parts(garage_pose).values()]}

    # -- the thread's side: Rerun's archetypes ---------------------------------------------

    def _log_snapshots(self) -> None:
        while (snapshot := self._queue.get()) is not None:
            try:
                self._log(snapshot)
            except RuntimeError:  # the SDK lost its sink: views are lost, never the run
                self.dropped += 1

    def _log(self, s: _Snapshot) -> None:
        rr, log = self.rr, self.stream.log
        self.stream.set_time("mission_time", duration=s.time)
        if s.image is not None:
            rgb = cv2.cvtColor(s.image, cv2.COLOR_BGR2RGB)
            log("camera/image", rr.Image(rgb).compress(jpeg_quality=int(self.p.jpeg_quality)))
            log("camera/image/detections", detection_boxes(rr, s.detections))
        if s.pose is not None:
            log("world/robot", rr.Transform3D(
                translation=[s.pose.x, s.pose.y, 0.0],
                rotation=rr.RotationAxisAngle(axis=[0, 0, 1], radians=s.pose.yaw)))
            self._believed.append([s.pose.x, s.pose.y, 0.0])
            log("world/trajectory/believed", rr.LineStrips3D([self._believed],
                                                             colors=[_RGB["driven"]]))
        if s.truth is not None:
            self._true.append([s.truth.x, s.truth.y, 0.0])
            log("world/truth", rr.Points3D([self._true[-1]], radii=0.03, colors=[(0, 0, 0)]))
            log("world/trajectory/true", rr.LineStrips3D([self._true], colors=[(0, 0, 0)]))
        if s.cloud is not None:
            points, colours = cloud_points(s.cloud, self.camera, int(self.p.cloud_stride),
                                           tuple(self.p.height_colours))
            log("world/robot/cloud", rr.Points3D(points, colors=colours, radii=0.006))
        log("world/goal", rr.Points3D([] if s.goal is None else [[*s.goal, 0.0]],
                                      radii=0.04, colors=[_RGB["goal"]]))
        path = [] if s.path is None or len(s.path) < 2 else \
            [np.column_stack((s.path, np.zeros(len(s.path)))).tolist()]
        log("world/plan", rr.LineStrips3D(path, colors=[_RGB["planned"]]))
        log("cmd/linear", rr.Scalars(float(s.command[0])))
        log("cmd/angular", rr.Scalars(float(s.command[1])))
        log("tree", rr.TextDocument(s.tree, media_type=rr.MediaType.MARKDOWN))
        if s.map is not None:
            self._log_map(s.map)

    def _log_map(self, m: dict[str, Any]) -> None:
        rr, log = self.rr, self.stream.log
        marks = m["landmarks"]
        log("world/map/landmarks", rr.Points3D(
            [[x, y, 0.0] for _, x, y in marks], radii=m["radius"],
            colors=[_RGB.get(colour, (0, 0, 0)) for colour, _, _ in marks],
            labels=[colour for colour, _, _ in marks]))
        log("world/map/layer", rr.Points3D(_on_floor(m["layer"]), radii=0.02,
                                           colors=[_RGB["layer"]]))
        log("world/map/forbidden", rr.Points3D(_on_floor(m["forbidden"]),
                                               radii=m["resolution"] / 2,
                                               colors=[(200, 200, 200)]))
        walls = [] if m["garage"] is None else \
            [np.vstack((c, c[:1])).tolist() for c in m["garage"]]
        log("world/map/garage", rr.LineStrips3D(
            [[[x, y, 0.0] for x, y in w] for w in walls], colors=[_RGB["yellow"]]))

    def close(self) -> None:
        """Shows the run's last tick, then waits for the thread and the SDK to send it."""
        if self._skipped is not None:
            self._next = -math.inf
            self.tick(*self._skipped)
        self._queue.put(None)
        self._thread.join()
        try:
            self.stream.flush()
            self.stream.disconnect()
        except RuntimeError as exc:  # the viewer went away: the run's outputs stand
            self.say(f"view: the viewer went away ({str(exc).splitlines()[0]})")


def _on_floor(xy: np.ndarray) -> np.ndarray:
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    return np.column_stack((xy, np.zeros(len(xy))))


def tree_text(root: py_trees.behaviour.Behaviour) -> str:
    """The tree as an indented list, each node's status after it and the active branch
    (root to the running leaf) in bold."""
    from franklin_bt.bt.mission_view import active_branch
    from franklin_bt.bt.tree_render import tree_rows

    branch = {id(node) for node in active_branch(root)}
    lines = []
    for depth, label, node in tree_rows(root, files=False):
        mark = _MARKS.get(node.status, "")
        text = f"{label} [{mark}]" if mark else label
        lines.append(f"{'    ' * depth}- {'**' + text + '**' if id(node) in branch else text}")
    return "\n".join(lines)


def detection_boxes(rr, detections: Any):
    """A box round each detection, labelled with its colour and floor position."""
    if detections is None:
        return rr.Boxes2D(array=np.empty((0, 4)), array_format=rr.Box2DFormat.XYXY)
    boxes, labels, colours = [], [], []
    for kind, found in (("pillar", detections.pillars), ("obstacle", detections.obstacles)):
        for p in found:
            boxes.append(p.blob.box)
            name = kind if kind == "pillar" else p.colour or kind
            labels.append(f"{name} ({p.x:.2f}, {p.y:.2f})" if p.placed else name)
            colours.append(_RGB.get(p.colour, _RGB["violet"] if kind == "pillar" else (0, 0, 0)))
    return rr.Boxes2D(array=np.array(boxes, dtype=np.float64).reshape(-1, 4),
                      array_format=rr.Box2DFormat.XYXY, labels=labels, colors=colours)


def cloud_points(cloud: np.ndarray, camera: CameraModel, stride: int,
                 heights: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Every `stride`-th point of the organised cloud in the robot frame, coloured by its
    height over the floor (blue low, red high, between `heights` metres)."""
    sample = np.asarray(cloud[::stride, ::stride], dtype=np.float32).reshape(-1, 3)
    sample = sample[np.isfinite(sample).all(axis=1)]
    robot = camera.optical_to_robot(sample)
    low, high = heights
    level = np.clip((robot[:, 2] - low) / max(high - low, 1e-6) * 255, 0, 255).astype(np.uint8)
    colours = cv2.applyColorMap(level.reshape(-1, 1), cv2.COLORMAP_TURBO).reshape(-1, 3)
    return robot, colours[:, ::-1]
