"""Contacts: the robot stops against what it hits, bumpers fire by side, contacts are logged."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.interface import BUMPER_CENTRE, BUMPER_LEFT, BUMPER_RIGHT, PRESSED, RELEASED
from franklin_bt.robot.sim.world import parse_world_text
from franklin_bt.testing import NOISELESS


def arena(obstacle_xy=None, robot_yaw=0.0, garage="[3, 3, 0]", room=None):
    text = f"version: 1\nrobot: {{pose: [0, 0, {robot_yaw}]}}\ngarage: {{pose: {garage}}}\n"
    if obstacle_xy is not None:
        text += f"obstacles:\n  - {{position: [{obstacle_xy[0]}, {obstacle_xy[1]}], colour: red}}\n"
    if room:
        text += f"room: {{size: {room}, centre: [0, 0]}}\n"
    return text + NOISELESS


def drive_until(sim, linear, seconds, angular=0.0):
    gaps = []
    for _ in range(round(seconds / 0.1)):
        sim.cmd_velocity(linear, angular)
        for _ in range(10):
            sim.step()
            gaps.append(min((t.gap for t in sim.geometry.touches(sim.pose.x, sim.pose.y, 1.0)),
                            default=1.0))
    return gaps


def test_driving_into_an_obstacle_stops_at_contact_and_presses_centre(make_sim, config):
    sim = make_sim(arena((0.8, 0.0)))
    events = []
    sim.register_bumper_event_cb(lambda m: events.append((m.bumper, m.state)))
    gaps = drive_until(sim, 0.3, 5.0)
    assert min(gaps) >= -1e-9  # never inside the obstacle
    expected_x = 0.8 - 0.0265 - config.robot.radius
    assert sim.pose.x == pytest.approx(expected_x, abs=0.002)
    assert events == [(BUMPER_CENTRE, PRESSED)]
    assert [c.object for c in sim.contacts] == ["obstacle"]
    drive_until(sim, -0.2, 1.0)
    assert events[-1] == (BUMPER_CENTRE, RELEASED)


@pytest.mark.parametrize(("side_y", "bumper"), [(0.15, BUMPER_LEFT), (-0.15, BUMPER_RIGHT)])
def test_contact_to_one_side_presses_that_bumper(make_sim, side_y, bumper):
    sim = make_sim(arena((0.6, side_y)))
    events = []
    sim.register_bumper_event_cb(lambda m: events.append((m.bumper, m.state)))
    drive_until(sim, 0.3, 4.0)
    assert events[0] == (bumper, PRESSED)


def test_contact_behind_blocks_but_presses_no_bumper(make_sim):
    sim = make_sim(arena((-0.6, 0.0)))
    events = []
    sim.register_bumper_event_cb(lambda m: events.append(m))
    gaps = drive_until(sim, -0.2, 5.0)
    assert min(gaps) >= -1e-9
    assert events == []
    assert [c.object for c in sim.contacts] == ["obstacle"]


def test_room_wall_and_garage_parts_are_logged_by_kind(make_sim):
    sim = make_sim(arena(room="[2.0, 2.0]", garage="[-0.5, 0.6, 0]").replace(
        "robot: {pose: [0, 0, 0]}", "robot: {pose: [0, -0.5, 0]}"))
    drive_until(sim, 0.3, 5.0)
    assert [c.object for c in sim.contacts] == ["room_wall"]

    # Facing the garage's right side wall from outside: it is a side_wall contact.
    sim = make_sim(arena(garage="[0, 0.6, 0]", robot_yaw=90.0))
    drive_until(sim, 0.2, 4.0)
    assert sim.contacts[0].object == "side_wall"

    # Into the front of the left pillar: a pillar contact.
    sim = make_sim(arena(garage="[0.45, -0.27, 180]"))
    drive_until(sim, 0.2, 4.0)
    assert sim.contacts[0].object == "pillar"


def test_turning_while_touching_is_allowed(make_sim):
    sim = make_sim(arena((0.6, 0.0)))
    drive_until(sim, 0.3, 4.0)
    yaw = sim.pose.yaw
    drive_until(sim, 0.0, 1.0, angular=1.0)
    assert abs(sim.pose.yaw - yaw) > 0.5
    assert math.hypot(sim.pose.x - 0.6, sim.pose.y) >= 0.0265 + 0.177 - 1e-9


def test_a_map_obstacle_away_from_every_cylinder_is_a_phantom(config):
    """The robot believes itself 0.2 m and 90 deg off where it is: the world's cylinders are
    carried into its frame before the map's obstacles are matched to them."""
    from franklin_bt.robot.sim.scoring import off_every_cylinder

    world = parse_world_text("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [3, 0, 0]}\n"
                             "obstacles: [{position: [1.0, 0.5], colour: red}]\n", "w.yaml",
                             config)
    true_pose, believed = Pose2D(0.0, 0.0, 0.0), Pose2D(0.2, 0.0, math.pi / 2)
    cylinder = believed.transform(1.0, 0.5)  # where the robot's map has the real cylinder
    near = (cylinder[0] + 0.05, cylinder[1])
    chair = believed.transform(1.0, -1.5)  # a chair seat taken for one
    assert [off_every_cylinder(world, true_pose, believed, p, 0.1)
            for p in (near, chair, (1.0, 0.5))] == [False, True, True]


