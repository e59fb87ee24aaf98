"""SetApproachGoal: the task's goal rules."""


from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.garage_estimation import GarageEstimate
from franklin_bt.garage_model import default_shape
from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node, seen

GARAGE = Pose2D(2.5, 0.0, math.pi)  # entrance facing the robot at the origin
GATE = GarageEstimate(GARAGE, 0.02, 0.05, "pillars", gate_views=1)


def test_approach_goal_follows_the_task_rules(config):
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    assert h.tick() == Status.SUCCESS
    staging = GARAGE.transform(default_shape().outer_depth / 2 + config.goals.staging_distance, 0)
    assert np.allclose(h.writer.goal, staging)

    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = None
    h.writer.detections = seen(pillars=((2.0, 0.0),))
    assert h.tick() == Status.SUCCESS
    assert np.allclose(h.writer.goal, (2.0 - config.goals.short_of_pillar, 0.0))

    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = None
    h.writer.detections = seen(garage=False)
    assert h.tick() == Status.FAILURE
