"""The map picture and `franklin detect` show what the skills found."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import cv2
import numpy as np

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.mapping import Landmark, WorldMap
from franklin_bt.skills.planning import plan
from franklin_bt.testing import FIRST_FRAMES, world_from
from franklin_bt.viz.map_drawing import draw_map


def test_map_picture_shows_obstacles_garage_goal_and_path(config):
    m = WorldMap(config)
    m.obstacles = [Landmark("red", 1.0, 0.0)]
    garage = GarageEstimate(Pose2D(2.5, 0.2, math.pi), 0.02, 0.05, "pillars")
    goal = (1.8, 0.2)
    grid = m.grid(Pose2D(0, 0, 0), garage.pose, extra_points=(goal,))
    path = plan(grid, (0, 0), goal).path
    image = draw_map(m, grid, Pose2D(0, 0, 0), garage, goal, path)
    assert image.shape[:2] == grid.free.shape
    colours = {tuple(c) for c in image.reshape(-1, 3)[::7]}
    assert (40, 40, 220) in colours  # the red obstacle
    assert (40, 200, 230) in colours  # the yellow garage
    assert (0, 140, 255) in colours  # the path
    assert (215, 215, 215) in colours  # forbidden cells


def test_map_picture_tints_the_ground_the_camera_has_not_looked_at(config):
    from franklin_bt.viz.arena_drawing import BGR

    m = WorldMap(config)
    grid = m.grid(Pose2D(0, 0, 0), None)
    before = draw_map(m, grid, Pose2D(0, 0, 0))
    m.viewed.add_view(Pose2D(0, 0, 0))
    after = draw_map(m, grid, Pose2D(0, 0, 0))
    tinted = lambda image: int(np.all(image == BGR["unviewed"], axis=2).sum())  # noqa: E731
    assert tinted(before) > 0.9 * grid.free.size
    assert tinted(before) - tinted(after) > 0.1 * grid.free.size  # the wedge ahead


def test_detect_command_reports_json_with_floor_positions(tmp_path, config):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(
        "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.5, 0, 180]}\n"
        "obstacles:\n  - {position: [0.8, -0.3], colour: green}\n"), config)
    sim.advance(FIRST_FRAMES)
    cv2.imwrite(str(tmp_path / "f.png"), sim.get_rgb_image())
    np.save(tmp_path / "c.npy", sim.get_point_cloud())
    out = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "detect",
                          str(tmp_path / "f.png"), "--cloud", str(tmp_path / "c.npy"),
                          "--json"], capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert data["garage"] and len(data["pillars"]) == 2 and data["garage_points"] > 0
    green = [o for o in data["obstacles"] if o["colour"] == "green"]
    assert abs(green[0]["x"] - 0.8) < 0.03 and abs(green[0]["y"] + 0.3) < 0.03
    assert data["rejected"] == []
    # A red seat above the horizon painted in: without a cloud it is listed as rejected,
    # with the rule; the green cylinder and the pillars stay.
    seat = sim.get_rgb_image().copy()
    seat[40:70, 400:480] = (40, 40, 200)
    cv2.imwrite(str(tmp_path / "seat.png"), seat)
    out = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "detect",
                          str(tmp_path / "seat.png"), "--json"], capture_output=True,
                         text=True, check=True)
    data = json.loads(out.stdout)
    assert [o["colour"] for o in data["obstacles"]] == ["green"] and len(data["pillars"]) == 2
    assert [(r["colour"], r["reason"]) for r in data["rejected"]] == [
        ("red", "above the horizon: not standing on the floor")]
    # The overlay: the frame with the detections and the rejected seat's box beside every
    # band's mask painted in its colour.
    subprocess.run([sys.executable, "-m", "franklin_bt.cli", "detect", str(tmp_path / "seat.png"),
                    "-o", str(tmp_path / "overlay.png")], capture_output=True, check=True)
    picture = cv2.imread(str(tmp_path / "overlay.png"))
    assert picture.shape == (480, 2 * 640 + 6, 3)
    masks = picture[:, 646:]
    from franklin_bt.skills.perception import Perception
    from franklin_bt.viz.arena_drawing import BGR
    perception = Perception(config)
    for band in ("yellow", "violet", "red", "green"):
        painted = (masks == BGR[band]).all(axis=2)
        mask = perception.mask(perception.colour_bands(seat), band) > 0
        mask[:24] = False  # under the band shares written along the top
        painted[:24] = False
        assert mask.sum() > 100 and (painted & mask).sum() >= 0.99 * mask.sum(), band
    frame = picture[:, :640]
    assert (frame[42:68, 400] >= 200).all()  # the rejected seat's light box
    bad = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "detect",
                          str(tmp_path / "f.png"), "--cloud", str(tmp_path / "f.png")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "--cloud" in bad.stderr
