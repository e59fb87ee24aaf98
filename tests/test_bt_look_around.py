"""LookAround turns a full circle in steps, looking after each."""

from __future__ import annotations

import itertools
import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.testing import Harness, node, seen


def test_look_around_turns_once_round_and_looks_at_every_step(config):
    headings = []

    def view(pose):
        headings.append(pose.yaw)
        return seen(garage=False)

    h = Harness(node("LookAround", {"step": 90.0}), config, Pose2D(0, 0, 0.3), view=view)
    assert h.run() == Status.SUCCESS
    assert abs(wrap_angle(h.pose.yaw - 0.3)) < math.radians(3)
    turned = sum(abs(wrap_angle(b - a)) for a, b in itertools.pairwise(headings))
    assert math.radians(350) < turned < math.radians(380)
