"""Whole-mission speed of two versions of franklin, alternated on one machine.

A machine whose speed drifts by half from one day to the next cannot compare a figure
measured today with one from last week. This runs the same variant-3 missions in two
long-lived processes, one per version (each interpreter imports its own franklin_bt),
one process at a time, swapping which goes first each mission, so that both see the
same machine. It prints each version's simulated/wall ratio and the per-mission ratio
of their wall times, and says whether every mission ended in the same place.

    python tools/compare_speed.py OLD_PYTHON NEW_PYTHON [--missions 12] [--seed 3]

OLD_PYTHON and NEW_PYTHON are the interpreters of two environments, each with one
version of franklin installed (a `git worktree` of the old commit, `pip install -e .`).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path


def worker(seed: int) -> None:
    """Run the missions named on stdin, one a line; print each one's figures as JSON."""
    import time

    import cv2

    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.core.config import load_config
    from franklin_bt.missions.mission import run_simulated
    from franklin_bt.robot.sim.generator import WorldGenerator

    cv2.setNumThreads(1)  # one thread, as `franklin perf mission` (the BLAS's: `compare`)
    config = load_config(None)
    generator = WorldGenerator(3, seed, config)
    tree = resolve_tree("park_with_obstacles")
    warm_up = generator.generate(10_000)  # compiles or loads the kernels, fills caches
    run_simulated(tree, warm_up.name, config, world=warm_up, stream=None)
    print("ready", flush=True)
    for line in sys.stdin:
        world = generator.generate(int(line))
        t0 = time.perf_counter()
        result = run_simulated(tree, world.name, config, world=world, stream=None)
        wall = time.perf_counter() - t0
        print(json.dumps({"sim_time_s": result.data["sim_time_s"], "wall_s": wall,
                          "outcome": result.data["outcome"],
                          "final_pose": result.data["final_pose"]}), flush=True)


def compare(old: str, new: str, missions: int, seed: int) -> int:
    script = str(Path(__file__).resolve())
    # The BLAS kept to one thread before numpy loads it, whatever either version does.
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    procs = {name: subprocess.Popen([python, script, "--worker", "--seed", str(seed)],
                                    stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                    env=env)
             for name, python in (("old", old), ("new", new))}
    for name, proc in procs.items():
        if proc.stdout.readline().strip() != "ready":
            sys.exit(f"compare_speed: the {name} version's worker did not start")
    runs: dict[str, list[dict]] = {"old": [], "new": []}
    for i in range(missions):
        for name in ("old", "new") if i % 2 == 0 else ("new", "old"):
            procs[name].stdin.write(f"{i}\n")
            procs[name].stdin.flush()
            runs[name].append(json.loads(procs[name].stdout.readline()))
    for proc in procs.values():
        proc.stdin.close()
        proc.wait()
    for name, rows in runs.items():
        ratios = [r["sim_time_s"] / r["wall_s"] for r in rows]
        print(f"{name}: simulated/wall median {statistics.median(ratios):.2f}x, "
              f"{sum(r['wall_s'] for r in rows):.1f} s for {missions} missions")
    faster = [o["wall_s"] / n["wall_s"] for o, n in zip(runs["old"], runs["new"], strict=True)]
    print(f"old wall / new wall per mission: median {statistics.median(faster):.3f} "
          f"(from {min(faster):.3f} to {max(faster):.3f})")
    moved = [i for i, (o, n) in enumerate(zip(runs["old"], runs["new"], strict=True))
             if {k: v for k, v in o.items() if k != "wall_s"} !=
             {k: v for k, v in n.items() if k != "wall_s"}]
    print("every mission ended the same" if not moved else
          f"missions that ended elsewhere: {moved}")
    return 1 if moved else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", nargs="?", help="the old version's Python interpreter")
    parser.add_argument("new", nargs="?", help="the new version's Python interpreter")
    parser.add_argument("--missions", type=int, default=12)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.seed)
    elif not (args.old and args.new):
        parser.error("expected the old and the new version's Python interpreters")
    else:
        sys.exit(compare(args.old, args.new, args.missions, args.seed))


if __name__ == "__main__":
    main()
