"""What the live view costs a mission (`franklin perf view`): the same variant-3 missions
with and without `--view` (to a scratch .rrd file), one after the other in one process,
timed per tick by wall clock and by the main thread's CPU (the tick's own thread: the
view's logging thread and Rerun's senders are not in it)."""

from __future__ import annotations

import statistics
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from franklin_bt.core.config import Config


@dataclass
class ViewCost:
    wall_ratio: list[float] = field(default_factory=list)  # with view / without, per tick
    cpu_ratio: list[float] = field(default_factory=list)
    plain_tick_ms: list[float] = field(default_factory=list)
    viewed_tick_ms: list[float] = field(default_factory=list)
    same_runs: int = 0  # missions that ended identically with and without the view

    def to_json(self) -> dict:
        def summary(values: list[float]) -> dict:
            return {"median": round(statistics.median(values), 3),
                    "max": round(max(values), 3)}

        return {"missions": len(self.wall_ratio), "same_runs": self.same_runs,
                "wall_ratio": summary(self.wall_ratio), "cpu_ratio": summary(self.cpu_ratio),
                "plain_tick_ms": summary(self.plain_tick_ms),
                "viewed_tick_ms": summary(self.viewed_tick_ms)}


def measure(config: Config, tree: str, count: int, seed: int) -> ViewCost:
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.missions.mission import run_simulated
    from franklin_bt.robot.sim.generator import WorldGenerator

    figures = ViewCost()
    generator = WorldGenerator(3, seed, config)
    tree_path = resolve_tree(tree)
    with tempfile.TemporaryDirectory() as scratch:
        for i in range(count):
            world = generator.generate(i)
            timed = {}
            # Alternate which goes first, so a machine that slows down over time does not
            # favour one.
            order = ("plain", "view") if i % 2 == 0 else ("view", "plain")
            for form in order:
                target = str(Path(scratch) / f"{i}.rrd") if form == "view" else None
                wall, cpu = time.perf_counter(), time.thread_time()
                result = run_simulated(tree_path, world.name, config, world=world,
                                       stream=None, view=target)
                ticks = max(1, result.data["ticks"])
                timed[form] = ((time.perf_counter() - wall) / ticks,
                               (time.thread_time() - cpu) / ticks, result.data["final_pose"])
            figures.wall_ratio.append(timed["view"][0] / timed["plain"][0])
            figures.cpu_ratio.append(timed["view"][1] / timed["plain"][1])
            figures.plain_tick_ms.append(1000 * timed["plain"][0])
            figures.viewed_tick_ms.append(1000 * timed["view"][0])
            figures.same_runs += timed["view"][2] == timed["plain"][2]
    return figures
