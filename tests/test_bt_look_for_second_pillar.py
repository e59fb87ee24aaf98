"""LookForSecondPillar on a scripted robot."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import Harness, node, seen
from tests.scene_garage_ahead import garage_view


def test_look_for_second_pillar_wiggles_until_both_are_in_view(config):
    # Facing so that one pillar is just outside the view's right edge.
    yaw = math.atan2(-0.75, 1.8) + math.radians(24)
    gate = GarageEstimate(Pose2D(2.0, -1.0, math.pi), 0.02, 0.05, "pillars", gate_views=1)
    h = Harness(node("LookForSecondPillar"), config, Pose2D(0, 0, yaw), view=garage_view,
                gate=gate)
    assert len(garage_view(h.pose).pillars) == 1
    assert h.run() == Status.SUCCESS
    assert len(garage_view(h.pose).pillars) == 2
    assert abs(math.degrees(h.pose.yaw - yaw)) <= 2 * config.behaviours.wiggle_step + 2


def test_look_for_second_pillar_gives_up_back_where_it_started(config):
    h = Harness(node("LookForSecondPillar"), config, Pose2D(0, 0, 1.0),
                view=lambda p: seen(pillars=((1.0, 0.0),)))
    assert h.run() == Status.FAILURE
    assert abs(h.pose.yaw - 1.0) < math.radians(3)
