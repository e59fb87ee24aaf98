"""The odometry Kalman filter: tracks the robot, keeps its frame through resets, and gives
the velocity from its state rather than from differencing two readings."""

from __future__ import annotations

import itertools
import math

import pytest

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


def test_the_equations_are_filterpys_extended_kalman_filter(config):
    """The same commands and readings through filterpy's EKF (with the same motion model
    and Jacobian) give the same state and covariance, to rounding."""
    kalman = pytest.importorskip("filterpy.kalman", reason="filterpy is in the test extra")
    import numpy as np

    from franklin_bt.core.geometry import wrap_angle

    ours = OdometryFilter(config)
    e = config.estimation

    class Reference(kalman.ExtendedKalmanFilter):
        def predict_x(self, u=0):
            x, y, yaw, v, w = self.x[:, 0]
            alpha = min(1.0, self.dt / e.velocity_lag)
            v, w = v + alpha * (u[0] - v), w + alpha * (u[1] - w)
            mid = yaw + 0.5 * w * self.dt
            self.x = np.array([[x + v * self.dt * math.cos(mid)],
                               [y + v * self.dt * math.sin(mid)],
                               [wrap_angle(yaw + w * self.dt)], [v], [w]])

    ref = Reference(dim_x=5, dim_z=3)
    ref.P, ref.R = ours.ekf.P.copy(), ours.ekf.R.copy()
    H = np.hstack((np.eye(3), np.zeros((3, 2))))

    def residual(z, predicted):
        r = z - predicted
        r[2, 0] = wrap_angle(float(r[2, 0]))
        return r

    rng = np.random.default_rng(5)
    ours.update(np.zeros(3), 0.0)
    truth = np.zeros(3)
    for k in range(1, 60):
        command = rng.uniform([-0.2, -1.0], [0.3, 1.0])
        ours.command(*command)
        # filterpy's prediction with the F and Q that OdometryFilter builds for this step
        ref.dt = 0.1
        _, _, yaw, v, _ = ref.x[:, 0]
        alpha = min(1.0, ref.dt / e.velocity_lag)
        F = np.eye(5)
        F[0, 2], F[1, 2] = -v * ref.dt * math.sin(yaw), v * ref.dt * math.cos(yaw)
        F[0, 3] = ref.dt * math.cos(yaw) * (1 - alpha)
        F[1, 3] = ref.dt * math.sin(yaw) * (1 - alpha)
        F[2, 4] = ref.dt * (1 - alpha)
        F[3, 3] = F[4, 4] = 1 - alpha
        ref.F = F
        ref.Q = np.diag([e.process_position ** 2 * ref.dt] * 2 + [
            e.process_yaw ** 2 * ref.dt, e.process_speed ** 2 * ref.dt,
            e.process_turn ** 2 * ref.dt])
        ref.predict(u=command)
        truth = truth + rng.normal(0.0, [0.01, 0.01, 0.02]) + [0.02, 0.0, 0.05]
        reading = np.array([truth[0], truth[1], wrap_angle(truth[2])])
        ours.update(reading, k * 0.1)
        ref.update(reading.reshape(3, 1), lambda _x: H, lambda x: x[:3], residual=residual)
        ref.x[2, 0] = wrap_angle(float(ref.x[2, 0]))
        assert ours.ekf.x == pytest.approx(ref.x, rel=1e-9, abs=1e-12)
        assert ours.covariance == pytest.approx(ref.P, rel=1e-9, abs=1e-15)
