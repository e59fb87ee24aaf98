"""SetApproachGoal: the task's goal rules."""


from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from tests.harness import Harness, node, seen, with_map

GARAGE = Pose2D(2.5, 0.0, math.pi)  # entrance facing the robot at the origin
GATE = GarageEstimate(GARAGE, 0.02, 0.05, "pillars", gate_views=1)


def test_approach_goal_follows_the_task_rules(config):
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    with_map(h)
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


FRONT = 2.5 - default_shape().outer_depth / 2  # the entrance plane, x in the world


def test_an_obstacle_at_the_limit_moves_the_staging_point_in_between(config):
    """0.5 m in front of the entrance on the axis: the staging point moves in between the
    obstacle and the gate, and the way in from it keeps the keep-out margin."""
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    obstacle_x = FRONT - 0.5 - 0.0265
    with_map(h, [("red", obstacle_x, 0.0)])
    assert h.tick() == Status.SUCCESS
    gx, gy = h.writer.goal
    assert abs(gy) < 1e-6  # on the axis
    assert obstacle_x < gx < FRONT - config.goals.nearest_staging + 1e-6
    reach = config.robot.radius + 0.0265 + config.mapping.obstacle_margin
    assert gx - obstacle_x >= reach - 0.01


def test_an_obstacle_far_out_leaves_the_staging_point_where_both_pillars_show(config):
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    with_map(h, [("red", FRONT - 1.2, 0.0)])
    assert h.tick() == Status.SUCCESS
    assert np.allclose(h.writer.goal, (FRONT - config.goals.staging_distance, 0.0))


def test_a_garage_walled_in_on_the_map_has_no_way_in(config):
    """Cylinders 0.36 m apart all round the garage, 1.05 m from its centre."""
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    ring = [("blue", 2.5 + 1.05 * math.cos(2 * math.pi * k / 18),
             1.05 * math.sin(2 * math.pi * k / 18)) for k in range(18)]
    with_map(h, ring)
    assert h.tick() == Status.FAILURE
    assert h.writer.failure_reason == "no way into the garage"
    with_map(h, ring[1:])  # one cylinder fewer: a gap to pass through
    assert h.tick() == Status.SUCCESS
