"""Writes worlds/blocked/: 24 arenas with the entrance blocked at the task's limit.

One to three obstacles stand 0.5-0.7 m in front of the entrance (the rule allows 0.5):
on the axis, beside it, two flanking it, three in a row. Each of the six layouts is tried
from four starts: in front of the garage, beside it, behind it, and close to a room wall.
The numbers are picked by hand below (not drawn), and every arena is checked valid and
solvable by plain geometry. Run from the repository root: python tools/make_blocked_suite.py
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml
from franklin_bt.robot.solvability import is_solvable
from franklin_bt.robot.world import parse_world_text

from franklin_bt.config import load_config
from franklin_bt.garage_model import default_shape
from franklin_bt.geometry import Pose2D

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


def main() -> None:
    config = load_config()
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in cases():
        world = parse_world_text(text, name, config)
        if not is_solvable(world, config):
            raise SystemExit(f"{name} is not solvable: change its numbers")
        (OUT / f"{name}.yaml").write_text(text)
        print(OUT / f"{name}.yaml")


if __name__ == "__main__":
    main()
