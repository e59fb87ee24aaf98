"""The filtered pose and velocity: an extended Kalman filter over wheel odometry.

State [x, y, yaw, v, w] in the odometry frame the map lives in. Predicted from the
commanded velocities (the base follows them with a lag), corrected by each odometry
reading. The reading's own frame restarts at every odometry reset; the filter keeps its
frame and absorbs the reset as a change of offset, so the estimate does not jump.

The filter is the textbook EKF (the equations filterpy's `ExtendedKalmanFilter` uses,
Joseph-form covariance update included) in a few lines of numpy: filterpy's import
pulls in scipy.stats and costs a process most of a second before its first tick.
"""

from __future__ import annotations

import math

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, wrap_angle


class _MotionEKF:
    """x (5, 1) and P (5, 5); predicted by the unicycle with a first-order velocity lag,
    corrected by a measurement of the pose, the first three states."""

    def __init__(self, lag: float) -> None:
        self.lag = lag
        self.x = np.zeros((5, 1))
        self.P = np.eye(5)
        self.R = np.eye(3)

    def predict(self, dt: float, u: np.ndarray, F: np.ndarray, Q: np.ndarray) -> None:
        """x = f(x, u); P = F P F' + Q, with F the Jacobian of f at the prior."""
        x, y, yaw, v, w = self.x[:, 0]
        alpha = min(1.0, dt / self.lag)
        v_new = v + alpha * (u[0] - v)
        w_new = w + alpha * (u[1] - w)
        mid = yaw + 0.5 * w_new * dt
        self.x = np.array([[x + v_new * dt * math.cos(mid)], [y + v_new * dt * math.sin(mid)],
                           [wrap_angle(yaw + w_new * dt)], [v_new], [w_new]])
        self.P = F @ self.P @ F.T + Q

    def update(self, z: np.ndarray) -> None:
        """K = P H' (H P H' + R)^-1; x += K (z - H x), the yaw residual wrapped;
        P = (I - K H) P (I - K H)' + K R K' (Joseph form: stays symmetric and positive).
        H = [I 0] picks the pose, so H P H' and P H' are slices of P."""
        S = self.P[:3, :3] + self.R
        K = self.P[:, :3] @ np.linalg.inv(S)
        residual = z - self.x[:3]
        residual[2, 0] = wrap_angle(float(residual[2, 0]))
        self.x = self.x + K @ residual
        I_KH = _IDENTITY - K @ _H
        self.P = I_KH @ self.P @ I_KH.T + K @ self.R @ K.T


_H = np.hstack((np.eye(3), np.zeros((3, 2))))
_IDENTITY = np.eye(5)


class OdometryFilter:
    """Feed it commands and odometry readings; read `pose` and `velocity`."""

    def __init__(self, config: Config) -> None:
        e = config.estimation
        self.e = e
        self.ekf = _MotionEKF(e.velocity_lag)
        self.ekf.P = np.diag([1e-6, 1e-6, 1e-6, 0.01, 0.01])
        self.ekf.R = np.diag([e.odometry_position ** 2] * 2 + [e.odometry_yaw ** 2])
        self._command = np.zeros(2)
        self._time: float | None = None
        self._offset = Pose2D(0.0, 0.0, 0.0)  # odometry frame -> filter frame
        self._reset_expected = False
        self._initialised = False
        self.measured: Pose2D | None = None  # the last reading, in the filter's frame

    @property
    def pose(self) -> Pose2D:
        x, y, yaw = self.ekf.x[:3, 0]
        return Pose2D(float(x), float(y), float(yaw))

    @property
    def ready(self) -> bool:
        """A first odometry reading has defined the filter's frame."""
        return self._initialised

    @property
    def velocity(self) -> tuple[float, float]:
        return float(self.ekf.x[3, 0]), float(self.ekf.x[4, 0])

    @property
    def covariance(self) -> np.ndarray:
        return self.ekf.P.copy()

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
            self.ekf.x[:3, 0] = [reading.x, reading.y, reading.yaw]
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
        self.ekf.update(z)
        self.ekf.x[2, 0] = wrap_angle(float(self.ekf.x[2, 0]))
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
        ekf = self.ekf
        _, _, yaw, v, _ = ekf.x[:, 0]
        alpha = min(1.0, dt / e.velocity_lag)
        c, s = math.cos(yaw), math.sin(yaw)
        F = np.eye(5)
        F[0, 2], F[1, 2] = -v * dt * s, v * dt * c
        F[0, 3], F[1, 3] = dt * c * (1 - alpha), dt * s * (1 - alpha)
        F[2, 4] = dt * (1 - alpha)
        F[3, 3] = F[4, 4] = 1 - alpha
        Q = np.diag([e.process_position ** 2 * dt] * 2 + [e.process_yaw ** 2 * dt,
                     e.process_speed ** 2 * dt, e.process_turn ** 2 * dt])
        ekf.predict(dt, self._command, F, Q)


def _inverse(pose: Pose2D) -> Pose2D:
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return Pose2D(-(c * pose.x + s * pose.y), s * pose.x - c * pose.y, -pose.yaw)
