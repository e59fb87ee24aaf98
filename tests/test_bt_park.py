"""Park on a scripted robot."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.garage_estimation import GarageEstimate
from franklin_bt.garage_model import default_shape
from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node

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
