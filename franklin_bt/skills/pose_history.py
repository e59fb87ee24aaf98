"""Where the robot was a moment ago: the filtered poses of the last second, by time.

A camera frame shows the world as it was at its capture, tens of milliseconds before it
is read (a tenth of a second for the cloud); turning at 1 rad/s the robot has turned 6
degrees since. Perception places what it saw from the pose at the capture time,
interpolated between the poses around it.
"""

from __future__ import annotations

import bisect
from collections import deque

from franklin_bt.core.geometry import Pose2D, wrap_angle


class PoseHistory:
    def __init__(self, span: float) -> None:
        """`span`: seconds of poses kept, counted back from the newest."""
        self.span = span
        self._times: deque[float] = deque()
        self._poses: deque[Pose2D] = deque()

    def add(self, t: float, pose: Pose2D) -> None:
        """A pose at time `t`; a time not after the newest replaces nothing and is dropped."""
        if self._times and t <= self._times[-1]:
            return
        self._times.append(t)
        self._poses.append(pose)
        while self._times[0] < t - self.span:
            self._times.popleft()
            self._poses.popleft()

    def __len__(self) -> int:
        return len(self._times)

    def at(self, t: float) -> Pose2D | None:
        """The pose at `t`, linear between the poses around it; before the oldest kept, the
        oldest; after the newest, the newest (nothing is extrapolated). None when empty."""
        if not self._times:
            return None
        i = bisect.bisect_left(self._times, t)
        if i == 0:
            return self._poses[0]
        if i == len(self._times):
            return self._poses[-1]
        t0, t1 = self._times[i - 1], self._times[i]
        a, b = self._poses[i - 1], self._poses[i]
        f = (t - t0) / (t1 - t0)
        return Pose2D(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
                      wrap_angle(a.yaw + f * wrap_angle(b.yaw - a.yaw)))

    def motion(self, since: float, until: float) -> Pose2D | None:
        """The pose at `since` seen from the pose at `until`: what carries a point seen at
        `since` (robot frame then) into the robot frame at `until`."""
        then, now = self.at(since), self.at(until)
        return None if then is None or now is None else then.relative_to(now)
