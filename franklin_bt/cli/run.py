"""`franklin run TREE (--world WORLD | --robot turtlebot) ...`: a mission on the simulated
or the lab TurtleBot, optionally recorded."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from franklin_bt.cli.exit_codes import EXIT_INTERRUPTED, EXIT_MISSION_FAILED, EXIT_OK
from franklin_bt.cli.plugins import warn_unloaded
from franklin_bt.core.errors import InputError

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


GROOT_PORT = 1667  # BT.CPP's Groot2Publisher default, which Groot2 connects to; and 1668


def add_parser(sub: argparse._SubParsersAction) -> None:
    run = sub.add_parser("run", help="run a mission tree on the simulated (or lab) robot")
    run.add_argument("tree", help="tree file (.yaml or BT.CPP .xml), the name of a packaged "
                     "tree (park_visible, find_and_park, park_with_obstacles), or NAME:PATH "
                     "of a tree collection")
    run.add_argument("--world", help="world file (.yaml), or the name of a packaged world "
                     "(obstacle_course, ...); the simulated robot needs one")
    run.add_argument("--robot", choices=("sim", "turtlebot"), default="sim",
                     help="sim: the simulated TurtleBot (default); turtlebot: the lab robot "
                     "through robolab_turtlebot")
    run.add_argument("--seed", type=int, default=None,
                     help="seed of the simulator's noise, instead of the world's own")
    run.add_argument("--out", type=Path, default=None, metavar="DIR",
                     help="folder for result.json, trajectory.png, map.png and ticks.jsonl")
    run.add_argument("--record", type=Path, default=None, metavar="FILE.bag|DIR",
                     help="record what the tree read and did: FILE.bag, a ROS 1 bag of "
                     "standard messages (JPEG colour, PNG depth), or DIR, a new folder keeping "
                     "every frame exactly (docs/recording-format.md)")
    run.add_argument("--groot", nargs="?", const=str(GROOT_PORT), default=None,
                     metavar="[*:]PORT",
                     help="publish the running tree to Groot2 (BT.CPP's Groot2Publisher, on "
                     "PORT and PORT+1 of every interface: it takes no address; default port "
                     "1667; needs the groot extra)")
    run.add_argument("--view", nargs="?", const="", default=None, metavar="FILE.rrd",
                     help="show the run live in Rerun (a viewer already running on this "
                     "machine, or a new one), or write the same stream to FILE.rrd (the view "
                     "extra)")
    run.add_argument("--btlog", type=Path, default=None, metavar="FILE",
                     help="write BT.CPP's FileLogger2 log, which Groot2 replays (groot extra)")
    run.add_argument("--time-limit", type=float, default=None, metavar="SECONDS",
                     help="stop the mission after this many seconds (default: "
                     "runner.time_limit)")
    run.add_argument("--realtime", action="store_true",
                     help="tick at wall-clock speed instead of as fast as possible")
    run.add_argument("--show-tree", action="store_true",
                     help="show the tree with its statuses (redrawn in place on a terminal)")
    run.add_argument("--quiet", action="store_true", help="no status lines while it runs")
    run.set_defaults(handler=run_mission)


def require_folder(path: Path | None, flag: str) -> None:
    """An output folder may exist, but not as a file: refused before anything runs."""
    if path is not None and path.exists() and not path.is_dir():
        raise InputError(str(path), flag, "expected a folder, found a file")


def groot_port(given: str) -> int:
    """`--groot`'s port from PORT or *:PORT. BT.CPP's Groot2Publisher binds every
    interface and takes no address, so any other host is refused rather than ignored."""
    host, _, port = given.rpartition(":")
    if host not in ("", "*", "0.0.0.0"):
        raise InputError("franklin run", "--groot", f"cannot listen on {host} alone: BT.CPP's "
                         "Groot2Publisher binds every interface (tcp://*:PORT) and takes no "
                         "address; give PORT or *:PORT")
    if not port.isdigit() or not 1 <= int(port) <= 65534:
        raise InputError("franklin run", "--groot", f"expected a port 1-65534 (it takes the "
                         f"next one too), got {port!r}")
    return int(port)


def run_mission(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.bt.tree_paths import resolve_tree

    if args.time_limit is not None and args.time_limit <= 0:
        raise InputError("franklin run", "--time-limit", "expected more than 0 seconds")
    require_folder(args.out, "--out")
    if args.record is not None and args.record.suffix.lower() == ".bag":
        from franklin_bt.robot.bag_recording import require_new_bag
        require_new_bag(args.record)
    elif args.record is not None:
        from franklin_bt.robot.recording import require_empty
        require_empty(args.record)
    if args.groot is not None or args.btlog is not None:
        from franklin_bt.bt.groot_mirror import require_bindings
        require_bindings()
    if args.groot is not None:
        args.groot = groot_port(args.groot)
    from franklin_bt.viz.live_view import check_target
    check_target(args.view, int(config.view.viewer_port))
    tree = resolve_tree(args.tree)
    loaded = load_tree(tree, config)  # a tree that cannot load is refused before a robot starts
    warn_unloaded()
    stream = None if args.quiet else sys.stdout
    if args.groot is not None:
        print(f"Groot2: BT.CPP publishes the tree on every interface, ports {args.groot} and "
              f"{args.groot + 1} (tcp://*:{args.groot})")
    if args.robot == "turtlebot":
        return _on_lab_robot(args, tree, config, stream)
    if args.world is None:
        raise InputError("franklin run", "--world", "the simulated robot needs a world file")
    from franklin_bt.core.packaged import resolve_packaged
    from franklin_bt.missions.mission import run_simulated

    world = resolve_packaged(args.world, "franklin_bt.worlds", "world", "--world")
    result = run_simulated(tree, world, config, seed=args.seed, time_limit=args.time_limit,
                           realtime=args.realtime, out_dir=args.out, record_dir=args.record,
                           show_tree=args.show_tree, stream=stream, groot_port=args.groot,
                           btlog=args.btlog, tree=loaded, view=args.view)
    d = result.data
    lateral, _, heading = d["garage_offset"]
    said = d["outcome"] if d["reason"] == d["outcome"] else f"{d['outcome']} ({d['reason']})"
    print(f"{said} after {d['sim_time_s']:.1f} s ({d['wall_time_s']:.1f} s wall), "
          f"{d['distance_m']:.2f} m, {len(d['contacts'])} contacts; offset "
          f"{lateral * 100:+.1f} cm, {heading:+.1f} deg")
    if args.out:
        print(f"wrote in {args.out}: result.json, trajectory.png (the arena), map.png (the "
              "robot's map), ticks.jsonl")
    if args.record:
        video = args.record.with_suffix(".mp4") if args.record.suffix.lower() == ".bag" \
            else args.record / "replay.mp4"
        print(f"recorded to {args.record}; replay with: franklin replay {args.record} "
              f"-o {video}")
    return _exit_code(result.parked, d["reason"])


def _exit_code(parked: bool, reason: str) -> int:
    """0 parked, 130 for Ctrl-C (as the shell reports a SIGINT, so a script can tell it
    from a failed mission; the robot is stopped and the outputs written all the same), 1
    any other end."""
    if parked:
        return EXIT_OK
    return EXIT_INTERRUPTED if reason == "interrupted" else EXIT_MISSION_FAILED


def _on_lab_robot(args: argparse.Namespace, tree: Path, config: Config, stream) -> int:
    from franklin_bt.missions.mission import run_on_lab_robot

    for flag, given in (("--world", args.world), ("--seed", args.seed),
                        ("--realtime", args.realtime or None)):
        if given is not None:
            raise InputError("franklin run", flag, "only for the simulated robot (--robot sim)")
    outcome = run_on_lab_robot(tree, config, time_limit=args.time_limit, out_dir=args.out,
                               record_dir=args.record, show_tree=args.show_tree, stream=stream,
                               groot_port=args.groot, btlog=args.btlog, view=args.view)
    print(f"{'parked' if outcome.status == 'success' else 'failed'}: {outcome.reason} after "
          f"{outcome.sim_time_s:.1f} s, {outcome.ticks} ticks")
    return _exit_code(outcome.status == "success", outcome.reason)
