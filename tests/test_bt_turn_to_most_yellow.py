"""TurnToMostYellow on a scripted robot."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node, seen
from tests.scene_garage_ahead import garage_view


def test_turn_to_most_yellow_centres_the_garage(config):
    h = Harness(node("TurnToMostYellow"), config, Pose2D(0, 0, math.atan2(-1, 2) + 0.35),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert abs(h.pose.yaw - math.atan2(-1, 2)) < math.radians(config.behaviours.yellow_tolerance)


def test_turn_to_most_yellow_fails_without_yellow(config):
    h = Harness(node("TurnToMostYellow"), config, view=lambda p: seen(garage=False))
    assert h.run() == Status.FAILURE
