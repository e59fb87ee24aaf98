"""Faults injected by a world file's `faults:` section (docs/world-faults.md)."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from franklin_bt.robot.sim.world import parse_world_text, world_to_dict
from franklin_bt.testing import NOISELESS

BASE = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [2.0, 0.0, 180]}
""" + NOISELESS


def sim_with(make_sim, faults: str):
    return make_sim(BASE + "faults:\n" + faults)


def test_camera_drop_gives_no_new_frame_while_it_lasts(make_sim):
    sim = sim_with(make_sim, "  - {kind: camera_drop, at: 1.0, duration: 1.0}\n")
    sim.advance(0.95)
    before = sim.get_rgb_image()
    sim.advance(0.5)
    assert sim.get_rgb_image() is before
    sim.advance(1.0)
    assert sim.get_rgb_image() is not before


def test_camera_freeze_sends_new_frames_with_the_old_picture(make_sim):
    sim = sim_with(make_sim, "  - {kind: camera_freeze, at: 1.0, duration: 1.0}\n")
    sim.advance(1.05)
    frozen = sim.get_rgb_image()
    sim.advance(0.2)
    later = sim.get_rgb_image()
    assert later is not frozen and np.array_equal(later, frozen)
    sim.advance(1.0)
    assert not np.array_equal(sim.get_rgb_image(), frozen)


def test_depth_holes_blank_the_given_share_of_the_cloud(make_sim):
    sim = sim_with(make_sim, "  - {kind: depth_holes, at: 0.5, duration: 1.0, fraction: 0.6}\n")
    sim.advance(0.3)
    before = np.isnan(sim.get_point_cloud()[..., 2]).mean()  # the sky has no depth
    sim.advance(0.5)
    after = np.isnan(sim.get_point_cloud()[..., 2]).mean()
    assert after == pytest.approx(before + 0.6 * (1 - before), abs=0.02)


def test_lighting_scales_the_picture(make_sim):
    sim = sim_with(make_sim, "  - {kind: lighting, at: 0.5, duration: 1.0, brightness: 0.5}\n")
    sim.advance(0.3)
    before = cv2.cvtColor(sim.get_rgb_image(), cv2.COLOR_BGR2HSV)[..., 2].mean()
    sim.advance(0.5)
    after = cv2.cvtColor(sim.get_rgb_image(), cv2.COLOR_BGR2HSV)[..., 2].mean()
    assert after == pytest.approx(0.5 * before, rel=0.05)


def drive(sim, linear, angular, seconds):
    for _ in range(round(seconds / 0.1)):
        sim.cmd_velocity(linear, angular)
        sim.advance(0.1)


def test_odometry_slip_reports_more_distance_than_driven(make_sim):
    sim = sim_with(make_sim, "  - {kind: odometry_slip, at: 0.0, duration: 10, factor: 1.5}\n")
    drive(sim, 0.2, 0.0, 3.0)
    assert sim.get_odometry()[0] == pytest.approx(1.5 * sim.pose.x, rel=0.02)


def test_odometry_jump_moves_the_reading_not_the_robot(make_sim):
    sim = sim_with(make_sim, "  - {kind: odometry_jump, at: 0.5, offset: [0.05, -0.02, 3]}\n")
    sim.advance(1.0)
    assert sim.get_odometry() == pytest.approx([0.05, -0.02, math.radians(3)], abs=1e-9)
    assert (sim.pose.x, sim.pose.y) == (0.0, 0.0)


def test_push_moves_the_robot_not_the_reading(make_sim):
    sim = sim_with(make_sim, "  - {kind: push, at: 0.5, offset: [0.0, 0.04, 5]}\n")
    sim.advance(1.0)
    assert (sim.pose.x, sim.pose.y) == pytest.approx((0.0, 0.04))
    assert sim.pose.yaw == pytest.approx(math.radians(5))
    assert sim.get_odometry() == pytest.approx([0, 0, 0])


def test_an_obstacle_appears_where_the_robot_comes_near(make_sim):
    sim = sim_with(make_sim, "  - {kind: obstacle, near: [0.5, 0, 0.2], position: [0.9, 0],"
                   " colour: green}\n")
    drive(sim, 0.2, 0.0, 1.0)
    assert len(sim.world.obstacles) == 0
    drive(sim, 0.2, 0.0, 0.6)
    assert [(o.x, o.y, o.colour) for o in sim.world.obstacles] == [(0.9, 0.0, "green")]
    sim.advance(0.1)
    hsv = cv2.cvtColor(sim.get_rgb_image(), cv2.COLOR_BGR2HSV)
    assert cv2.inRange(hsv, (45, 85, 75), (80, 255, 255)).sum() / 255 > 2000  # in view
    drive(sim, 0.2, 0.0, 3.0)
    assert [c.object for c in sim.contacts] == ["obstacle"]  # and solid


def test_bumper_glitch_presses_and_releases_without_contact(make_sim):
    sim = sim_with(make_sim, "  - {kind: bumper_glitch, at: 0.5, bumper: 2, duration: 0.2}\n")
    events = []
    sim.register_bumper_event_cb(lambda e: events.append((round(sim.time, 2), e.bumper,
                                                          e.state)))
    sim.advance(1.0)
    assert events == [(0.5, 2, 1), (0.7, 2, 0)]
    assert sim.contacts == []


def test_faults_survive_writing_and_reading_the_world():
    text = BASE + "faults:\n  - {kind: push, at: 2, offset: [0, 0.03, 4]}\n" \
        "  - {kind: obstacle, near: [1, 0, 0.5], ahead: 0.5, colour: blue}\n"
    world = parse_world_text(text)
    again = parse_world_text(__import__("yaml").safe_dump(world_to_dict(world)))
    assert again.faults == world.faults


def test_an_obstacle_in_view_waits_until_its_place_is_in_the_camera_view(make_sim):
    """`in_view`: in reach but beside the robot (90 deg, its blind spot) it does not
    appear; once the robot has turned to face it, it does."""
    sim = sim_with(make_sim, "  - {kind: obstacle, near: [0, 0, 1.0], position: [0, 0.6],"
                   " colour: blue, in_view: true}\n")
    sim.advance(0.5)
    assert sim.world.obstacles == ()
    appeared_at = None
    while sim.pose.yaw < math.radians(80):
        drive(sim, 0.0, 0.5, 0.1)
        if sim.world.obstacles and appeared_at is None:
            appeared_at = math.degrees(sim.pose.yaw)
    # It appears as the heading passes 90 - 27.5 deg, to within one 0.1 s step (3 deg).
    assert appeared_at == pytest.approx(62.5, abs=3.5)
    assert [(o.x, o.y) for o in sim.world.obstacles] == [(0.0, 0.6)]
    assert [f for _, f in sim.faults.log] == ["obstacle near (0, 0)"]


@pytest.mark.parametrize("fault, message", [
    ("{kind: obstacle, near: [0, 0, 1], position: [0, 1], in_view: 1}", "expected true or false"),
    ("{kind: obstacle, near: [0, 0, 1], in_view: true}", "in_view needs a position"),
])
def test_in_view_is_refused_unless_a_flag_with_a_position(fault, message):
    from franklin_bt.core.errors import InputError

    with pytest.raises(InputError, match=message) as caught:
        parse_world_text(BASE + f"faults:\n  - {fault}\n")
    assert "faults[0].in_view" in str(caught.value)
