"""SetApproachGoal, GoToGoal and DriveAroundGarage on a scripted robot over a real map."""

from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.garage_estimation import GarageEstimate
from franklin_bt.garage_model import default_shape
from franklin_bt.geometry import Pose2D
from franklin_bt.mapping import Landmark, WorldMap
from tests.harness import Harness, node, pillars_in_view, seen

GARAGE = Pose2D(2.5, 0.0, math.pi)  # entrance facing the robot at the origin
GATE = GarageEstimate(GARAGE, 0.02, 0.05, "pillars", gate_views=1)


def with_map(h, obstacles=()):
    m = WorldMap(h.config)
    m.obstacles = [Landmark(c, x, y) for c, x, y in obstacles]
    h.writer.map = m
    return m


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
    assert math.hypot(h.pose.x - 2.0, h.pose.y) <= config.behaviours.goal_tolerance
    assert closest >= config.robot.radius + 0.0265  # never touched it
    assert h.command == (0.0, 0.0)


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
    ring = [("red", 2.0 + 0.3 * math.cos(a), 0.3 * math.sin(a))
            for a in np.linspace(0, 2 * math.pi, 12, endpoint=False)]
    with_map(h, ring)
    h.writer.garage = None
    h.writer.goal = (2.0, 0.0)
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message in ("no path", "goal unreachable")


def test_drive_around_garage_reaches_the_entrance_side(config):
    pillars = default_shape().pillar_centres(GARAGE)

    def view(pose):  # the garage's walls hide the pillars unless seen from the front
        in_front = GARAGE.inverse_transform(pose.x, pose.y)[0] > default_shape().outer_depth / 2
        return seen(pillars=tuple(pillars_in_view(pose, list(pillars))) if in_front else ())

    start = Pose2D(2.5 + 1.0, 0.2, math.pi)  # behind the garage, looking at its back
    h = Harness(node("DriveAroundGarage"), config, start, view=view, gate=GATE)
    with_map(h)
    h.writer.garage = GarageEstimate(Pose2D(2.5, 0.0, 0.0), 0.05, 0.1, "wall")  # entrance
    # unknown: the one-wall guess has it facing away
    status = h.run(max_ticks=2000)
    assert status == Status.SUCCESS
    assert len(view(h.pose).pillars) == 2
    assert h.pose.x < 2.5  # went round to the entrance side
