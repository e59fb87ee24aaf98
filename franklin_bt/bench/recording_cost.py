"""What recording costs a mission: the size of its bag (and of the folder format) per
minute of mission, and its wall time against the same mission unrecorded, in one
process (`franklin perf recording`)."""

from __future__ import annotations

import statistics
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from franklin_bt.core.config import Config


@dataclass
class RecordingCost:
    bag_mb_per_minute: list[float] = field(default_factory=list)
    folder_mb_per_minute: list[float] = field(default_factory=list)
    bag_wall_ratio: list[float] = field(default_factory=list)  # recorded / unrecorded
    folder_wall_ratio: list[float] = field(default_factory=list)
    outcomes: dict[str, int] = field(default_factory=dict)

    def to_json(self) -> dict:
        def summary(values: list[float]) -> dict:
            return {"median": round(statistics.median(values), 2),
                    "max": round(max(values), 2)}

        return {"missions": len(self.bag_wall_ratio), "outcomes": self.outcomes,
                "bag_mb_per_minute": summary(self.bag_mb_per_minute),
                "folder_mb_per_minute": summary(self.folder_mb_per_minute),
                "bag_wall_ratio": summary(self.bag_wall_ratio),
                "folder_wall_ratio": summary(self.folder_wall_ratio)}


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
            outcome = result.data["outcome"]
            figures.outcomes[outcome] = figures.outcomes.get(outcome, 0) + 1
            figures.bag_wall_ratio.append(walls["bag"] / walls["plain"])
            figures.folder_wall_ratio.append(walls["folder"] / walls["plain"])
    return figures
