"""Writes worlds/blocked/: 24 arenas with the entrance blocked at the task's limit.

One to three obstacles stand 0.5-0.7 m in front of the entrance (the rule allows 0.5):
on the axis, beside it, two flanking it, three in a row. Each of the six layouts is tried
from four starts: in front of the garage, beside it, behind it, and close to a room wall.
The numbers are picked by hand below (not drawn), and every arena is checked valid and
solvable by plain geometry. Run from the repository root: python tools/make_blocked_suite.py

`--random N --seed S --out DIR` draws N such arenas at random instead (one to three
obstacles anywhere 0.5-0.7 m in front of the entrance and up to 0.45 m beside its axis,
a start anywhere 1-2.5 m from the garage): a held-out check of the authored suite.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import yaml

from franklin_bt.core.config import load_config
from franklin_bt.core.errors import InputError
from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import parse_world_text

OUT = Path("worlds/blocked")
COLOURS = ("red", "green", "blue")
OBSTACLE_RADIUS = 0.0265
FRONT = default_shape().outer_depth / 2  # the entrance, in the garage frame

# Obstacles in the garage frame (x out of the entrance, y to its left), each as (gap, y):
# `gap` m from the garage's front to the cylinder's surface.
LAYOUTS = {
    "axis-50": ("one obstacle on the axis at the 0.5 m limit", [(0.50, 0.0)]),
    "axis-62": ("one obstacle on the axis, 0.62 m out", [(0.62, 0.02)]),
    "beside-55": ("one obstacle 0.55 m out, 18 cm beside the axis", [(0.55, 0.18)]),
    "beside-two": ("two obstacles beside the axis, 0.5 and 0.68 m out",
                   [(0.68, -0.26), (0.50, 0.12)]),
    "flanking": ("two obstacles flanking the axis 0.52 m out, too close to pass between",
                 [(0.52, 0.17), (0.52, -0.17)]),
    "row-of-three": ("three obstacles in a row across the axis, 0.53-0.6 m out",
                     [(0.56, 0.0), (0.60, 0.33), (0.53, -0.33)]),
}
# Starts in the garage frame: (x, y, heading in deg), and whether a room wall stands close.
STARTS = {
    "front": ((2.0, 0.3, 190.0), False),
    "beside": ((0.1, 1.7, -80.0), False),
    "behind": ((-1.7, -0.4, 20.0), False),
    "wall": ((1.1, -1.5, 70.0), True),
}
ROOM_MARGIN = 1.0  # m beyond the outermost object
WALL_GAP = 0.2  # m between the robot's disc and the near room wall, for the "wall" starts


def world_text(name: str, comment: str, garage: Pose2D, start, near_wall: bool,
               obstacles, seed: int) -> str:
    rx, ry = garage.transform(start[0], start[1])
    robot = [round(rx, 3), round(ry, 3), round((start[2] + math.degrees(garage.yaw)) % 360, 1)]
    placed = [garage.transform(FRONT + gap + OBSTACLE_RADIUS, y) for gap, y in obstacles]
    corners = default_shape().footprint(garage).corners()
    xs = [rx, *map(float, corners[:, 0]), *(p[0] for p in placed)]
    ys = [ry, *map(float, corners[:, 1]), *(p[1] for p in placed)]
    lo = [min(xs) - ROOM_MARGIN, min(ys) - ROOM_MARGIN]
    hi = [max(xs) + ROOM_MARGIN, max(ys) + ROOM_MARGIN]
    if near_wall:  # pull the room wall nearest to the robot in to WALL_GAP from it
        reach = 0.177 + WALL_GAP
        sides = [(rx - lo[0], 0, 0), (hi[0] - rx, 1, 0), (ry - lo[1], 0, 1), (hi[1] - ry, 1, 1)]
        _, upper, axis = min(sides)
        value = (rx, ry)[axis]
        (hi if upper else lo)[axis] = value + reach if upper else value - reach
    data = {"version": 1, "name": name, "robot": {"pose": robot},
            "garage": {"pose": [round(garage.x, 3), round(garage.y, 3),
                                round(math.degrees(garage.yaw) % 360, 1)]},
            "obstacles": [{"position": [round(x, 4), round(y, 4)], "colour": COLOURS[i % 3]}
                          for i, (x, y) in enumerate(placed)],
            "room": {"size": [round(hi[0] - lo[0], 3), round(hi[1] - lo[1], 3)],
                     "centre": [round((hi[0] + lo[0]) / 2, 3), round((hi[1] + lo[1]) / 2, 3)]},
            "seed": seed}
    return f"# {comment}\n" + yaml.safe_dump(data, sort_keys=False, default_flow_style=None)


def cases():
    k = 0
    for layout, (comment, obstacles) in LAYOUTS.items():
        for start_name, (start, near_wall) in STARTS.items():
            garage = Pose2D(1.5 + 0.2 * (k % 3), -0.3 * (k % 2), math.radians(37.0 * k))
            name = f"{layout}-{start_name}"
            where = {"front": "in front of the garage", "beside": "beside the garage",
                     "behind": "behind the garage",
                     "wall": f"{WALL_GAP} m from a room wall"}[start_name]
            yield name, world_text(name, f"{comment}; the robot starts {where}", garage,
                                   start, near_wall, obstacles, seed=700 + k)
            k += 1


def random_cases(count: int, seed: int):
    """Arenas drawn at random with the entrance blocked at the limit; legal by the task's
    rules (0.5 m from the garage, no overlaps) and solvable, nothing else asked."""
    config = load_config()
    rng = np.random.default_rng([seed, 15])
    k = 0
    while k < count:
        garage = Pose2D(0.0, 0.0, float(rng.uniform(-math.pi, math.pi)))
        obstacles = []
        for _ in range(int(rng.integers(1, 4))):
            gap, y = float(rng.uniform(0.5, 0.7)), float(rng.uniform(-0.45, 0.45))
            x = FRONT + gap + OBSTACLE_RADIUS
            if all(math.hypot(x - (FRONT + g + OBSTACLE_RADIUS), y - yy) >= 2 * OBSTACLE_RADIUS
                   for g, yy in obstacles):
                obstacles.append((gap, y))
        distance, bearing = float(rng.uniform(1.0, 2.5)), float(rng.uniform(-math.pi, math.pi))
        start = (distance * math.cos(bearing), distance * math.sin(bearing),
                 float(rng.uniform(-180.0, 180.0)))
        name = f"random-{seed}-{k:03d}"
        text = world_text(name, "drawn at random", garage, start, False, obstacles,
                          seed=seed * 1000 + k)
        try:
            world = parse_world_text(text, name, config)
        except InputError:  # an illegal draw: the robot starts on an obstacle or the garage
            continue
        if is_solvable(world, config):
            yield name, text
            k += 1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--random", type=int, default=0, help="draw this many at random")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    config = load_config()
    args.out.mkdir(parents=True, exist_ok=True)
    for name, text in random_cases(args.random, args.seed) if args.random else cases():
        world = parse_world_text(text, name, config)
        if not is_solvable(world, config):
            raise SystemExit(f"{name} is not solvable: change its numbers")
        (args.out / f"{name}.yaml").write_text(text)
        print(args.out / f"{name}.yaml")


if __name__ == "__main__":
    main()
