"""`franklin run TREE (--world WORLD | --robot turtlebot) ...`: a mission on the simulated
or the lab TurtleBot, optionally recorded."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from franklin_bt.bt.tree_paths import resolve_tree
from franklin_bt.core.config import Config
from franklin_bt.core.errors import InputError


def add_parser(sub: argparse._SubParsersAction) -> None:
    run = sub.add_parser("run", help="run a mission tree on the simulated (or lab) robot")
    run.add_argument("tree", help="tree file, or the name of a packaged tree")
    run.add_argument("--world", type=Path, help="world file (simulated robot)")
    run.add_argument("--robot", choices=("sim", "turtlebot"), default="sim")
    run.add_argument("--seed", type=int, default=None, help="overrides the world's seed")
    run.add_argument("--out", type=Path, default=None, help="folder for result.json, "
                     "trajectory.png, map.png and ticks.jsonl")
    run.add_argument("--record", type=Path, default=None, metavar="DIR",
                     help="record frames, clouds, odometry, commands, events and the tree's "
                     "statuses to a new folder (docs/recording-format.md)")
    run.add_argument("--time-limit", type=float, default=None, help="simulated seconds")
    run.add_argument("--realtime", action="store_true", help="tick at wall-clock speed")
    run.add_argument("--show-tree", action="store_true", help="print the tree with statuses "
                     "at each phase change")
    run.add_argument("--quiet", action="store_true", help="no status lines")
    run.set_defaults(handler=run_mission)


def run_mission(args: argparse.Namespace, config: Config) -> int:
    if args.time_limit is not None and args.time_limit <= 0:
        raise InputError("franklin run", "--time-limit", "expected more than 0 seconds")
    if args.record is not None:
        from franklin_bt.robot.recording import require_empty
        require_empty(args.record)
    stream = None if args.quiet else sys.stdout
    if args.robot == "turtlebot":
        return _on_lab_robot(args, config, stream)
    if args.world is None:
        raise InputError("franklin run", "--world", "the simulated robot needs a world file")
    from franklin_bt.missions.mission import run_simulated

    result = run_simulated(resolve_tree(args.tree), args.world, config, seed=args.seed,
                           time_limit=args.time_limit, realtime=args.realtime,
                           out_dir=args.out, record_dir=args.record,
                           show_tree=args.show_tree, stream=stream)
    d = result.data
    print(f"{d['outcome']}: {d['reason']} after {d['sim_time_s']:.1f} s simulated "
          f"({d['wall_time_s']:.1f} s wall), {d['distance_m']:.2f} m, "
          f"{len(d['contacts'])} contacts; garage offset {d['garage_offset']}")
    if args.out:
        print(f"wrote {args.out / 'result.json'}, {args.out / 'trajectory.png'} (the arena), "
              f"{args.out / 'map.png'} (the robot's map) and {args.out / 'ticks.jsonl'}")
    if args.record:
        print(f"recorded to {args.record}; replay with: franklin replay {args.record} "
              f"-o {args.record / 'replay.mp4'}")
    return 0 if result.parked else 1


def _on_lab_robot(args: argparse.Namespace, config: Config, stream) -> int:
    from franklin_bt.missions.mission import run_on_lab_robot

    for flag, given in (("--world", args.world), ("--seed", args.seed),
                        ("--realtime", args.realtime or None)):
        if given is not None:
            raise InputError("franklin run", flag, "only for the simulated robot (--robot sim)")
    outcome = run_on_lab_robot(resolve_tree(args.tree), config, time_limit=args.time_limit,
                               out_dir=args.out, record_dir=args.record,
                               show_tree=args.show_tree, stream=stream)
    print(f"{'parked' if outcome.status == 'success' else 'failed'}: {outcome.reason} after "
          f"{outcome.sim_time_s:.1f} s, {outcome.ticks} ticks")
    return 0 if outcome.status == "success" else 1
