"""How fast whole missions run, and where their time goes (`franklin perf mission`).

Each variant-3 mission runs twice on one core: once plain, for its simulated/wall ratio
(per core: one mission at a time), once under cProfile, for the share of each component
in the wall time. The profile's overhead slows the second run, so it gives shares only,
never a speed. A component is the cumulative time of the functions that do its work:

| component | functions |
|---|---|
| render | `Renderer.render`, `_Shot.colour`, `_Shot.depth_and_cloud` (each when first read) |
| physics and sensors | `SimulatedTurtlebot.advance` (motion, contacts, odometry, streams) |
| perception | `Perception.detect` |
| map | `WorldMap.add_view` (less the viewed area's part), `WorldMap.grid` |
| planning | `planning.plan` |
| viewed area | `ViewedArea.add_view`, `add_look`, `first_unviewed` |
| emergency stop | `EmergencyStop.update` |
| cloud carry | `cloud_alignment.carried_to` (the cloud moved to the colour frame's capture) |
| garage estimate | `GarageEstimator.add_view` (gate, walls, alignment) |
| odometry filter | `OdometryFilter.update` (the EKF) |
| unseen-motion check | `UnseenMotion.check` |
| the tree itself | the rest of `BehaviourTree.tick` (py_trees, blackboard, leaves' own work) |
| recording | `RecordingWriter.event`, `frame`, `close` (with `--record`) |
| the runner | the rest: the loop, the tick log, sending commands, scoring |

The time from a process's start to its first tick is the command line's to measure
(`franklin_bt/cli/first_tick.py`: a fresh interpreter, imports and tree loading included).
"""

from __future__ import annotations

import cProfile
import pstats
import statistics
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from franklin_bt.core.config import Config

COMPONENTS = {
    "render": [("/rendering.py", "render"), ("/rendering.py", "colour"),
               ("/rendering.py", "depth_and_cloud")],
    "perception": [("/perception.py", "detect")],
    "map": [("/mapping.py", "add_view"), ("/mapping.py", "grid")],
    "planning": [("/planning.py", "plan")],
    "viewed area": [("/viewed_area.py", "add_view"), ("/viewed_area.py", "add_look"),
                    ("/viewed_area.py", "first_unviewed")],
    "emergency stop": [("/emergency_stop.py", "update")],
    "cloud carry": [("/cloud_alignment.py", "carried_to")],
    "garage estimate": [("/garage_estimation.py", "add_view")],
    "odometry filter": [("/estimation.py", "update")],
    "unseen-motion check": [("/unseen_motion.py", "check")],
    "recording": [("/recording.py", "event"), ("/recording.py", "frame"),
                  ("/recording.py", "close")],
    "physics and sensors": [("/simulated.py", "advance")],
}
_TREE = [("/trees.py", "tick")]


@dataclass
class MissionSpeed:
    sim_per_wall: list[float] = field(default_factory=list)  # per mission, one core
    outcomes: dict[str, int] = field(default_factory=dict)
    shares: dict[str, float] = field(default_factory=dict)  # of the profiled wall time
    start_to_first_tick_s: float | None = None  # filled by the command line
    cold: bool = False  # run with an empty numba cache (perf mission --cold)

    def to_json(self) -> dict:
        return {"cold": self.cold, "missions": len(self.sim_per_wall),
                "median_sim_per_wall": round(statistics.median(self.sim_per_wall), 2),
                "sim_per_wall": [round(r, 2) for r in self.sim_per_wall],
                "outcomes": self.outcomes,
                "time_shares": {k: round(v, 4) for k, v in self.shares.items()},
                "start_to_first_tick_s": None if self.start_to_first_tick_s is None
                else round(self.start_to_first_tick_s, 3)}


def measure(config: Config, tree: str, count: int, seed: int, record: bool) -> MissionSpeed:
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.missions.mission import run_simulated
    from franklin_bt.robot.sim.generator import WorldGenerator

    figures = MissionSpeed()
    generator = WorldGenerator(3, seed, config)
    tree_path = resolve_tree(tree)
    totals: dict[str, float] = {}
    profiled_wall = 0.0
    with tempfile.TemporaryDirectory() as scratch:
        for i in range(count):
            world = generator.generate(i)
            folders = [Path(scratch) / f"{tag}-{i}" if record else None
                       for tag in ("plain", "profiled")]
            t0 = time.perf_counter()
            result = run_simulated(tree_path, world.name, config, world=world,
                                   record_dir=folders[0], stream=None)
            wall = time.perf_counter() - t0
            figures.sim_per_wall.append(result.data["sim_time_s"] / wall)
            outcome = result.data["outcome"]
            figures.outcomes[outcome] = figures.outcomes.get(outcome, 0) + 1
            profile = cProfile.Profile()
            t0 = time.perf_counter()
            profile.enable()
            run_simulated(tree_path, world.name, config, world=world, record_dir=folders[1],
                          stream=None)
            profile.disable()
            mission_wall = time.perf_counter() - t0
            profiled_wall += mission_wall
            for name, seconds in _components(pstats.Stats(profile), mission_wall).items():
                totals[name] = totals.get(name, 0.0) + seconds
    figures.shares = {name: seconds / profiled_wall for name, seconds in totals.items()}
    return figures


def _cumulative(stats: pstats.Stats, functions: list[tuple[str, str]]) -> float:
    """The cumulative seconds of the functions named (file name, function name)."""
    total = 0.0
    for (file, _, name), (_, _, _, cumulative, _) in stats.stats.items():  # type: ignore
        if any(file.endswith(suffix) and name == wanted for suffix, wanted in functions):
            total += cumulative
    return total


def _components(stats: pstats.Stats, wall: float) -> dict[str, float]:
    """Seconds per component in one profiled mission of `wall` seconds (the module's
    table). Frames are rendered when the tree first reads them, so inside its tick."""
    out = {name: _cumulative(stats, functions) for name, functions in COMPONENTS.items()}
    out["map"] -= _cumulative(stats, [("/viewed_area.py", "add_view")])  # called inside it
    tree = _cumulative(stats, _TREE)
    inside = sum(out[k] for k in ("render", "perception", "map", "planning", "viewed area",
                                  "emergency stop", "cloud carry", "garage estimate",
                                  "odometry filter", "unseen-motion check", "recording"))
    out["the tree itself"] = max(0.0, tree - inside)
    out["the runner"] = max(0.0, wall - tree - out["physics and sensors"])
    return out
