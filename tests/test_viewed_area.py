"""The viewed area: what the camera has looked at, and where the robot must look first."""

from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.viewed_area import ViewedArea
from franklin_bt.testing import Harness, node, with_map

ORIGIN = Pose2D(0.0, 0.0, 0.0)


def straight_path(heading_deg: float, length: float = 1.5) -> np.ndarray:
    a = math.radians(heading_deg)
    s = np.linspace(0.0, length, int(length / 0.01) + 1)
    return np.column_stack((s * math.cos(a), s * math.sin(a)))


def test_a_view_covers_the_wedge_ahead_and_nothing_beside(config):
    area = ViewedArea(config)
    area.add_view(ORIGIN)
    assert area.is_viewed(1.0, 0.0) and area.is_viewed(1.0, 0.4)  # 22 deg off the axis
    assert not area.is_viewed(1.0, 0.7)  # 35 deg: outside the 55 deg view
    assert not area.is_viewed(0.0, 0.5) and not area.is_viewed(-0.5, 0.0)
    assert not area.is_viewed(2.5, 0.0)  # beyond view_far
    assert area.is_viewed(0.0, 0.2)  # the robot's own disc
    assert area.is_viewed(50.0, 0.0)  # outside the grid: never asked to look there


def test_an_obstacle_shadows_the_ground_behind_it(config):
    area = ViewedArea(config)
    area.add_view(ORIGIN, obstacles=[(0.8, 0.0)])
    assert not area.is_viewed(1.4, 0.0)
    assert area.is_viewed(1.4, 0.2) and area.is_viewed(0.6, 0.0)


def test_ground_seen_on_the_way_needs_no_look_but_a_turn_to_the_side_does(config):
    area = ViewedArea(config)
    for x in np.arange(-0.8, 0.01, 0.05):  # driven up to the origin along +x
        area.add_view(Pose2D(float(x), 0.0, 0.0))
    assert area.first_unviewed(straight_path(0.0), ORIGIN) is None
    target = area.first_unviewed(straight_path(60.0), ORIGIN)
    assert target is not None
    bearing = math.degrees(math.atan2(target[1], target[0]))
    assert 20.0 < bearing < 110.0  # beside the robot, on the path's side
    assert math.hypot(*target) < config.mapping.view_lookahead + 0.3


def test_from_rest_the_corridor_edges_just_ahead_are_unseen(config):
    """They enter the view only about 0.56 m ahead (view_lookahead's reason)."""
    area = ViewedArea(config)
    area.add_view(ORIGIN)
    target = area.first_unviewed(straight_path(0.0), ORIGIN)
    assert target is not None
    assert 0.1 < abs(target[1]) < 0.25 and 0.0 < target[0] < 0.56


def test_a_look_marks_its_wedge_but_the_shadows_and_asks_no_second_look_at_them(config):
    """What a look at rest cannot place because it is too near it never will, so that
    counts as viewed; behind an obstacle another may stand (one stood hidden behind a
    nearer one at the start and the robot later drove into it), so that stays unviewed
    until a view from elsewhere shows it, without a second look asked for from here."""
    area = ViewedArea(config)
    area.add_view(ORIGIN, obstacles=[(0.8, 0.0)])
    assert not area.is_viewed(1.4, 0.0) and not area.is_viewed(0.1, 0.25)
    area.add_look(ORIGIN)
    assert area.is_viewed(0.15, 0.05)  # too near for depth, but looked at
    assert not area.is_viewed(1.4, 0.0)  # in the shadow
    path = np.array([[0.9 + 0.02 * k, 0.0] for k in range(40)])
    assert area.first_unviewed(path, ORIGIN) is None  # looked at from here already
    assert area.first_unviewed(path, Pose2D(0.0, -0.3, 0.0)) is not None  # moved: look
    area.add_view(Pose2D(0.6, 0.4, -0.6))  # from the side: nothing in the way
    assert area.is_viewed(1.4, 0.0)


def test_go_to_goal_looks_beside_the_robot_before_driving_to_the_side(config):
    """The start of the held-out seed 12 failures: a path at 45 deg to the heading, whose
    near side the camera cannot see. The robot turns to look before it moves."""
    h = Harness(node("GoToGoal"), config)
    m = with_map(h)
    h.writer.garage = None
    h.writer.goal = (0.7, 0.7)  # 45 deg to the left
    moved_at, headings = None, []
    for k in range(400):
        status = h.tick()
        headings.append(math.degrees(h.pose.yaw))
        if moved_at is None and math.hypot(h.pose.x, h.pose.y) > 0.01:
            moved_at = k
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
    assert moved_at is not None and max(headings[:moved_at]) > 40.0  # turned before moving
    assert h.behaviour.nav.looks >= 1
    path = h.writer.path
    start = Pose2D(0.0, 0.0, 0.0)
    assert m.viewed.first_unviewed(path, start) is None


def test_looking_can_be_turned_off_in_the_tree(config):
    h = Harness(node("GoToGoal", {"look": False}), config)
    with_map(h)
    h.writer.garage = None
    h.writer.goal = (0.7, 0.7)
    moved_at_heading = None
    for _ in range(30):
        h.tick()
        if moved_at_heading is None and math.hypot(h.pose.x, h.pose.y) > 0.01:
            moved_at_heading = math.degrees(h.pose.yaw)
    assert h.behaviour.nav.looks == 0
    assert moved_at_heading is not None and moved_at_heading < 40.0  # drove off turning


def test_looks_are_bounded(config):
    """Ground that never becomes viewed (a camera that sees nothing) costs at most
    look_limit looks, then the robot drives on under the emergency stop's watch."""
    h = Harness(node("GoToGoal"), config)
    m = with_map(h)
    h.writer.garage = None
    h.writer.goal = (-1.0, 0.0)  # behind the robot
    m.viewed.add_look = lambda pose: None  # looks that mark nothing
    m.viewed.add_view = lambda pose, obstacles=(): setattr(m.viewed, "views",
                                                           m.viewed.views + 1)
    assert h.run(max_ticks=1500) == Status.SUCCESS
    assert h.behaviour.nav.looks == config.behaviours.look_limit
