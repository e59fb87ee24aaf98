"""TurnToMostYellow on a scripted robot."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import Harness, node, seen
from tests.scene_garage_ahead import garage_view


def test_turn_to_most_yellow_centres_the_garage(config):
    h = Harness(node("TurnToMostYellow"), config, Pose2D(0, 0, math.atan2(-1, 2) + 0.35),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert abs(h.pose.yaw - math.atan2(-1, 2)) < math.radians(config.behaviours.yellow_tolerance)


def test_turn_to_most_yellow_fails_without_yellow(config):
    h = Harness(node("TurnToMostYellow"), config, view=lambda p: seen(garage=False))
    assert h.run() == Status.FAILURE


def test_turn_to_most_yellow_faces_the_garage_where_it_was_last_seen(config):
    """After a wiggle the garage may be out of view: turn back to its remembered heading."""
    last_seen = math.atan2(-1, 2)
    h = Harness(node("TurnToMostYellow"), config, Pose2D(0, 0, last_seen + math.radians(60)),
                view=garage_view)
    h.writer.garage_heading = last_seen
    assert h.run() == Status.SUCCESS
    assert abs(h.pose.yaw - last_seen) < math.radians(config.behaviours.yellow_tolerance)


def test_turn_to_most_yellow_turns_back_once_only(config):
    h = Harness(node("TurnToMostYellow"), config, view=lambda p: seen(garage=False))
    h.writer.garage_heading = math.radians(90)
    assert h.run() == Status.FAILURE
    assert abs(h.pose.yaw - math.radians(90)) < math.radians(3)
    assert h.writer.failure_reason == "no yellow in view"
