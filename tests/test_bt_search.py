"""SearchRotate, TurnToMostYellow and LookForSecondPillar on a scripted robot."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.garage_estimation import GarageEstimate
from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node, pillars_in_view, seen

GARAGE_AT = (2.0, -1.0)  # world point the garage is at
PILLARS = [(1.8, -0.75), (1.8, -1.25)]


def garage_view(pose: Pose2D):
    lx, ly = pose.inverse_transform(*GARAGE_AT)
    bearing = math.atan2(ly, lx)
    visible = lx > 0 and abs(bearing) < math.radians(27)
    u = 320 - 615 * math.tan(bearing) if visible else None
    return seen(garage=visible, yellow_u=u, pillars=tuple(pillars_in_view(pose, PILLARS)))


def test_search_rotate_turns_in_steps_until_the_garage_is_seen(config):
    h = Harness(node("SearchRotate", {"step": 20.0}), config, Pose2D(0, 0, math.pi / 2),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert garage_view(h.pose).garage_seen
    assert all(c <= 1e-9 for c in [h.command[0]])  # never drives forward
    turned = math.degrees((math.pi / 2 - h.pose.yaw) % (2 * math.pi))
    assert 100 <= turned <= 150  # the garage is 117 deg to the right; 20 deg steps reach it


def test_search_rotate_fails_after_its_steps(config):
    h = Harness(node("SearchRotate", {"step": 30.0, "max_steps": 3}), config,
                view=lambda p: seen(garage=False))
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message == "garage not found"
    assert abs(math.degrees(h.pose.yaw) - 90.0) < 3.0  # three 30 deg steps


def test_search_rotate_does_not_move_when_already_looking(config):
    h = Harness(node("SearchRotate"), config, Pose2D(0, 0, math.atan2(-1, 2)),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert abs(h.pose.yaw - math.atan2(-1, 2)) < 1e-9


def test_turn_to_most_yellow_centres_the_garage(config):
    h = Harness(node("TurnToMostYellow"), config, Pose2D(0, 0, math.atan2(-1, 2) + 0.35),
                view=garage_view)
    assert h.run() == Status.SUCCESS
    assert abs(h.pose.yaw - math.atan2(-1, 2)) < math.radians(config.behaviours.yellow_tolerance)


def test_turn_to_most_yellow_fails_without_yellow(config):
    h = Harness(node("TurnToMostYellow"), config, view=lambda p: seen(garage=False))
    assert h.run() == Status.FAILURE


def test_look_for_second_pillar_wiggles_until_both_are_in_view(config):
    # Facing so that one pillar is just outside the view's right edge.
    yaw = math.atan2(-0.75, 1.8) + math.radians(24)
    gate = GarageEstimate(Pose2D(2.0, -1.0, math.pi), 0.02, 0.05, "pillars", gate_views=1)
    h = Harness(node("LookForSecondPillar"), config, Pose2D(0, 0, yaw), view=garage_view,
                gate=gate)
    assert len(garage_view(h.pose).pillars) == 1
    assert h.run() == Status.SUCCESS
    assert len(garage_view(h.pose).pillars) == 2
    assert abs(math.degrees(h.pose.yaw - yaw)) <= 2 * config.behaviours.wiggle_step + 2


def test_look_for_second_pillar_gives_up_back_where_it_started(config):
    h = Harness(node("LookForSecondPillar"), config, Pose2D(0, 0, 1.0),
                view=lambda p: seen(pillars=((1.0, 0.0),)))
    assert h.run() == Status.FAILURE
    assert abs(h.pose.yaw - 1.0) < math.radians(3)


def test_halting_mid_turn_leaves_the_base_stopped(config):
    h = Harness(node("SearchRotate"), config, view=lambda p: seen(garage=False))
    h.tick(6)
    assert h.command[1] != 0.0
    h.halt()
    assert h.command == (0.0, 0.0) and h.behaviour.status == Status.INVALID