def test_a_landmark_is_judged_as_the_odometry_frame_stood_when_it_was_last_seen(config):
    """Placed on its cylinder at t = 1 s; the odometry then drifts 0.3 m: off at the end,
    but no phantom. One placed 0.5 m off its cylinder at that view is one."""
    from franklin_bt.robot.sim.scoring import off_every_cylinder

    world = parse_world_text("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [3, 0, 0]}\n"
                             "obstacles: [{position: [1.0, 0.5], colour: red}]\n", "w.yaml",
                             config)
    true_then, true_at_end = Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0)
    believed_then = Pose2D(0.0, 0.0, 0.0)
    on_cylinder, off_cylinder = (1.0, 0.5), (1.0, 1.0)
    assert not off_every_cylinder(world, true_then, believed_then, on_cylinder, 0.1)
    assert off_every_cylinder(world, true_then, believed_then, off_cylinder, 0.1)
    drifted_end = Pose2D(1.3, 0.0, 0.0)  # the robot believes itself 0.3 m further on
    assert off_every_cylinder(world, true_at_end, drifted_end, on_cylinder, 0.1)


def test_layer_cells_and_halts_are_judged_where_the_robot_was_at_their_view(config):
    """A view at t = 2 s from a robot that believes itself 0.3 m behind where it is: a
    cell it put on the cylinder (in its own frame) is on it; one 0.5 m from everything is
    far; a halt for the cylinder is real, one for nothing is false; reports in views
    next to each other are one halt."""
    from franklin_bt.robot.sim.scoring import DepthTruth, histogram_percentile

    world = parse_world_text("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [3, 0, 0]}\n"
                             "obstacles: [{position: [1.0, 0.5], colour: red}]\n", "w.yaml",
                             config)
    true_then, believed_then = Pose2D(1.0, 0.0, 0.0), Pose2D(0.7, 0.0, 0.0)
    truth = DepthTruth(world, config, lambda t: true_then if t == 2.0 else Pose2D(9, 9, 0),
                       [(2.0, believed_then)], (Pose2D(0, 0, 0), Pose2D(0, 0, 0)))
    on_cylinder = (1.0 - 0.3 - 0.0265, 0.5)  # its face toward the robot, in the belief
    nowhere = (0.7, -1.0)
    counts = truth.layer(np.array([on_cylinder, nowhere]), np.array([1, 1]))
    assert counts[0] == 1 and counts[-1] == 1 and sum(counts) == 2
    assert histogram_percentile(counts, 0.5) == 0.01
    assert truth.halts([(*on_cylinder, 1), (*on_cylinder, 2), (*nowhere, 9)]) == (2, 1)
