"""What recording costs a mission: the size of its bag (and of the folder format) per
minute of mission, its wall time against the same mission unrecorded, in one process,
and what the bag's JPEG colour does to perception: the folder's exact frames detected
as they are and after JPEG at `bag.jpeg_quality` (`franklin perf recording`)."""

from __future__ import annotations

import math
import statistics
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from franklin_bt.bench.runs import percentile
from franklin_bt.core.config import Config


@dataclass
class RecordingCost:
    bag_mb_per_minute: list[float] = field(default_factory=list)
    folder_mb_per_minute: list[float] = field(default_factory=list)
    bag_wall_ratio: list[float] = field(default_factory=list)  # recorded / unrecorded
    folder_wall_ratio: list[float] = field(default_factory=list)
    outcomes: dict[str, int] = field(default_factory=dict)
    jpeg_frames: int = 0  # frames detected raw and after the bag's JPEG
    jpeg_frames_differing: int = 0  # other objects seen, or placed, or not
    jpeg_moved_m: list[float] = field(default_factory=list)  # each placed object's shift

    def to_json(self) -> dict:
        def summary(values: list[float]) -> dict:
            return {"median": round(statistics.median(values), 2),
                    "max": round(max(values), 2)}

        return {"missions": len(self.bag_wall_ratio), "outcomes": self.outcomes,
                "bag_mb_per_minute": summary(self.bag_mb_per_minute),
                "folder_mb_per_minute": summary(self.folder_mb_per_minute),
                "bag_wall_ratio": summary(self.bag_wall_ratio),
                "folder_wall_ratio": summary(self.folder_wall_ratio),
                "jpeg_frames": self.jpeg_frames,
                "jpeg_frames_differing": self.jpeg_frames_differing,
                "jpeg_moved_p95_mm": round(1000 * percentile(self.jpeg_moved_m, 0.95), 1)
                if self.jpeg_moved_m else None}


def _size_mb(path: Path) -> float:
    files = [path] if path.is_file() else [p for p in path.rglob("*") if p.is_file()]
    return sum(p.stat().st_size for p in files) / 1e6


def measure(config: Config, tree: str, count: int, seed: int) -> RecordingCost:
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.missions.mission import run_simulated
    from franklin_bt.robot.sim.generator import WorldGenerator

    figures = RecordingCost()
    generator = WorldGenerator(3, seed, config)
    tree_path = resolve_tree(tree)
    with tempfile.TemporaryDirectory() as scratch:
        for i in range(count):
            world = generator.generate(i)
            walls = {}
            for form, target in (("plain", None), ("bag", Path(scratch) / f"{i}.bag"),
                                 ("folder", Path(scratch) / f"{i}")):
                t0 = time.perf_counter()
                result = run_simulated(tree_path, world.name, config, world=world,
                                       record_dir=target, stream=None)
                walls[form] = time.perf_counter() - t0
                minutes = result.data["sim_time_s"] / 60.0
                if form == "bag":
                    figures.bag_mb_per_minute.append(_size_mb(target) / minutes)
                elif form == "folder":
                    figures.folder_mb_per_minute.append(_size_mb(target) / minutes)
                    jpeg_agreement(config, target, figures)
            outcome = result.data["outcome"]
            figures.outcomes[outcome] = figures.outcomes.get(outcome, 0) + 1
            figures.bag_wall_ratio.append(walls["bag"] / walls["plain"])
            figures.folder_wall_ratio.append(walls["folder"] / walls["plain"])
    return figures


def jpeg_agreement(config: Config, folder: Path, figures: RecordingCost,
                   every: int = 3) -> None:
    """Every `every`-th frame of a recording folder detected as recorded (exact) and after
    JPEG at `bag.jpeg_quality`, with the same cloud: how often what is seen or placed
    differs, and how far the objects placed in both move."""
    from franklin_bt.core.camera_model import CameraModel
    from franklin_bt.robot.replay import Recording
    from franklin_bt.skills.perception import Perception

    recording = Recording(folder)
    K = recording.manifest.get("rgb_K")
    perception = Perception(config, CameraModel.from_config(
        config, None if K is None else np.array(K)))
    images = [e for e in recording.events if e["kind"] == "image"]
    clouds = [e for e in recording.events if e["kind"] == "cloud"]
    quality = [cv2.IMWRITE_JPEG_QUALITY, int(config.bag.jpeg_quality)]
    for image_event, cloud_event in list(zip(images, clouds, strict=False))[::every]:
        image = recording.load_image(image_event["file"])
        cloud = recording.load_cloud(cloud_event["file"])
        if image is None or cloud is None:
            continue
        exact = perception.detect(image, cloud)
        jpeg = perception.detect(cv2.imdecode(cv2.imencode(".jpg", image, quality)[1],
                                              cv2.IMREAD_COLOR), cloud)
        figures.jpeg_frames += 1
        if _seen(exact) != _seen(jpeg):
            figures.jpeg_frames_differing += 1
            continue
        for a, b in zip(_placed(exact), _placed(jpeg), strict=True):
            figures.jpeg_moved_m.append(math.dist(a, b))


def _seen(d) -> tuple:
    """What a frame shows: the garage, the pillars, each obstacle's colour and whether it
    is placed, and whether garage points are."""
    return (d.garage_seen, [p.placed for p in d.pillars],
            sorted((o.colour, o.placed) for o in d.obstacles), len(d.garage_points) > 0)


def _placed(d) -> list[tuple[float, float]]:
    return sorted((o.x, o.y) for o in d.pillars + d.obstacles if o.placed)
