"""The navigator on its own: plan, follow, replan, fail with a reason; an ideal robot
integrates its commands."""

from __future__ import annotations

import math

from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.mapping import Landmark, WorldMap
from franklin_bt.skills.navigator import Navigator

DT = 0.1


def drive(navigator, world_map, pose, garage=None, steps=600):
    """Ticks the navigator until it arrives or fails; the poses driven and the status."""
    poses, t = [pose], 0.0
    for _ in range(steps):
        status = navigator.step(pose, t, world_map, garage)
        if status.arrived or status.failure:
            return poses, status
        c = status.command
        yaw = pose.yaw + c.angular * DT
        pose = Pose2D(pose.x + c.linear * DT * math.cos(yaw),
                      pose.y + c.linear * DT * math.sin(yaw), wrap_angle(yaw))
        poses.append(pose)
        t += DT
    return poses, status


def navigator(config, **kwargs):
    b = config.behaviours
    return Navigator(config, b.arrival_tolerance, b.replan_period, look=False, **kwargs)


def test_it_drives_to_the_goal_round_an_obstacle_on_the_straight_line(config):
    world_map = WorldMap(config)
    world_map.obstacles = [Landmark("red", 1.0, 0.0)]
    nav = navigator(config)
    nav.set_goal((2.0, 0.0))
    poses, status = drive(nav, world_map, Pose2D(0.0, 0.0, 0.0))
    assert status.arrived and not status.failure
    end = poses[-1]
    assert math.hypot(end.x - 2.0, end.y) <= config.behaviours.arrival_tolerance
    nearest = min(math.hypot(p.x - 1.0, p.y) for p in poses)
    assert nearest >= config.robot.radius + config.perception.obstacle_radius


def test_a_goal_walled_in_is_a_failure_with_its_reason(config):
    """A ring of obstacles 0.5 m round the goal, 20 cm apart: free inside, no way in."""
    world_map = WorldMap(config)
    ring = [(2.0 + 0.5 * math.cos(a / 16 * math.tau), 0.5 * math.sin(a / 16 * math.tau))
            for a in range(16)]
    world_map.obstacles = [Landmark("blue", x, y) for x, y in ring]
    nav = navigator(config)
    nav.set_goal((2.0, 0.0))
    _, status = drive(nav, world_map, Pose2D(0.0, 0.0, 0.0), steps=5)
    assert status.failure == "no path"
    assert (status.command.linear, status.command.angular) == (0.0, 0.0)


def test_it_plans_again_when_the_garage_estimate_moves_beyond_the_threshold(config):
    world_map = WorldMap(config)
    nav = navigator(config)
    nav.set_goal((1.5, 0.0))
    garage = GarageEstimate(Pose2D(3.0, 1.0, 0.0), 0.01, 0.01, "pillars", 1, 1)
    pose = Pose2D(0.0, 0.0, 0.0)
    nav.step(pose, 0.0, world_map, garage)
    planned = nav._planned_at
    moved = config.behaviours.replan_garage_moved
    near = GarageEstimate(Pose2D(3.0 + 0.5 * moved, 1.0, 0.0), 0.01, 0.01, "pillars", 1, 1)
    nav.step(pose, 0.1, world_map, near)
    assert nav._planned_at == planned  # a small move: the plan stands
    far = GarageEstimate(Pose2D(3.0 + 2.0 * moved, 1.0, 0.0), 0.01, 0.01, "pillars", 1, 1)
    nav.step(pose, 0.2, world_map, far)
    assert nav._planned_at == 0.2
