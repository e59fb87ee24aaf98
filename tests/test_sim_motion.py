"""The simulated Kobuki: limits, command timeout, odometry noise and its asynchronous reset."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.testing import NOISELESS

OPEN_ARENA = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [0, 4, 90]}
"""


def drive(sim, linear, angular, seconds, period=0.1):
    for _ in range(round(seconds / period)):
        sim.cmd_velocity(linear, angular)
        sim.clock.sleep(period)


def test_acceleration_is_limited(make_sim, config):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    sim.cmd_velocity(0.5, 0.0)
    sim.clock.sleep(0.2)
    assert sim.speed == pytest.approx(config.robot.max_linear_accel * 0.2, abs=0.011)


def test_speed_is_capped_at_the_kobuki_maximum(make_sim, config):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    drive(sim, 5.0, 0.0, 2.0)
    assert sim.speed == pytest.approx(config.robot.max_linear_speed)
    drive(sim, 0.0, 50.0, 3.0)
    assert abs(sim.dynamics.angular) == pytest.approx(config.robot.max_angular_speed)


def test_base_stops_by_itself_without_commands(make_sim, config):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    drive(sim, 0.3, 0.0, 1.0)
    assert sim.speed == pytest.approx(0.3)
    sim.clock.sleep(config.robot.command_timeout - 0.15)  # last command was 0.1 s ago
    assert sim.speed == pytest.approx(0.3)  # still within the timeout
    sim.clock.sleep(0.5)
    assert sim.speed == 0.0
    x = sim.pose.x
    sim.clock.sleep(1.0)
    assert sim.pose.x == x


def test_straight_drive_moves_the_commanded_distance(make_sim):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    drive(sim, 0.2, 0.0, 5.0)
    drive(sim, 0.0, 0.0, 1.0)
    # 5 s at 0.2 m/s: the ramp-up loses what the ramp-down after the stop command gains.
    assert sim.pose.x == pytest.approx(1.0, abs=0.005)
    assert sim.pose.y == pytest.approx(0.0, abs=1e-9)
    assert sim.distance == pytest.approx(sim.pose.x)


def test_turning_in_place_does_not_move_the_centre(make_sim):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    drive(sim, 0.0, 1.0, 1.5)
    drive(sim, 0.0, 0.0, 1.0)
    assert (sim.pose.x, sim.pose.y) == (0.0, 0.0)
    assert sim.pose.yaw == pytest.approx(1.5, abs=0.01)


def test_odometry_is_none_before_the_first_message_which_arrives_after_its_latency(
        make_sim, config):
    sim = make_sim(OPEN_ARENA)
    s = config.simulator
    captured = 1.0 / config.robot.odometry_rate
    while sim.get_odometry() is None:
        assert sim.get_odometry_stamp() is None
        assert sim.time <= captured + s.odometry_latency + s.odometry_latency_jitter + 1e-9
        sim.step()
    assert sim.time >= captured + s.odometry_latency - 1e-9
    np.testing.assert_array_equal(sim.get_odometry(), [0.0, 0.0, 0.0])
    stamp = sim.get_odometry_stamp()
    assert stamp.seq == 1 and stamp.time == pytest.approx(captured)


def test_noiseless_odometry_matches_truth(make_sim):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    drive(sim, 0.2, 0.4, 4.0)
    odo = sim.get_odometry()
    assert odo[0] == pytest.approx(sim.pose.x, abs=0.005)
    assert odo[1] == pytest.approx(sim.pose.y, abs=0.005)
    assert odo[2] == pytest.approx(sim.pose.yaw, abs=0.01)


def test_odometry_noise_follows_the_world_model(make_sim):
    text = OPEN_ARENA + "odometry: {scale_error: 0.05, yaw_drift: 3.0}\n"
    sim = make_sim(text, seed=3)
    drive(sim, 0.25, 0.0, 8.0)
    odo = sim.get_odometry()
    true_distance = sim.distance
    odo_distance = math.hypot(odo[0], odo[1])
    assert abs(odo_distance / true_distance - 1.0) <= 0.05 + 1e-3
    assert abs(odo[2]) == pytest.approx(math.radians(3.0) * true_distance, rel=0.05)
    assert sim.pose.yaw == pytest.approx(0.0)  # the truth did not turn


def test_odometry_reset_takes_effect_with_the_next_sample(make_sim):
    sim = make_sim(OPEN_ARENA + NOISELESS)
    drive(sim, 0.2, 0.0, 2.0)
    before = sim.get_odometry()
    asked = sim.time
    sim.reset_odometry()
    np.testing.assert_array_equal(sim.get_odometry(), before)  # asynchronous
    while sim.get_odometry_stamp().time <= asked:  # the next sample, once it has arrived
        sim.step()
    np.testing.assert_allclose(sim.get_odometry(), [0.0, 0.0, 0.0], atol=0.005)
    drive(sim, 0.2, 0.0, 1.0)
    assert sim.get_odometry()[0] > 0.15


def test_time_advances_only_when_the_simulation_steps(make_sim):
    sim = make_sim(OPEN_ARENA)
    assert sim.clock.now() == 0.0
    sim.clock.sleep(0.25)
    assert sim.clock.now() == pytest.approx(0.25)
    assert sim.clock.now() == pytest.approx(0.25)


def test_button_presses_and_sounds_are_delivered_and_recorded(make_sim):
    sim = make_sim(OPEN_ARENA)
    events = []
    sim.register_button_event_cb(lambda msg: events.append((msg.button, msg.state)))
    sim.press_button(1)
    assert events == [(1, 1)]
    sim.clock.sleep(0.2)
    assert events == [(1, 1), (1, 0)]
    sim.play_sound(5)
    assert sim.sounds == [(pytest.approx(0.2), 5)]
    with pytest.raises(ValueError):
        sim.play_sound(9)
