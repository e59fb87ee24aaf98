"""The bumper guard stops the robot in the same tick, halts its child, and fails with
reason `bumper`, or backs off and retries when configured to."""

from __future__ import annotations

from py_trees.common import Status

from franklin_bt.behaviours.bumper_guard import BumperGuard
from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import Harness, node


def guard(config, **params):
    values = {"recovery": "none", "retries": 0, "back_off_distance": 0.1,
              "back_off_speed": 0.1, **params}
    child = node("TurnBy", {"angle": 179.0})  # runs for about two seconds
    return BumperGuard("Guard", child, values), child


def test_press_stops_in_the_same_tick_and_fails_with_bumper(config):
    g, child = guard(config)
    h = Harness(g, config, Pose2D(0, 0, 0))
    assert h.tick(3) == Status.RUNNING and h.command[1] != 0.0
    h.board.bumper.event(1, 1)
    h.writer.cmd_vel = (0.0, 0.0)
    h.tree.tick()
    assert g.status == Status.FAILURE
    assert h.command == (0.0, 0.0)
    assert h.robot.commands[-1] == (0.0, 0.0)  # and told the robot directly
    assert child.status == Status.INVALID
    assert h.writer.failure_reason == "bumper"


def test_press_and_release_between_ticks_still_counts(config):
    g, _ = guard(config)
    h = Harness(g, config)
    h.tick(2)
    h.board.bumper.event(0, 1)
    h.board.bumper.event(0, 0)
    assert h.tick() == Status.FAILURE


def test_back_off_recovery_reverses_then_restarts_the_child(config):
    g, child = guard(config, recovery="back_off", retries=1)
    h = Harness(g, config)
    h.tick(2)
    h.board.bumper.event(1, 1)
    h.board.bumper.event(1, 0)
    h.tick()
    assert g.status == Status.RUNNING and h.command == (-0.1, 0.0)
    x_start = h.pose.x
    h.tick(10)
    assert h.pose.x < x_start - 0.08  # backed up about 10 cm
    h.tick(3)
    assert child.status == Status.RUNNING and h.command[1] != 0.0  # child again
    h.board.bumper.event(1, 1)  # second contact: no retries left
    assert h.tick() == Status.FAILURE


def test_back_off_is_skipped_when_the_map_knows_something_behind(config):
    from franklin_bt.testing import with_map

    g, _ = guard(config, recovery="back_off", retries=1)
    h = Harness(g, config, Pose2D(0, 0, 0))
    with_map(h, [("red", -0.3, 0.0)])  # a cylinder just behind the robot
    h.tick(2)
    h.board.bumper.event(1, 1)
    h.board.bumper.event(1, 0)
    h.tick(5)
    assert all(linear >= 0.0 for linear, _ in [*h.robot.commands, h.command])
    assert h.pose.x >= -1e-9
