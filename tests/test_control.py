"""Controllers: reach the goal, never circle it, wrap angles, and shape the speed."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.control import PathFollower, StraightTo, TurnInPlace
from franklin_bt.testing import NOISELESS

OPEN = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [0, 5, 90]}\n"


def follow(sim, controller, max_ticks=400):
    speeds = []
    for _ in range(max_ticks):
        cmd = controller.step(sim.pose, sim.time)
        speeds.append(cmd.linear)
        sim.cmd_velocity(cmd.linear, cmd.angular)
        sim.clock.sleep(0.1)
        if cmd.done:
            return True, speeds
    return False, speeds


def test_follows_a_curved_path_to_its_end(make_sim, config):
    sim = make_sim(OPEN + NOISELESS)
    path = np.array([(x, 0.4 * math.sin(2 * x)) for x in np.linspace(0, 1.5, 151)])
    done, _ = follow(sim, PathFollower(path, config))
    assert done
    assert math.hypot(sim.pose.x - path[-1, 0], sim.pose.y - path[-1, 1]) < 0.03


def test_a_goal_behind_the_robot_is_reached_turning_the_short_way(make_sim, config):
    sim = make_sim(OPEN.replace("[0, 0, 0]", "[0, 0, 179]") + NOISELESS)
    path = np.array([(x, -0.02 * x) for x in np.linspace(0, 0.8, 81)])  # behind, to -179 deg
    follower = PathFollower(path, config)
    first = follower.step(sim.pose, 0.0)
    # The path heads to -1.4 deg; from 179 deg that is 179.6 deg to the left, the short way.
    assert first.linear == 0.0 and first.angular > 0
    done, _ = follow(sim, follower)
    assert done and abs(sim.pose.x - 0.8) < 0.03


def test_finishes_when_the_goal_is_passed_instead_of_circling(config):
    path = np.array([(x, 0.0) for x in np.linspace(0, 1.0, 101)])
    follower = PathFollower(path, config)
    follower.index = len(follower.subgoals) - 1
    beside = follower.step(Pose2D(1.02, 0.05, 0.0), 1.0)  # past the goal, off to the side
    assert beside.done and beside.linear == 0.0


def test_speed_is_fast_on_straights_and_slow_on_the_final_approach(make_sim, config):
    c = config.control
    straight = np.array([(x, 0.0) for x in np.linspace(0, 2.5, 251)])
    _, speeds = follow(make_sim(OPEN + NOISELESS), PathFollower(straight, config))
    assert max(speeds) == pytest.approx(c.fast_speed)
    assert max(speeds) <= 0.5
    _, speeds = follow(make_sim(OPEN + NOISELESS), PathFollower(straight[:150], config,
                                                                slow_from=100))
    assert max(speeds) == pytest.approx(c.approach_speed)
    assert max(speeds[-40:]) == pytest.approx(c.final_speed)  # the last 0.5 m, slowly
    wiggle = np.array([(x, 0.1 * math.sin(6 * x)) for x in np.linspace(0, 2.0, 201)])
    _, speeds = follow(make_sim(OPEN + NOISELESS), PathFollower(wiggle, config))
    assert max(speeds) <= c.cruise_speed + 1e-9


def test_the_final_approach_ends_on_the_path_heading_not_swung_onto_the_point(make_sim,
                                                                              config):
    """4 cm short of the garage centre, 1 cm to the side: aiming at the point itself would
    turn the robot onto it in the last centimetres (0.6 deg here); aiming `aim_beyond` past
    it along the path keeps the heading on the path's."""
    sim = make_sim("version: 1\nrobot: {pose: [0.54, 0.01, 0]}\ngarage: {pose: [0, 5, 90]}\n"
                   + NOISELESS)
    path = np.array([(x, 0.0) for x in np.linspace(0, 0.6, 61)])
    done, _ = follow(sim, PathFollower(path, config, slow_from=30))
    sim.cmd_velocity(0, 0)
    sim.clock.sleep(0.6)
    assert done and abs(sim.pose.x - 0.6) < 0.01 and abs(sim.pose.y) < 0.002
    assert abs(math.degrees(sim.pose.yaw)) < 0.3


@pytest.mark.parametrize("target_deg", [-170, -45, 30, 179])
def test_turn_in_place_stops_within_tolerance(make_sim, config, target_deg):
    sim = make_sim(OPEN + NOISELESS)
    turn = TurnInPlace(math.radians(target_deg), config)
    done, _ = follow(sim, turn, max_ticks=100)
    sim.cmd_velocity(0, 0)
    sim.clock.sleep(0.6)
    assert done
    error = (sim.pose.yaw - math.radians(target_deg) + math.pi) % (2 * math.pi) - math.pi
    assert abs(math.degrees(error)) <= config.control.turn_tolerance + 0.5
    assert (sim.pose.x, sim.pose.y) == (0.0, 0.0)


@pytest.mark.parametrize(("target", "reverse"), [((0.04, 0.03), False), ((-0.05, -0.02), True)])
def test_straight_to_goes_nose_or_tail_first_whichever_turns_less(make_sim, config, target,
                                                                  reverse):
    sim = make_sim(OPEN + NOISELESS)
    move = StraightTo(sim.pose, target, config.behaviours.escape_speed, config)
    done, speeds = follow(sim, move, max_ticks=100)
    sim.cmd_velocity(0, 0)
    sim.clock.sleep(0.6)
    assert done
    moving = [s for s in speeds if s != 0.0]
    assert moving and all((s < 0) == reverse for s in moving)
    assert math.hypot(sim.pose.x - target[0], sim.pose.y - target[1]) < 0.015  # a tick on


def test_controllers_never_sleep(config, monkeypatch):
    import time

    def no_sleep(_seconds):
        raise AssertionError("a controller step slept")

    monkeypatch.setattr(time, "sleep", no_sleep)
    follower = PathFollower(np.array([[0.0, 0.0], [5.0, 0.0]]), config)
    turn = TurnInPlace(1.0, config)
    for k in range(20):
        assert not follower.step(Pose2D(0.0, 0.0, 0.0), k * 0.1).done
        assert not turn.step(Pose2D(0.0, 0.0, 0.0), k * 0.1).done
