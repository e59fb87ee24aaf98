"""The odometry Kalman filter: tracks the robot, keeps its frame through resets, and gives
the velocity from its state rather than from differencing two readings."""

from __future__ import annotations

import itertools
import math

import pytest

from franklin_bt.core.geometry import wrap_angle
from franklin_bt.skills.estimation import OdometryFilter
from franklin_bt.testing import NOISELESS

OPEN = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [0, 5, 90]}\n"


def run(sim, f, commands, period=0.1, on_tick=None):
    for k, (v, w) in enumerate(commands):
        sim.cmd_velocity(v, w)
        f.command(v, w)
        sim.clock.sleep(period)
        f.update(sim.get_odometry(), sim.clock.now())
        if on_tick:
            on_tick(k)


def test_filter_follows_odometry_and_estimates_velocity(make_sim, config):
    sim = make_sim(OPEN + NOISELESS)
    f = OdometryFilter(config)
    run(sim, f, [(0.25, 0.4)] * 50)
    assert f.pose.x == pytest.approx(sim.pose.x, abs=0.01)
    assert f.pose.y == pytest.approx(sim.pose.y, abs=0.01)
    assert f.pose.yaw == pytest.approx(sim.pose.yaw, abs=0.01)
    v, w = f.velocity
    assert v == pytest.approx(0.25, abs=0.01) and w == pytest.approx(0.4, abs=0.02)


def test_velocity_is_smooth_where_differencing_is_not(make_sim, config):
    sim = make_sim(OPEN + "odometry: {scale_error: 0.0, yaw_drift: 0.0}\n")
    f = OdometryFilter(config)
    speeds = []
    run(sim, f, [(0.2, 0.0)] * 40, period=0.1,
        on_tick=lambda k: speeds.append(f.velocity[0]) if k > 10 else None)
    assert max(speeds) - min(speeds) < 0.01


def test_reset_does_not_move_the_estimate(make_sim, config):
    sim = make_sim(OPEN + NOISELESS)
    f = OdometryFilter(config)
    poses = []

    def tick(k):
        poses.append(f.pose)
        if k == 20:
            sim.reset_odometry()
            f.expect_reset()

    run(sim, f, [(0.2, 0.3)] * 40, on_tick=tick)
    steps = [math.hypot(b.x - a.x, b.y - a.y) for a, b in itertools.pairwise(poses)]
    assert max(steps) < 0.03  # 0.2 m/s for 0.1 s, no jump at the reset
    assert f.pose.x == pytest.approx(sim.pose.x, abs=0.01)
    assert f.pose.yaw == pytest.approx(sim.pose.yaw, abs=0.01)


def test_unannounced_reset_is_absorbed_too(make_sim, config):
    sim = make_sim(OPEN + NOISELESS)
    f = OdometryFilter(config)
    run(sim, f, [(0.3, 0.0)] * 20, on_tick=lambda k: sim.reset_odometry() if k == 15 else None)
    assert f.pose.x == pytest.approx(sim.pose.x, abs=0.02)


def test_prediction_without_readings_uses_the_commands(config):
    f = OdometryFilter(config)
    f.update([0.0, 0.0, 0.0], 0.0)
    f.command(0.2, 0.0)
    for k in range(1, 11):
        f.update(None, k * 0.1)
    assert 0.15 < f.pose.x < 0.21


def test_under_the_simulators_odometry_noise_it_tracks_the_truth_as_odometry_does(
        make_sim, config):
    """Default odometry noise (scale error, yaw drift) and a reset on the way: the filter
    is filterpy's EKF, and its pose stays as near the true pose as the readings do."""
    from filterpy.kalman import ExtendedKalmanFilter

    sim = make_sim(OPEN, seed=7)
    f = OdometryFilter(config)
    beyond_the_readings = []

    def tick(k):
        def off(pose):
            return math.hypot(pose.x - sim.pose.x, pose.y - sim.pose.y)
        beyond_the_readings.append(off(f.pose) - off(f.measured))
        if k == 30:  # mid-turn
            sim.reset_odometry()
            f.expect_reset()

    run(sim, f, [(0.25, 0.6)] * 60 + [(0.25, -0.6)] * 60, on_tick=tick)
    assert isinstance(f.ekf, ExtendedKalmanFilter)
    assert max(beyond_the_readings) < 0.003  # m: never much further off than odometry
    assert math.hypot(f.pose.x - sim.pose.x, f.pose.y - sim.pose.y) < 0.03  # after 3 m
    assert abs(wrap_angle(f.pose.yaw - sim.pose.yaw)) < math.radians(3.0)
    assert f.velocity == pytest.approx((0.25, -0.6), abs=0.03)
