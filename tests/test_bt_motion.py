"""TurnBy, Stop, Beep and WaitForButton on a scripted robot."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node


def test_turn_by_turns_the_angle_then_succeeds(config):
    h = Harness(node("TurnBy", {"angle": -90.0}), config, Pose2D(0, 0, 0.5))
    assert h.tick() == Status.RUNNING and h.command[1] < 0 and h.command[0] == 0.0
    assert h.run() == Status.SUCCESS
    assert abs(math.degrees(h.pose.yaw - 0.5) + 90) <= config.control.turn_tolerance + 0.5
    assert h.command == (0.0, 0.0)


def test_stop_runs_until_the_robot_is_at_rest(config):
    h = Harness(node("Stop"), config)
    h.writer.velocity = (0.2, 0.0)
    h.tree.tick()
    assert h.behaviour.status == Status.RUNNING and h.command == (0.0, 0.0)
    h.writer.velocity = (0.001, 0.0)
    h.tree.tick()
    assert h.behaviour.status == Status.SUCCESS


def test_beep_plays_the_named_sound(config):
    h = Harness(node("Beep", {"sound": "error"}), config)
    assert h.tick() == Status.SUCCESS
    assert h.robot.sounds == [4]


def test_wait_for_button_needs_a_press_after_it_starts(config):
    h = Harness(node("WaitForButton"), config)
    h.board.button.event(0, 1)  # pressed before the leaf ever ran: does not count
    h.board.button.presses = 0
    assert h.tick(5) == Status.RUNNING
    h.board.button.event(1, 1)
    assert h.tick() == Status.SUCCESS
