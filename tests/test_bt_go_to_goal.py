"""GoToGoal on a scripted robot over a real map."""


from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.skills.mapping import Landmark
from franklin_bt.testing import Harness, node, with_map


def test_go_to_goal_drives_around_remembered_obstacles(config):
    h = Harness(node("GoToGoal"), config)
    with_map(h, [("red", 1.0, 0.0)])
    h.writer.garage = None
    h.writer.goal = (2.0, 0.0)
    closest = math.inf
    for _ in range(400):
        status = h.tick()
        closest = min(closest, math.hypot(h.pose.x - 1.0, h.pose.y))
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
    assert math.hypot(h.pose.x - 2.0, h.pose.y) <= config.behaviours.arrival_tolerance
    assert closest >= config.robot.radius + 0.0265  # never touched it
    assert h.command == (0.0, 0.0)


def test_deep_inside_a_keep_out_disc_the_robot_first_drives_straight_out(config):
    """Seed 11 #17 + slip: the map, put right at last, had the robot 21 cm (centre to
    centre) from an obstacle, 6 mm from touching and 4 cm inside its keep-out disc. The
    path starts at the free cell nearest the robot, but the follower aims 7 points on and
    drove forward, turning, toward the obstacle and clipped it. The robot must leave the
    disc on the straight way out first, never nearer to the obstacle than it started (the
    follower alone comes 1.6 mm nearer here, with no wheel noise)."""
    bearing = math.radians(-5.0)
    ox, oy = 0.21 * math.cos(bearing), 0.21 * math.sin(bearing)
    h = Harness(node("GoToGoal", {"look": False}), config)
    with_map(h, [("red", ox, oy)])
    h.writer.garage = None
    h.writer.goal = (1.0, 0.3)
    distances = []
    for _ in range(400):
        status = h.tick()
        distances.append(math.hypot(h.pose.x - ox, h.pose.y - oy))
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
    reach = config.robot.radius + 0.0265 + config.mapping.obstacle_margin
    out = next(k for k, d in enumerate(distances) if d >= reach - config.behaviours.escape_depth)
    assert min(distances[:out + 1]) >= 0.21 - 1e-4
    assert min(distances) > config.robot.radius + 0.0265


def test_go_to_goal_replans_when_the_map_changes(config):
    h = Harness(node("GoToGoal"), config)
    m = with_map(h)
    h.writer.garage = None
    h.writer.goal = (2.5, 0.0)
    h.tick(5)
    first = h.writer.path.copy()
    m.obstacles.append(Landmark("blue", 1.5, 0.0))
    m.version += 1
    h.tick()
    second = h.writer.path
    assert not np.array_equal(first, second)
    d = np.hypot(second[:, 0] - 1.5, second[:, 1])
    assert d.min() > config.robot.radius + 0.0265


def test_go_to_goal_fails_with_no_path(config):
    h = Harness(node("GoToGoal"), config)
    # Closed, and no cell outside it within mapping.goal_search of the goal.
    ring = [("red", 2.0 + 0.45 * math.cos(a), 0.45 * math.sin(a))
            for a in np.linspace(0, 2 * math.pi, 12, endpoint=False)]
    with_map(h, ring)
    h.writer.garage = None
    h.writer.goal = (2.0, 0.0)
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message == "goal unreachable"


def test_an_uncertain_garage_is_passed_farther_off(config):
    """Past a garage known from its walls alone (spread 7.5 cm) the path keeps that much
    more clearance than past one the gate has placed (1 cm)."""
    from franklin_bt.core.garage_model import default_shape
    from franklin_bt.core.geometry import Pose2D
    from franklin_bt.skills.garage_estimation import GarageEstimate

    garage = Pose2D(1.2, 0.45, 0.0)
    footprint = default_shape().footprint(garage)
    clearance = {}
    for sigma, gate_views in ((0.01, 1), (0.075, 0)):
        h = Harness(node("GoToGoal"), config)
        with_map(h)
        h.writer.garage = GarageEstimate(garage, sigma, math.radians(4), "fused",
                                         gate_views=gate_views)
        h.writer.goal = (2.4, 0.0)
        h.tick()
        clearance[sigma] = min(footprint.distance(x, y) for x, y in h.writer.path)
    margin = config.mapping.garage_margin + config.robot.radius
    assert clearance[0.01] >= margin + 0.01 - 0.015
    assert clearance[0.075] >= margin + 0.075 - 0.015
    assert clearance[0.075] > clearance[0.01] + 0.04
