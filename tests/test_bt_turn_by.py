"""TurnBy on a scripted robot."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import Harness, node


def test_turn_by_turns_the_angle_then_succeeds(config):
    h = Harness(node("TurnBy", {"angle": -90.0}), config, Pose2D(0, 0, 0.5))
    assert h.tick() == Status.RUNNING and h.command[1] < 0 and h.command[0] == 0.0
    assert h.run() == Status.SUCCESS
    assert abs(math.degrees(h.pose.yaw - 0.5) + 90) <= config.control.turn_tolerance + 0.5
    assert h.command == (0.0, 0.0)
