"""`franklin worlds generate|show`."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from franklin_bt.core.errors import InputError

if TYPE_CHECKING:
    from franklin_bt.core.config import Config


def add_parser(sub: argparse._SubParsersAction) -> None:
    worlds = sub.add_parser("worlds", help="generate and look at world files")
    wsub = worlds.add_subparsers(dest="worlds_command", required=True)
    gen = wsub.add_parser("generate", help="write N solvable worlds of a task variant")
    gen.add_argument("--variant", type=int, choices=(1, 2, 3), required=True,
                     help="the task's variant: 1 the entrance in view, 2 the garage anywhere, "
                     "3 with obstacles")
    gen.add_argument("--count", type=_positive_int, required=True, help="how many worlds")
    gen.add_argument("--seed", type=int, default=1,
                     help="generator seed: the same seed gives the same worlds (default 1)")
    gen.add_argument("--out", type=Path, required=True, metavar="DIR",
                     help="folder to write the world files into")
    gen.add_argument("--clutter", type=count_range, default=None, metavar="N|LO-HI",
                     help="add N distractors round each arena (chairs, tables, people, tape, "
                     "boxes, robots), or LO to HI drawn per world, and the day's light")
    gen.add_argument("--tight-room", action="store_true",
                     help="the room's walls close in: each generator.tight_room_margin "
                     "beyond the outermost object, the way to the entrance kept "
                     "generator.tight_room_clearance from everything")
    gen.add_argument("--people", type=count_range, default=None, metavar="N|LO-HI",
                     help="add N walkers to each arena (some crossing the robot's way to the "
                     "garage, some stopping beside the entrance), or LO to HI drawn per world")
    gen.set_defaults(handler=generate)
    show = wsub.add_parser("show", help="the arena from above beside the first camera view")
    show.add_argument("world", help="world file (.yaml), or the name of a packaged world")
    show.add_argument("-o", "--output", type=Path, default=None,
                      help="PNG to write (default: beside the world file, with .png)")
    show.set_defaults(handler=show_world)


def count_range(text: str) -> tuple[int, int]:
    """`N` or `LO-HI` as (LO, HI), for --clutter and --people."""
    try:
        low, _, high = text.partition("-")
        bounds = (int(low), int(high or low))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected N or LO-HI, got {text!r}") from None
    if bounds[0] < 1 or bounds[1] < bounds[0]:
        raise argparse.ArgumentTypeError(f"expected 1 or more (LO no more than HI), got {text!r}")
    return bounds


def _positive_int(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected 1 or more, got {value}")
    return value


def generate(args: argparse.Namespace, config: Config) -> int:
    from franklin_bt.cli.run import require_folder
    from franklin_bt.robot.sim.generator import WorldGenerator
    from franklin_bt.robot.sim.world import write_world

    require_folder(args.out, "--out")
    args.out.mkdir(parents=True, exist_ok=True)
    generator = WorldGenerator(args.variant, args.seed, config, clutter=args.clutter,
                               tight_room=args.tight_room, people=args.people)
    rejected = 0
    for i in range(args.count):
        world, unsolvable = generator.draw_solvable(i)
        rejected += unsolvable
        path = args.out / f"{world.name}.yaml"
        write_world(world, path)
        print(path)
    share = 100.0 * rejected / (rejected + args.count)
    print(f"{args.count} worlds; {rejected} unsolvable draws rejected ({share:.1f} % of the "
          "legal arenas drawn)")
    return 0


def arena_picture(world_path: Path, config: Config):
    """The arena from above, in metres with its legend, beside the robot's first camera
    frame."""
    import io

    import cv2
    import numpy as np

    from franklin_bt.core.geometry import half_view_angle
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    from franklin_bt.robot.sim.world import load_world
    from franklin_bt.viz.arena_drawing import side_by_side
    from franklin_bt.viz.run_figures import Title, arena_figure

    world = load_world(world_path, config)
    view = SimulatedTurtlebot(world, config).wait_for_rgb_image()
    png = io.BytesIO()
    arena_figure(png, world, Title(world.name or world_path.name, "the world as laid out"),
                 robot_radius=config.robot.radius,
                 field_of_view=2 * half_view_angle(config.camera))
    top = cv2.imdecode(np.frombuffer(png.getvalue(), np.uint8), cv2.IMREAD_COLOR)
    return side_by_side(top, view)


def show_world(args: argparse.Namespace, config: Config) -> int:
    import cv2

    from franklin_bt.core.packaged import resolve_packaged

    world = resolve_packaged(args.world, "franklin_bt.worlds", "world", "WORLD")
    given = Path(args.world)  # beside the world file; a packaged one's picture comes here
    out = args.output or (given.with_suffix(".png") if given.exists()
                          else Path(f"{given.name}.png"))
    if out.suffix.lower() != ".png":
        raise InputError(str(out), "-o", "expected a .png file name")
    picture = arena_picture(world, config)
    if not cv2.imwrite(str(out), picture):
        raise InputError(str(out), "-o", "could not write the picture there")
    print(out)
    return 0
