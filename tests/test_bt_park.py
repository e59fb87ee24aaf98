"""Park on a scripted robot."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import Harness, node

GARAGE = Pose2D(1.5, 0.3, math.radians(170))
GATE = GarageEstimate(GARAGE, 0.02, 0.05, "pillars", gate_views=1)
def staging(config):
    x, y = GARAGE.transform(default_shape().outer_depth / 2 + config.goals.staging_distance, 0)
    return x, y


def test_park_drives_along_the_axis_to_the_garage_centre(config):
    x, y = staging(config)
    h = Harness(node("Park"), config, Pose2D(x + 0.02, y - 0.03, GARAGE.yaw + math.pi + 0.05))
    h.writer.garage = GATE
    speeds = []
    for _ in range(800):
        status = h.tick()
        speeds.append(h.command[0])
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
    cx, cy = default_shape().interior_centre(GARAGE)
    assert math.hypot(h.pose.x - cx, h.pose.y - cy) < 0.02
    assert max(speeds) <= config.control.approach_speed + 1e-9
    assert max(speeds[-20:]) <= config.control.final_speed + 1e-9  # slow at the end
    heading_error = (h.pose.yaw - (GARAGE.yaw + math.pi) + math.pi) % (2 * math.pi) - math.pi
    assert abs(math.degrees(heading_error)) < 5


def test_park_refuses_without_a_known_entrance(config):
    h = Harness(node("Park"), config)
    h.writer.garage = GarageEstimate(GARAGE, 0.05, 0.1, "walls")
    assert h.tick() == Status.FAILURE


def test_park_refuses_a_way_in_with_an_obstacle_on_it(config):
    """An obstacle 12 cm beside the axis, just in front of the gate: the robot would touch
    it whichever way it steers into the garage, and beside the gate it is out of view."""
    from franklin_bt.testing import with_map

    x, y = staging(config)
    h = Harness(node("Park"), config, Pose2D(x, y, GARAGE.yaw + math.pi))
    h.writer.garage = GATE
    ox, oy = GARAGE.transform(default_shape().outer_depth / 2 + 0.1, 0.12)
    with_map(h, [("red", ox, oy)])
    assert h.tick() == Status.FAILURE
    assert h.command == (0.0, 0.0)
    assert h.writer.failure_reason == "an obstacle stands on the way into the garage"


def test_park_passes_an_obstacle_clear_of_its_way_in(config):
    from franklin_bt.testing import with_map

    x, y = staging(config)
    h = Harness(node("Park"), config, Pose2D(x, y, GARAGE.yaw + math.pi))
    h.writer.garage = GATE
    ox, oy = GARAGE.transform(default_shape().outer_depth / 2 + 0.1, 0.25)
    with_map(h, [("red", ox, oy)])
    for _ in range(800):
        status = h.tick()
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS


def test_park_joins_the_axis_ahead_and_leaves_an_obstacle_behind_the_staging_point(config):
    """Seed 11 #23 + bumper glitch: an obstacle stood on the axis 20.5 cm behind the
    staging point (the robot there would be 1.5 mm from touching it), and VerifyEntrance
    left the robot 6 cm past that point. Park joined the axis at its nearest sample, the
    staging point behind the robot, and refused the way in for the obstacle near it."""
    from franklin_bt.testing import with_map

    shape = default_shape()
    stage = shape.outer_depth / 2 + config.goals.staging_distance
    ox, oy = GARAGE.transform(stage + 0.205, 0.0)
    x, y = GARAGE.transform(stage - 0.06, 0.0)
    h = Harness(node("Park"), config, Pose2D(x, y, GARAGE.yaw + math.pi))
    h.writer.garage = GATE
    with_map(h, [("blue", ox, oy)])
    assert h.tick() == Status.RUNNING
    path = h.writer.path
    along = [GARAGE.inverse_transform(px, py)[0] for px, py in path]
    assert max(along) <= stage - 0.06 + 1e-9  # never back toward the staging point
    for _ in range(800):
        status = h.tick()
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
