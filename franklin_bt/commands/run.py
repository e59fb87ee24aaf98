"""`franklin run TREE --world WORLD ...`: a mission on the simulated TurtleBot."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from franklin_bt.config import Config
from franklin_bt.errors import InputError
from franklin_bt.tree_paths import resolve_tree


def add_parser(sub: argparse._SubParsersAction) -> None:
    run = sub.add_parser("run", help="run a mission tree on the simulated (or lab) robot")
    run.add_argument("tree", help="tree file, or the name of a packaged tree")
    run.add_argument("--world", type=Path, help="world file (simulated robot)")
    run.add_argument("--robot", choices=("sim", "turtlebot"), default="sim")
    run.add_argument("--seed", type=int, default=None, help="overrides the world's seed")
    run.add_argument("--out", type=Path, default=None, help="folder for result.json, "
                     "trajectory.png, map.png and ticks.jsonl")
    run.add_argument("--time-limit", type=float, default=None, help="simulated seconds")
    run.add_argument("--realtime", action="store_true", help="tick at wall-clock speed")
    run.add_argument("--show-tree", action="store_true", help="print the tree with statuses "
                     "at each phase change")
    run.add_argument("--quiet", action="store_true", help="no status lines")
    run.set_defaults(handler=run_mission)


def run_mission(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.mission import run_simulated

    if args.robot == "turtlebot":
        raise InputError("--robot", "turtlebot", "the lab robot adapter is not part of this "
                         "release yet; run on the simulator (--robot sim)")
    if args.world is None:
        raise InputError("franklin run", "--world", "the simulated robot needs a world file")
    if args.time_limit is not None and args.time_limit <= 0:
        raise InputError("franklin run", "--time-limit", "expected more than 0 seconds")
    result = run_simulated(resolve_tree(args.tree), args.world, config, seed=args.seed,
                           time_limit=args.time_limit, realtime=args.realtime,
                           out_dir=args.out, show_tree=args.show_tree,
                           stream=None if args.quiet else sys.stdout)
    d = result.data
    print(f"{d['outcome']}: {d['reason']} after {d['sim_time_s']:.1f} s simulated "
          f"({d['wall_time_s']:.1f} s wall), {d['distance_m']:.2f} m, "
          f"{len(d['contacts'])} contacts; garage offset {d['garage_offset']}")
    if args.out:
        print(f"wrote {args.out / 'result.json'}, {args.out / 'trajectory.png'} (the arena), "
              f"{args.out / 'map.png'} (the robot's map) and {args.out / 'ticks.jsonl'}")
    return 0 if result.parked else 1
