"""A run's pictures: metres on the axes, a legend of what is drawn, the title inside,
in worlds with and without a room."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import world_from
from franklin_bt.viz.run_figures import Title, map_figure, trajectory_figure

ROOMLESS = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [0.9, 0.1, 180]}
obstacles:
  - {position: [0.5, -0.3], colour: red}
"""


@pytest.mark.parametrize("room", ["", "room: {centre: [0.5, 0.0], size: [4.0, 3.0]}\n"])
def test_the_trajectory_picture_has_a_legend_and_fits_any_arena(tmp_path, room):
    world = world_from(ROOMLESS + room)
    out = tmp_path / "trajectory.png"
    title = Title("a small arena with a long name that once ran off the picture", "failed",
                  "bumper", "12.0 s simulated, 0.80 m driven, final offset +40.0 cm, +3.0 deg")
    legend = trajectory_figure(out, world, title, start=world.robot_pose,
                               final=Pose2D(0.4, 0.0, 0.2), parked=False, robot_radius=0.177,
                               driven=[(0.0, 0.0), (0.2, 0.0), (0.4, 0.0)],
                               planned=[[(0.0, 0.0), (0.8, 0.1)]],
                               contacts=[(0.4, 0.0, "obstacle")])
    expected = {"garage", "pillars", "obstacles: red", "planned paths", "driven", "start",
                "final pose", "contact"}
    assert expected <= set(legend)
    assert ("room walls" in legend) == bool(room)
    picture = cv2.imread(str(out))
    assert picture.shape[1] >= 600 and picture.shape[0] >= 400  # readable, however small


def test_the_map_picture_names_its_layers(tmp_path):
    world = world_from(ROOMLESS)
    free = np.ones((60, 80), bool)
    free[20:30, 30:40] = False
    viewed = np.zeros_like(free)
    viewed[:, :40] = True
    legend = map_figure(tmp_path / "map.png", Title("m", "parked"),
                        garage_shape=world.garage, free=free, viewed=viewed,
                        origin=(-0.5, -0.6), resolution=0.02,
                        obstacles=[(0.5, -0.3, 0.0265, "red")], garage_pose=world.garage_pose,
                        robot=Pose2D(0.0, 0.0, math.pi / 4), robot_radius=0.177,
                        goal=(0.6, 0.0), planned=np.array([[0.0, 0.0], [0.6, 0.0]]))
    expected = {"garage (estimate)", "obstacles (believed): red", "planned path", "goal",
                "robot (believed)", "forbidden (inflated)", "not yet seen"}
    assert expected <= set(legend)
