"""`franklin replay DIR -o FILE`: a recorded mission re-run offline and drawn over time."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


def add_parser(sub: argparse._SubParsersAction) -> None:
    replay = sub.add_parser("replay", help="re-run a recording (franklin run --record) "
                            "through the tree and draw it as a video or animated image")
    replay.add_argument("recording", type=Path, help="a ROS 1 bag (franklin run --record "
                        "FILE.bag, or rosbag record on the lab robot) or a recording folder")
    replay.add_argument("-o", "--output", type=Path, required=True,
                        help="video (.mp4, .avi) or animated image (.gif)")
    replay.add_argument("--tree", default=None, help="another tree to decide with (default: "
                        "the recorded one)")
    replay.add_argument("--every", type=int, default=1, metavar="N",
                        help="draw every Nth tick (default 1: every tick)")
    replay.add_argument("--log", type=Path, default=None,
                        help="write the replayed ticks (ticks.jsonl format) here")
    replay.add_argument("--view", nargs="?", const="", default=None, metavar="FILE.rrd",
                        help="also send the replay to Rerun, as `run --view` does (the view "
                        "extra)")
    replay.add_argument("--quiet", action="store_true", help="no status lines")
    replay.set_defaults(handler=run_replay)


def run_replay(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.missions.replay_video import RECORDING_ENDED, replay

    result = replay(args.recording, args.output, config, tree=args.tree, every=args.every,
                    stream=None if args.quiet else sys.stdout, log_path=args.log,
                    view=args.view)
    o = result.outcome
    ended = f"{RECORDING_ENDED} with the tree running" if o.reason == RECORDING_ENDED \
        else f"the tree ended {o.status} ({o.reason})"
    print(f"replayed {o.ticks} ticks ({o.sim_time_s:.1f} s): {ended}; recorded run: "
          f"{result.recorded_outcome}; {len(result.robot.commands)} commands logged, not sent")
    print(f"wrote {args.output} ({result.pictures} pictures)")
    damaged = result.robot.recording.damaged
    for line in damaged[:5]:
        print(f"warning: {line}", file=sys.stderr)
    if len(damaged) > 5:
        print(f"warning: {len(damaged) - 5} more damaged", file=sys.stderr)
    return 0
