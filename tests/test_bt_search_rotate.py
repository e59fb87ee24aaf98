"""SearchRotate on a scripted robot."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import Harness, node, seen
from tests.scene_garage_ahead import garage_view


def test_search_rotate_turns_in_steps_until_the_garage_is_seen(config):
    h = Harness(node("SearchRotate", {"step": 20.0}), config, Pose2D(0, 0, math.pi / 2),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert garage_view(h.pose).garage_seen
    assert all(c <= 1e-9 for c in [h.command[0]])  # never drives forward
    turned = math.degrees((math.pi / 2 - h.pose.yaw) % (2 * math.pi))
    assert 100 <= turned <= 150  # the garage is 117 deg to the right; 20 deg steps reach it


def test_search_rotate_fails_after_its_steps(config):
    h = Harness(node("SearchRotate", {"step": 30.0, "max_steps": 3}), config,
                view=lambda p: seen(garage=False))
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message == "garage not found"
    assert abs(math.degrees(h.pose.yaw) - 90.0) < 3.0  # three 30 deg steps


def test_search_rotate_does_not_move_when_already_looking(config):
    h = Harness(node("SearchRotate"), config, Pose2D(0, 0, math.atan2(-1, 2)),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert abs(h.pose.yaw - math.atan2(-1, 2)) < 1e-9


def test_halting_mid_turn_leaves_the_base_stopped(config):
    h = Harness(node("SearchRotate"), config, view=lambda p: seen(garage=False))
    h.tick(6)
    assert h.command[1] != 0.0
    h.halt()
    assert h.command == (0.0, 0.0) and h.behaviour.status == Status.INVALID
