"""Perception among the lab's clutter: simulated frames with chairs, tables, people, tape
and boxes in view and no cylinder on the floor. Printed by `franklin perf clutter`.

Each frame comes from its own generated variant-2 arena (no cylinders) with distractors
drawn as `franklin worlds generate --clutter` draws them, seen from a free pose in the room
turned towards one of them. A frame counts only where the clutter fills at least
`bench.clutter_min_pixels` of it, so every frame tests something. Anything perception
reports as an obstacle there is wrong.
"""

from __future__ import annotations

import math
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.generator import WorldGenerator
from franklin_bt.robot.sim.rendering import MATERIALS
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.robot.sim.world import World
from franklin_bt.skills.perception import Detections, Perception

_ARENA = tuple(MATERIALS.index(m) for m in ("floor", "room_wall", "background", "yellow",
                                             "violet"))


@dataclass
class ClutterFigures:
    frames: int = 0
    with_obstacle_picture_only: int = 0  # frames where the picture alone reports one
    with_obstacle_with_cloud: int = 0  # frames where the colour and the cloud report one
    with_placed_obstacle: int = 0  # ... and place it whole on the floor (it enters the map)
    times_ms: list[float] = field(default_factory=list)  # with the cloud
    rejected: Counter = field(default_factory=Counter)  # rule -> blobs, with the cloud
    rejected_picture_only: Counter = field(default_factory=Counter)


def _view_of_clutter(world: World, sim: SimulatedTurtlebot, rng: np.random.Generator,
                     config: Config) -> Pose2D | None:
    """A free pose in the room, `bench.clutter_view_range` from one item, turned to it."""
    room, p = world.room, config.bench
    items = world.clutter
    for _ in range(100):
        item = items[int(rng.integers(len(items)))]
        d = float(rng.uniform(*p.clutter_view_range))
        bearing = float(rng.uniform(-math.pi, math.pi))
        x, y = item.pose.x + d * math.cos(bearing), item.pose.y + d * math.sin(bearing)
        if not room.contains_disc(x, y, config.robot.radius + 0.05):
            continue
        if sim.geometry.touches(x, y, 0.05):
            continue
        yaw = math.atan2(item.pose.y - y, item.pose.x - x) + float(rng.uniform(-0.3, 0.3))
        return Pose2D(x, y, yaw)
    return None


def clutter_figures(config: Config, frames: int, seed: int,
                    pictures: Path | None = None) -> ClutterFigures:
    """The figures over `frames` frames; with `pictures`, the first frames drawn there."""
    perception = Perception(config)
    generator = WorldGenerator(2, seed, config, clutter=tuple(config.bench.clutter_items))
    rng = np.random.default_rng([seed, 20])
    out = ClutterFigures()
    index = 0
    while out.frames < frames:
        world = generator.generate(index)
        index += 1
        sim = SimulatedTurtlebot(world, config)
        pose = _view_of_clutter(world, sim, rng, config)
        if pose is None:
            continue
        frame = sim.renderer.render(pose, index, 0.0)
        clutter_pixels = int(np.count_nonzero(~np.isin(frame.ground_truth_materials(), _ARENA)))
        if clutter_pixels < config.bench.clutter_min_pixels:
            continue
        out.frames += 1
        picture = perception.detect(frame.bgr)
        out.with_obstacle_picture_only += bool(picture.obstacles)
        out.rejected_picture_only.update(r.rule for r in picture.rejected)
        cloud = frame.cloud()
        start = time.perf_counter()
        full = perception.detect(frame.bgr, cloud)
        out.times_ms.append((time.perf_counter() - start) * 1000.0)
        out.with_obstacle_with_cloud += bool(full.obstacles)
        out.with_placed_obstacle += any(o.placed and o.whole for o in full.obstacles)
        out.rejected.update(r.rule for r in full.rejected)
        if pictures is not None and out.frames <= config.bench.clutter_pictures:
            pictures.mkdir(parents=True, exist_ok=True)
            cv2.imwrite(str(pictures / f"frame-{out.frames:03d}.png"), verdicts(frame.bgr, full))
    return out


def verdicts(bgr: np.ndarray, detections: Detections) -> np.ndarray:
    """The frame with every blob of a task colour boxed: rejected ones in white with their
    rule, accepted obstacles in black ("placed" where they enter the map, else "seen")."""
    out = bgr.copy()
    labelled = [(r.blob.box, (255, 255, 255), r.rule) for r in detections.rejected] + \
        [(o.blob.box, (0, 0, 0),
          f"{o.colour} obstacle, {'placed' if o.placed and o.whole else 'seen'}")
         for o in detections.obstacles]
    font, scale = cv2.FONT_HERSHEY_SIMPLEX, 0.42
    for k, ((u0, v0, u1, v1), colour, text) in enumerate(labelled):
        cv2.rectangle(out, (u0, v0), (u1 - 1, v1 - 1), colour, 2)
        (w, h), _ = cv2.getTextSize(text, font, scale, 1)
        # labels stack down from the top left, on a plate of the other shade
        x, y = 4, 16 + k * (h + 8)
        plate = tuple(255 - c for c in colour)
        cv2.rectangle(out, (x - 2, y - h - 3), (x + w + 2, y + 4), plate, -1)
        cv2.putText(out, text, (x, y), font, scale, colour, 1, cv2.LINE_AA)
        cv2.line(out, (x + w + 2, y - h // 2), (u0, v0), colour, 1, cv2.LINE_AA)
    return out
