"""SetApproachGoal: the task's goal rules."""


from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import Harness, node, seen, with_map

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


def test_legs_of_no_colour_before_the_gate_move_the_staging_point_in(config):
    """Two chair legs in the depth layer on the axis 0.55 m out: the staging point moves
    in between them and the gate, as for a cylinder."""
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    world_map = with_map(h)
    legs_x = FRONT - 0.55
    for y in (-0.02, 0.02):
        world_map.add_hazard(legs_x, y)
    assert h.tick() == Status.SUCCESS
    gx, gy = h.writer.goal
    assert abs(gy) < 1e-6 and legs_x < gx <= FRONT - config.goals.nearest_staging + 1e-6
    assert gx - legs_x >= config.robot.radius + config.mapping.obstacle_margin - 0.01


def test_a_room_wall_close_before_the_gate_leaves_a_staging_point_close_in(config):
    """A wall 0.55 m before the gate, room for the robot to come along it with 6 cm to
    spare: the staging point stands between, clear of the wall."""
    h = Harness(node("SetApproachGoal"), config)
    h.writer.garage = GATE
    world_map = with_map(h)
    wall_x = FRONT - 0.55
    for y in np.arange(-1.5, 1.5, world_map.layer.res):
        world_map.add_hazard(wall_x, float(y))
    h.writer.pose = Pose2D(FRONT - 0.3, 0.8, 0.0)  # beside the gate, along the wall
    assert h.tick() == Status.SUCCESS
    gx, _ = h.writer.goal
    assert gx - wall_x >= config.robot.radius + config.mapping.obstacle_margin - 0.01
    assert FRONT - gx < config.goals.staging_distance  # moved in from where it would be


def test_a_garage_seen_but_not_placed_takes_the_newest_frame_that_placed_it(config):
    """An obstacle's occlusion shadow can cover the narrow view of the garage between two
    obstacles for as long as the robot stands: the frames of the turn before placed it."""
    from franklin_bt.skills.perception import Placement

    memory = config.behaviours.placement_memory
    nearest = np.array([[2.0, 0.5], [2.2, 0.6]])  # odometry frame
    for age, expected in ((memory - 0.5, Status.SUCCESS), (memory + 0.5, Status.FAILURE)):
        h = Harness(node("SetApproachGoal"), config)
        h.writer.garage = None
        h.writer.detections = seen(garage=True)  # yellow in view, nothing placed
        h.clock.t = 100.0
        h.writer.placement = Placement([], nearest, 100.0 - age)
        assert h.tick() == expected
        if expected == Status.SUCCESS:
            short = 2.0 - config.goals.short_of_garage * 2.0 / math.hypot(2.0, 0.5)
            assert np.allclose(h.writer.goal, (short, short * 0.25), atol=1e-6)
        else:
            assert h.read("failure_reason") == "no garage in view to approach"
