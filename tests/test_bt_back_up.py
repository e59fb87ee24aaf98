"""BackUp reverses straight by its distance, unless the map knows something behind."""

from __future__ import annotations

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import Harness, node, with_map


def test_back_up_reverses_by_its_distance(config):
    h = Harness(node("BackUp", {"distance": 0.1}), config, Pose2D(1.0, 0.0, 0.0))
    h.writer.map = None
    assert h.run() == Status.SUCCESS
    assert 0.09 <= 1.0 - h.pose.x <= 0.12 and abs(h.pose.y) < 1e-9


def test_back_up_does_not_reverse_into_a_known_obstacle(config):
    h = Harness(node("BackUp", {"distance": 0.1}), config, Pose2D(0.0, 0.0, 0.0))
    with_map(h, [("green", -0.35, 0.05)])
    assert h.run() == Status.SUCCESS
    assert h.pose.x == 0.0
    assert "obstacle behind" in h.behaviour.feedback_message
