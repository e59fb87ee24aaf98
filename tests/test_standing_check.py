"""A blob counts only if it can stand on the floor. Without a cloud: a seat above the
horizon, legs taller than a cylinder, a tape flatter and a box wider than one are rejected,
with their rule; the simulator's cylinders, near and far, are all kept. With a cloud: the
same things by where their points are."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.perception import Perception
from franklin_bt.skills.standing_check import (
    ABOVE_THE_FLOOR,
    ABOVE_THE_HORIZON,
    TALLER,
    TOO_FLAT,
    TOO_TALL,
    TOO_WIDE,
    WIDER,
    StandingCheck,
)
from franklin_bt.testing import FIRST_FRAMES, world_from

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


def test_a_sliver_of_a_face_cut_by_the_images_side_is_kept(config, camera):
    """Close to a pillar's slanted face, the image's side cuts it into a triangle a third of
    an object's height: it is seen, as a part of what is there."""
    bottom, top = rows_of(camera, config, 0.9)
    rows = int((bottom - top) * 0.25)
    sliver = np.full((480, 640, 3), 120, np.uint8)
    for i in range(rows):  # narrowing towards the top, from 20 columns to 1
        sliver[int(bottom) - rows + i, 0:1 + 19 * i // rows] = RED_BGR
    flat = painted([(300, int(bottom) - rows, 320, int(bottom), RED_BGR)])  # same, in view
    assert only_rejection(config, camera, sliver) == (["red"], [])
    assert only_rejection(config, camera, flat) == ([], [("red", TOO_FLAT)])


def test_a_yellow_tape_running_out_of_the_view_is_no_garage(config, camera):
    """A tape from the image's side, wider than an object is tall: no sliver of a face,
    but flat on the floor. Taken for the garage, it once turned the robot away from it."""
    bottom, _ = rows_of(camera, config, 2.0)
    tape = painted([(0, int(bottom) - 5, 400, int(bottom), (40, 200, 230))])
    result = Perception(config, camera).detect(tape)
    assert not result.garage_seen
    assert [(r.colour, r.rule) for r in result.rejected] == [("yellow", TOO_FLAT)]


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


# -- the lab's clutter, simulated, with and without the cloud -----------------------------

LAB = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [-3.0, 2.5, 0]}\nclutter:\n  - "


@pytest.mark.parametrize(("item", "colour", "with_cloud", "picture_only"), [
    ("{kind: chair, pose: [2.0, 0, 180], colour: red}", "red", ABOVE_THE_FLOOR,
     ABOVE_THE_HORIZON),
    ("{kind: table, pose: [3.6, 0, 90], edge: red}", "red", ABOVE_THE_FLOOR,
     ABOVE_THE_HORIZON),
    ("{kind: person, pose: [1.6, 0, 180], legs: blue}", "blue", TALLER, TOO_TALL),
    ("{kind: tape, pose: [1.2, 0, 70], colour: red}", "red", TOO_FLAT, TOO_FLAT),  # across
    ("{kind: tape, pose: [1.5, 0, 90], colour: tape_yellow}", "yellow", TOO_FLAT, TOO_FLAT),
    ("{kind: box, pose: [2.0, 0, 90], colour: blue, size: [0.5, 0.3, 0.4]}", "blue", WIDER,
     TOO_WIDE),
    ("{kind: box, pose: [2.0, 0, 90], colour: green, size: [0.6, 0.03, 0.8]}", "green",
     TALLER, TOO_WIDE),
])
def test_the_labs_things_in_task_colours_are_rejected_by_their_rule(config, item, colour,
                                                                    with_cloud, picture_only):
    """Chairs, tables, legs, tapes and boxes in the task's own colours: no obstacle, no
    garage; each rejected blob names the rule, by its cloud where the points are its own
    (a tape's are not: they lie on the floor beside it, so the picture judges it)."""
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(LAB + item + "\n"), config, seed=3)
    frame = sim.renderer.render(Pose2D(0, 0, 0), 1, 0.0)
    perception = Perception(config)
    for result, rule in ((perception.detect(frame.bgr, frame.cloud()), with_cloud),
                         (perception.detect(frame.bgr), picture_only)):
        assert result.obstacles == [] and not result.garage_seen
        assert {(r.colour, r.rule) for r in result.rejected} == {(colour, rule)}


@pytest.mark.parametrize("item", [
    "{kind: person, pose: [2.0, -1.12, 180], legs: blue}",
    "{kind: box, pose: [1.2, 0.8, 0], colour: red, size: [0.3, 0.3, 0.3]}",
])
def test_a_sliver_of_legs_or_a_box_at_the_images_side_starts_no_landmark(config, item):
    """Cut by the image's side, a leg's or a box's sliver is as narrow as a cylinder's, and a
    leg leans out of the view before its top: nothing it shows tells them apart, so it is
    never put on the map as a new cylinder."""
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    from franklin_bt.skills.mapping import WorldMap

    sim = SimulatedTurtlebot(world_from(LAB + item + "\n"), config, seed=3)
    frame = sim.renderer.render(Pose2D(0, 0, 0), 1, 0.0)
    result = Perception(config).detect(frame.bgr, frame.cloud())
    slivers = [o for o in result.obstacles if o.blob.box[0] <= 2 or o.blob.box[2] >= 638]
    assert slivers and slivers == result.obstacles
    assert not any(o.whole for o in result.obstacles)
    world_map = WorldMap(config)
    world_map.add_view(result, Pose2D(0.0, 0.0, 0.0))
    assert world_map.obstacles == []


def test_a_cylinder_beside_a_chair_of_its_colour_is_kept_and_placed(config):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(
        LAB + "{kind: chair, pose: [2.2, -0.5, 150], colour: red}\n"
        "obstacles: [{position: [1.6, 0.3], colour: red}]\n"), config, seed=3)
    frame = sim.renderer.render(Pose2D(0, 0, 0), 1, 0.0)
    result = Perception(config).detect(frame.bgr, frame.cloud())
    assert [(o.colour, o.placed) for o in result.obstacles] == [("red", True)]
    assert math.hypot(result.obstacles[0].x - 1.6, result.obstacles[0].y - 0.3) < 0.03
    assert [r.rule for r in result.rejected] == [ABOVE_THE_FLOOR]


def test_perf_clutter_draws_its_first_frames_with_their_verdicts(config, tmp_path):
    """`franklin perf clutter --pictures DIR`: frames of the lab's clutter, each blob of a
    task colour boxed and labelled with its rule, for a report."""
    import cv2

    from franklin_bt.bench.clutter_frames import clutter_figures

    figures = clutter_figures(config, 3, 5, tmp_path)
    drawn = sorted(tmp_path.glob("frame-*.png"))
    assert figures.frames == 3 and [p.name for p in drawn] == [
        "frame-001.png", "frame-002.png", "frame-003.png"]
    assert all(cv2.imread(str(p)).shape == (480, 640, 3) for p in drawn)
    assert sum(figures.rejected.values()) > 0  # the clutter was judged, and rejected
