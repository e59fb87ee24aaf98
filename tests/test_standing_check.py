"""Without a cloud, a blob counts only if it can stand on the floor: a seat above the
horizon, legs taller than a cylinder and a tape flatter than one are rejected, with their
rule; the simulator's cylinders, near and far, are all kept."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.skills.perception import Perception
from franklin_bt.skills.standing_check import (
    ABOVE_THE_HORIZON,
    TOO_FLAT,
    TOO_TALL,
    StandingCheck,
)
from tests.conftest import FIRST_FRAMES, world_from

RED_BGR = (40, 40, 200)
BLUE_BGR = (150, 110, 20)  # denim: H 99 in OpenCV, S 221


@pytest.fixture(scope="module")
def camera(config):
    return CameraModel.from_config(config)


def rows_of(camera, config, distance):
    """Bottom and top image rows of an object of perception.object_height standing
    `distance` ahead of the camera."""
    check = StandingCheck(config, camera)
    return check._row_of(distance, 0.0), check._row_of(distance, config.perception.object_height)


def painted(shapes) -> np.ndarray:
    """A grey picture with filled rectangles (u0, v0, u1, v1, bgr) on it."""
    image = np.full((480, 640, 3), 120, np.uint8)
    for u0, v0, u1, v1, bgr in shapes:
        image[v0:v1, u0:u1] = bgr
    return image


def only_rejection(config, camera, image):
    result = Perception(config, camera).detect(image)
    return [o.colour for o in result.obstacles], [(r.colour, r.rule) for r in result.rejected]


def test_a_seat_above_the_horizon_is_not_an_obstacle(config, camera):
    horizon = camera.cy - camera.fy * math.tan(camera.pitch)
    seat = (300, int(horizon) - 40, 380, int(horizon) - 10, RED_BGR)
    assert only_rejection(config, camera, painted([seat])) == ([], [("red", ABOVE_THE_HORIZON)])


def test_legs_taller_than_a_cylinder_at_their_range_are_not_an_obstacle(config, camera):
    bottom, _ = rows_of(camera, config, 1.2)
    legs = (300, 0, 330, int(bottom), BLUE_BGR)  # out of the top of the view
    assert only_rejection(config, camera, painted([legs])) == ([], [("blue", TOO_TALL)])


def test_a_tape_on_the_floor_is_not_an_obstacle(config, camera):
    bottom, _ = rows_of(camera, config, 0.8)
    tape = (150, int(bottom) - 4, 450, int(bottom), RED_BGR)
    assert only_rejection(config, camera, painted([tape])) == ([], [("red", TOO_FLAT)])


def test_a_blob_of_a_cylinders_size_at_its_range_is_kept(config, camera):
    bottom, top = rows_of(camera, config, 1.5)
    cylinder = (300, int(top), 320, int(bottom), RED_BGR)
    assert only_rejection(config, camera, painted([cylinder])) == (["red"], [])


@pytest.mark.parametrize("distance", [0.45, 0.8, 1.5, 2.5, 3.5])
def test_simulated_cylinders_near_and_far_are_kept_without_a_cloud(config, distance):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(
        "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [6, 3, 0]}\n"
        f"obstacles: [{{position: [{distance}, 0.0], colour: red}},"
        f" {{position: [{distance + 0.4}, {0.25 * (distance + 0.4)}], colour: blue}},"
        f" {{position: [{distance + 0.2}, {-0.25 * (distance + 0.2)}], colour: green}}]\n"),
        config)  # all three in view, 14 deg apart
    sim.advance(FIRST_FRAMES)
    result = Perception(config).detect(sim.get_rgb_image())
    assert sorted(o.colour for o in result.obstacles) == ["blue", "green", "red"]
    assert result.rejected == []
