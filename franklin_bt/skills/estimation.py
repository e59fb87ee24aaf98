"""The filtered pose and velocity: an extended Kalman filter over wheel odometry.

State [x, y, yaw, v, w] in the odometry frame the map lives in. Predicted from the
commanded velocities (the base follows them with a lag), corrected by each odometry
reading. The reading's own frame restarts at every odometry reset; the filter keeps its
frame and absorbs the reset as a change of offset, so the estimate does not jump.

The filter is filterpy's `ExtendedKalmanFilter` (Joseph-form covariance update) with the
unicycle as its motion model and the pose as its measurement. filterpy's import pulls in
scipy and takes most of a second, so the filter is made when it is first needed (the
first prediction, a tick after the first): a run's first tick does not wait for it, and
on the lab robot the warm-up (`franklin_bt.core.warm_up`) has imported it by then.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, wrap_angle

_H = np.hstack((np.eye(3), np.zeros((3, 2))))  # the reading is the pose: the first three


@functools.cache
def _unicycle_ekf() -> type:
    """filterpy's EKF predicting by the unicycle with a first-order velocity lag (`lag`,
    s); defined at the first call, which imports filterpy."""
    from filterpy.kalman import ExtendedKalmanFilter

    class UnicycleEKF(ExtendedKalmanFilter):
        lag: float  # s: estimation.velocity_lag, set by OdometryFilter

        def predict_x(self, u=0) -> None:
            """x = f(x, u) for u = (linear, angular, dt); predict() then takes
            P = F P F' + Q with the F and Q set for this step."""
            linear, angular, dt = u
            x, y, yaw, v, w = self.x[:, 0]
            alpha = min(1.0, dt / self.lag)
            v_new = v + alpha * (linear - v)
            w_new = w + alpha * (angular - w)
            mid = yaw + 0.5 * w_new * dt
            self.x = np.array([[x + v_new * dt * math.cos(mid)],
                               [y + v_new * dt * math.sin(mid)],
                               [wrap_angle(yaw + w_new * dt)], [v_new], [w_new]])

    return UnicycleEKF


def _pose_of(x: np.ndarray) -> np.ndarray:
    return x[:3]


def _jacobian_of_pose(_x: np.ndarray) -> np.ndarray:
    return _H


def _pose_residual(z: np.ndarray, predicted: np.ndarray) -> np.ndarray:
    """z - h(x), the yaw wrapped."""
    residual = z - predicted
    residual[2, 0] = wrap_angle(float(residual[2, 0]))
    return residual


class OdometryFilter:
    """Feed it commands and odometry readings; read `pose` and `velocity`."""

    def __init__(self, config: Config) -> None:
        e = config.estimation
        self.e = e
        self.ekf = None  # filterpy's, made when first needed
        self._x = np.zeros((5, 1))  # the state until then
        self._P = np.diag([1e-6, 1e-6, 1e-6, 0.01, 0.01])
        self._R = np.diag([e.odometry_position ** 2] * 2 + [e.odometry_yaw ** 2])
        self._command = np.zeros(2)
        self._time: float | None = None
        self._offset = Pose2D(0.0, 0.0, 0.0)  # odometry frame -> filter frame
        self._reset_expected = False
        self._initialised = False
        self.measured: Pose2D | None = None  # the last reading, in the filter's frame

    @property
    def state(self) -> np.ndarray:
        return self._x if self.ekf is None else self.ekf.x

    @property
    def pose(self) -> Pose2D:
        x, y, yaw = self.state[:3, 0]
        return Pose2D(float(x), float(y), float(yaw))

    @property
    def ready(self) -> bool:
        """A first odometry reading has defined the filter's frame."""
        return self._initialised

    @property
    def velocity(self) -> tuple[float, float]:
        return float(self.state[3, 0]), float(self.state[4, 0])

    @property
    def covariance(self) -> np.ndarray:
        return (self._P if self.ekf is None else self.ekf.P).copy()

    def _filter(self):
        """filterpy's EKF, made from the state so far the first time one is needed."""
        if self.ekf is None:
            self.ekf = _unicycle_ekf()(dim_x=5, dim_z=3)
            self.ekf.lag = self.e.velocity_lag
            self.ekf.x, self.ekf.P, self.ekf.R = self._x, self._P, self._R
        return self.ekf

    def command(self, linear: float, angular: float) -> None:
        self._command = np.array([linear, angular], dtype=float)

    def expect_reset(self) -> None:
        """The caller has asked the robot to reset its odometry."""
        self._reset_expected = True

    def update(self, odometry: np.ndarray | None, time: float) -> Pose2D:
        """Predict to `time` and correct with the reading (None: predict only)."""
        self._predict_to(time)
        if odometry is None:
            return self.pose
        reading = Pose2D(float(odometry[0]), float(odometry[1]), float(odometry[2]))
        if not self._initialised:  # the first reading defines the filter's frame
            self.state[:3, 0] = [reading.x, reading.y, reading.yaw]
            self._initialised = True
            self.measured = reading
            return self.pose
        measured = self._offset.compose(reading)
        jump = math.hypot(measured.x - self.pose.x, measured.y - self.pose.y)
        if (self._reset_expected and jump > 1e-3) or jump > self.e.reset_jump:
            # The reading's frame restarted: keep our frame, re-anchor the offset so the
            # new reading lands where the prediction is.
            self._offset = self.pose.compose(_inverse(reading))
            self._reset_expected = False
            measured = self._offset.compose(reading)
        self.measured = measured
        z = np.array([[measured.x], [measured.y], [measured.yaw]])
        ekf = self._filter()
        ekf.update(z, _jacobian_of_pose, _pose_of, residual=_pose_residual)
        ekf.x[2, 0] = wrap_angle(float(ekf.x[2, 0]))
        return self.pose

    def _predict_to(self, time: float) -> None:
        if self._time is None:
            self._time = time
            return
        dt = time - self._time
        if dt <= 0:
            return
        self._time = time
        e = self.e
        ekf = self._filter()
        _, _, yaw, v, _ = ekf.x[:, 0]
        alpha = min(1.0, dt / e.velocity_lag)
        c, s = math.cos(yaw), math.sin(yaw)
        F = np.eye(5)
        F[0, 2], F[1, 2] = -v * dt * s, v * dt * c
        F[0, 3], F[1, 3] = dt * c * (1 - alpha), dt * s * (1 - alpha)
        F[2, 4] = dt * (1 - alpha)
        F[3, 3] = F[4, 4] = 1 - alpha
        ekf.F = F
        ekf.Q = np.diag([e.process_position ** 2 * dt] * 2 + [e.process_yaw ** 2 * dt,
                        e.process_speed ** 2 * dt, e.process_turn ** 2 * dt])
        ekf.predict(u=(*self._command, dt))


def _inverse(pose: Pose2D) -> Pose2D:
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return Pose2D(-(c * pose.x + s * pose.y), s * pose.x - c * pose.y, -pose.yaw)
