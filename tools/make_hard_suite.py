"""Writes worlds/hard/: 30 arenas chosen to be hard, five of each kind issue 5 names.

Each arena is placed by hand-picked numbers below (not drawn at random), then checked to
be valid and solvable. Run from the repository root: python tools/make_hard_suite.py
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from franklin_bt.core.config import load_config
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import parse_world_text

OUT = Path("worlds/hard")
COLOURS = ("red", "green", "blue")


def garage_facing(x, y, yaw_deg):
    return [round(x, 3), round(y, 3), round(yaw_deg, 1)]


def world(name, comment, robot, garage, obstacles=(), room=(7.0, 7.0, 0.0, 0.0), seed=0):
    data = {"version": 1, "name": name, "robot": {"pose": robot},
            "garage": {"pose": garage}}
    if obstacles:
        data["obstacles"] = [{"position": [round(x, 3), round(y, 3)],
                              "colour": COLOURS[i % 3]} for i, (x, y) in enumerate(obstacles)]
    data["room"] = {"size": [room[0], room[1]], "centre": [room[2], room[3]]}
    data["seed"] = seed
    return name, f"# {comment}\n" + yaml.safe_dump(data, sort_keys=False,
                                                   default_flow_style=None)


def cases():
    # 1. Obstacles 0.35 to 0.5 m apart: a fence across the way, too tight to pass through.
    for k, gap in enumerate((0.35, 0.4, 0.45, 0.5, 0.42)):
        side = 1 if k % 2 else -1
        fence = [(1.1, side * 0.2 + (j - 2) * gap) for j in range(5)]
        yield world(f"fence-{k}", f"a fence of cylinders {gap} m apart across the way",
                    [0, 0, 0], garage_facing(2.6, 0.1 * side, 180 + 15 * side), fence,
                    seed=100 + k)
    # 2. The garage close to a room wall (0.25 to 0.45 m between footprint and wall).
    for k, gap in enumerate((0.25, 0.3, 0.35, 0.4, 0.45)):
        wall_y = 1.2 + 0.29 + gap
        yield world(f"near-wall-{k}", f"a side of the garage {gap} m from a room wall",
                    [0, -0.8, 60 + 10 * k], garage_facing(1.6, 1.2, -90 + 20 * (k - 2)),
                    [(0.9, 0.2)] if k % 2 else (),
                    room=(5.0, 2 * wall_y, 1.0, 0.0), seed=200 + k)
    # 3. The robot starts with its back to the garage.
    for k, dist in enumerate((1.4, 1.8, 2.2, 2.6, 3.0)):
        yaw = 30 * k - 60
        yield world(f"back-turned-{k}", f"the garage {dist} m behind the robot",
                    [0, 0, 0], garage_facing(-dist, 0.3 * (k - 2), yaw),
                    [(-0.9, 0.45)] if k >= 3 else (), seed=300 + k)
    # 4. The entrance half hidden behind an obstacle.
    for k, off in enumerate((0.1, 0.15, 0.2, -0.15, -0.2)):
        g = (2.2, 0.0, 180.0)
        pillar_y = 0.27 * (1 if off > 0 else -1)
        yield world(f"half-hidden-{k}", "an obstacle 0.6 m in front of one pillar",
                    [0, 0.1 * (k - 2), 0], garage_facing(*g),
                    [(g[0] - 0.25 - 0.6, pillar_y + off / 3)], seed=400 + k)
    # 5. The garage seen from behind at 0.7 m.
    for k, turn in enumerate((0, 15, -15, 30, -30)):
        yaw = math.radians(turn)
        gx = 0.7 + 0.25 + 0.18  # back wall 0.7 m ahead of the robot's front
        yield world(f"from-behind-{k}", "the back wall 0.7 m in front of the robot",
                    [0, 0, turn], garage_facing(gx * math.cos(yaw), gx * math.sin(yaw), turn),
                    seed=500 + k)
    # 6. A far garage, 3.5 m away, in view.
    for k, bearing in enumerate((0, 8, -8, 15, -15)):
        b = math.radians(bearing)
        ex, ey = 3.5 * math.cos(b), 3.5 * math.sin(b)
        facing = bearing + 180 + (10 if k % 2 else -10)
        cx = ex - 0.25 * math.cos(math.radians(facing))
        cy = ey - 0.25 * math.sin(math.radians(facing))
        yield world(f"far-{k}", "the entrance 3.5 m away, in view",
                    [0, 0, 0], garage_facing(cx, cy, facing),
                    [(1.8, 0.35 * (1 if k % 2 else -1))] if k >= 2 else (),
                    room=(9.0, 6.0, 1.5, 0.0), seed=600 + k)


def main() -> None:
    config = load_config()
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in cases():
        w = parse_world_text(text, name, config)
        if not is_solvable(w, config):
            raise SystemExit(f"{name} is not solvable: change its numbers")
        (OUT / f"{name}.yaml").write_text(text)
        print(OUT / f"{name}.yaml")


if __name__ == "__main__":
    main()
