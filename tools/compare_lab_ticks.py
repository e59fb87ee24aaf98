"""The lab robot's tick time of two versions of franklin, alternated on one machine.

`franklin perf lab` runs missions through the lab adapter and the fake robolab; this runs
the same missions under two versions in turn, a fresh process each, the order swapped
each pair, and times every tick the same way for both, whatever each version's own
`perf lab` does: the program's own part of the tick, its wall time and its thread's CPU
time, less the fake robolab's and the simulator's own work inside it (building the
messages the adapter reads and rendering them: the drivers' work on the real robot, in
other processes). The CPU time leaves out what the machine's other tenants take, which on
a shared VM moves a wall-time 99th percentile by half between two runs of one version.

    python tools/compare_lab_ticks.py OLD_PYTHON NEW_PYTHON [--pairs 3] [--minutes 2]

OLD_PYTHON and NEW_PYTHON are the interpreters of two environments, each with one
version of franklin installed (a `git worktree` of the old commit, `pip install -e .`).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path


def worker(minutes: float, seed: int) -> None:
    """perf lab's missions in this interpreter's franklin; prints the figures as JSON."""
    from franklin_bt.bench import lab
    from franklin_bt.bench.runs import percentile  # perf lab's own, in every version
    from franklin_bt.core.config import load_config
    from franklin_bt.robot.sim import robolab_fake

    config = load_config()
    # Untimed first: every kernel compiled or loaded, as in a version that warms up itself.
    lab.lab_missions(config, "park_with_obstacles", 20.0, seed + 1000, lab.LabFigures())

    fakes = {"wall": 0.0, "cpu": 0.0}  # the fake's own work so far, in all
    own_work = robolab_fake.FakeRobolab.own_work

    @contextmanager
    def counted_own_work(self):
        wall, cpu = time.perf_counter(), time.thread_time()
        with own_work(self):
            yield
        fakes["wall"] += time.perf_counter() - wall
        fakes["cpu"] += time.thread_time() - cpu

    robolab_fake.FakeRobolab.own_work = counted_own_work
    ticks: dict[str, list[float]] = {"wall": [], "cpu": []}
    before, after = lab.MissionWatch.before, lab.MissionWatch.after

    def timed_before(self, now):
        before(self, now)
        self.compare_start = (time.perf_counter(), time.thread_time(), dict(fakes))

    def timed_after(self, tick, now, active, board):
        wall, cpu, fake = self.compare_start
        ticks["wall"].append(time.perf_counter() - wall - (fakes["wall"] - fake["wall"]))
        ticks["cpu"].append(time.thread_time() - cpu - (fakes["cpu"] - fake["cpu"]))
        after(self, tick, now, active, board)

    lab.MissionWatch.before, lab.MissionWatch.after = timed_before, timed_after
    figures = lab.LabFigures()
    lab.lab_missions(config, "park_with_obstacles", 60.0 * minutes, seed, figures)
    out = {"ticks": len(ticks["wall"]), "outcomes": dict(figures.outcomes),
           "watchdog_trips": figures.watchdog_trips}
    for kind, values in ticks.items():
        out[f"{kind}_median_ms"] = 1000 * statistics.median(values)
        out[f"{kind}_p99_ms"] = 1000 * percentile(values, 0.99)
        out[f"{kind}_max_ms"] = 1000 * max(values)
    print(json.dumps(out), flush=True)


def compare(old: str, new: str, pairs: int, minutes: float, seed: int) -> int:
    script = str(Path(__file__).resolve())
    runs: dict[str, list[dict]] = {"old": [], "new": []}
    for i in range(pairs):
        for name in ("old", "new") if i % 2 == 0 else ("new", "old"):
            python = old if name == "old" else new
            done = subprocess.run([python, script, "--worker", "--minutes", str(minutes),
                                   "--seed", str(seed)], capture_output=True, text=True,
                                  check=True)
            runs[name].append(json.loads(done.stdout.strip().splitlines()[-1]))
            row = runs[name][-1]
            print(f"{name}: {row['ticks']} ticks, {row['outcomes']}, trips "
                  f"{row['watchdog_trips']}; wall median / p99 / max "
                  f"{row['wall_median_ms']:.1f} / {row['wall_p99_ms']:.1f} / "
                  f"{row['wall_max_ms']:.1f} ms; CPU {row['cpu_median_ms']:.1f} / "
                  f"{row['cpu_p99_ms']:.1f} / {row['cpu_max_ms']:.1f} ms", flush=True)
    for figure in ("wall_median_ms", "wall_p99_ms", "cpu_median_ms", "cpu_p99_ms"):
        ratios = [n[figure] / o[figure] for o, n in zip(runs["old"], runs["new"], strict=True)]
        print(f"new / old {figure}: median of pairs {statistics.median(ratios):.2f} "
              f"(from {min(ratios):.2f} to {max(ratios):.2f})")
    return 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", nargs="?", help="the old version's Python interpreter")
    parser.add_argument("new", nargs="?", help="the new version's Python interpreter")
    parser.add_argument("--pairs", type=int, default=3)
    parser.add_argument("--minutes", type=float, default=2.0, help="ROS time per run")
    parser.add_argument("--seed", type=int, default=21)
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.minutes, args.seed)
    elif not (args.old and args.new):
        parser.error("expected the old and the new version's Python interpreters")
    else:
        sys.exit(compare(args.old, args.new, args.pairs, args.minutes, args.seed))


if __name__ == "__main__":
    main()
