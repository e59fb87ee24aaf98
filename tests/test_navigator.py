"""The navigator on its own: plan, follow, replan, fail with a reason; an ideal robot
integrates its commands."""

from __future__ import annotations

import math

import numpy as np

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
    """A ring of obstacles 0.5 m round the goal, 20 cm apart: free inside, no way in, and
    outside the ring farther than `mapping.goal_search` from the goal."""
    world_map = WorldMap(config)
    ring = [(2.0 + 0.5 * math.cos(a / 16 * math.tau), 0.5 * math.sin(a / 16 * math.tau))
            for a in range(16)]
    world_map.obstacles = [Landmark("blue", x, y) for x, y in ring]
    nav = navigator(config)
    nav.set_goal((2.0, 0.0))
    _, status = drive(nav, world_map, Pose2D(0.0, 0.0, 0.0), steps=5)
    assert status.failure == "goal unreachable"  # nor any cell the robot reaches near it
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


def wall(world_map, x: float, y0: float, y1: float) -> None:
    """A wall of no colour along x, in the obstacle layer, cell by cell."""
    for y in np.arange(y0, y1, world_map.layer.res):
        world_map.add_hazard(x, float(y))


def test_it_drives_round_a_wall_the_depth_layer_holds(config):
    world_map = WorldMap(config)
    wall(world_map, 1.0, -0.5, 0.6)
    nav = navigator(config)
    nav.set_goal((2.0, 0.0))
    poses, status = drive(nav, world_map, Pose2D(0.0, 0.0, 0.0))
    assert status.arrived
    keep = config.robot.radius + config.mapping.obstacle_margin - world_map.layer.res
    cells = world_map.layer.occupied_points()
    assert min(np.min(np.hypot(cells[:, 0] - p.x, cells[:, 1] - p.y)) for p in poses) >= keep


def test_a_wall_seen_across_the_path_replans_at_once(config):
    world_map = WorldMap(config)
    nav = navigator(config)
    nav.set_goal((2.0, 0.0))
    pose = Pose2D(0.0, 0.0, 0.0)
    nav.step(pose, 0.0, world_map, None)
    assert np.all(np.abs(nav.path[:, 1]) < 1e-6)  # straight at the goal
    wall(world_map, 1.0, -0.3, 0.3)
    nav.step(pose, 0.1, world_map, None)  # well inside the replan period
    assert np.max(np.abs(nav.path[:, 1])) > 0.3  # round the wall's end


def test_a_goal_in_a_pocket_moves_to_the_nearest_cell_the_robot_reaches(config):
    """The goal stands in a free pocket walled off from the robot: the nearest free cell
    is in the pocket, the goal moves out of it to where the robot can go."""
    world_map = WorldMap(config)
    res = world_map.layer.res
    for y in np.arange(-0.35, 0.35 + res, res):
        world_map.add_hazard(1.6, float(y))  # a box of walls round the goal
        world_map.add_hazard(2.2, float(y))
    for x in np.arange(1.6, 2.2 + res, res):
        world_map.add_hazard(float(x), 0.35)
        world_map.add_hazard(float(x), -0.35)
    nav = navigator(config)
    nav.set_goal((1.9, 0.0))  # inside the pocket, free there
    poses, status = drive(nav, world_map, Pose2D(0.0, 0.0, 0.0))
    assert status.arrived
    assert poses[-1].x < 1.6 and math.hypot(poses[-1].x - 1.9, poses[-1].y) <= \
        config.mapping.goal_search


def _mover_on(world_map, x, y, t):
    """A mover's cell in the map's depth layer at (x, y), last hit at t (as rule 5 of the
    obstacle layer tags a person who walked in)."""
    layer = world_map.layer
    i, j, _ = layer._cells(np.array([[x, y]]))
    layer.evidence[i, j], layer.mover[i, j], layer.hits[i, j] = 1, 1, 1
    layer.hit_x[i, j], layer.hit_y[i, j], layer.hit_time[i, j] = x, y, t
    layer._movers = np.union1d(layer._movers, i * layer.evidence.shape[0] + j)
    layer.version += 1
    return i, j


def _driving_straight(config):
    """Rule 5 on, a navigator driving from the origin to (2, 0) over an empty map."""
    config = config.with_values({"obstacle_layer.forget_movers": True})
    world_map, nav = WorldMap(config), navigator(config)
    nav.set_goal((2.0, 0.0))
    start = Pose2D(0.0, 0.0, 0.0)
    assert nav.step(start, 0.0, world_map, None).command.linear > 0.0
    return config, world_map, nav, start


def test_a_path_blocked_by_a_mover_only_is_waited_for_then_planned_round(config):
    config, world_map, nav, start = _driving_straight(config)
    wait = config.behaviours.mover_wait
    _mover_on(world_map, 1.0, 0.0, 0.0)
    for t in (0.1, 0.1 + wait - 0.05):
        status = nav.step(start, t, world_map, None)
        assert status.waiting and (status.command.linear, status.command.angular) == (0.0, 0.0)
    status = nav.step(start, 0.1 + wait + 0.05, world_map, None)
    assert not status.waiting
    gaps = np.hypot(nav.path[:, 0] - 1.0, nav.path[:, 1])
    m = config.mapping
    assert gaps.min() >= config.robot.radius + m.obstacle_margin + m.mover_margin - 0.02


def test_a_mover_that_clears_within_the_wait_leaves_the_path_as_it_was(config):
    _, world_map, nav, start = _driving_straight(config)
    planned = nav.path
    i, j = _mover_on(world_map, 1.0, 0.0, 0.0)
    assert nav.step(start, 0.1, world_map, None).waiting
    world_map.layer.evidence[i, j] = 0  # seen through: they walked on
    world_map.layer.version += 1
    status = nav.step(start, 0.2, world_map, None)
    assert not status.waiting and status.command.linear > 0.0 and nav.path is planned


def test_a_thing_that_stands_across_the_path_is_planned_round_at_once(config):
    config, world_map, nav, start = _driving_straight(config)
    world_map.add_hazard(1.0, 0.0)  # of no mover
    status = nav.step(start, 0.1, world_map, None)
    assert not status.waiting
    reach = config.robot.radius + config.mapping.obstacle_margin
    assert np.hypot(nav.path[:, 0] - 1.0, nav.path[:, 1]).min() >= reach - 0.02
