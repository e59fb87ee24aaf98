"""Turning by steps and looking after each: turn, wait until the robot is at rest and a
frame taken at rest has arrived, then a look is due."""

from __future__ import annotations

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.control import Command, TurnInPlace


class Settle:
    """Waits until the robot is at rest and the detections come from a frame taken then."""

    def __init__(self, settle_time: float) -> None:
        self.settle_time = settle_time
        self.since: float | None = None

    def start(self, now: float) -> None:
        self.since = now

    def done(self, now: float, detections_time: float | None) -> bool:
        return self.since is not None and now - self.since >= self.settle_time and \
            detections_time is not None and detections_time >= self.since + self.settle_time / 2


class StepTurner:
    """Turn by an angle, settle, then report that a look is due."""

    def __init__(self, config: Config, settle_time: float) -> None:
        self.config = config
        self.turn: TurnInPlace | None = None
        self.settle = Settle(settle_time)
        self.settling = False

    def begin(self, pose: Pose2D, angle: float, now: float) -> None:
        self.turn = TurnInPlace(pose.yaw + angle, self.config)
        self.settling = False
        if abs(angle) < 1e-9:
            self.settling = True
            self.settle.start(now)

    def begin_heading(self, heading: float) -> None:
        self.turn = TurnInPlace(heading, self.config)
        self.settling = False

    def step(self, pose: Pose2D, now: float, detections_time: float | None
             ) -> tuple[Command, bool]:
        """The command to send, and whether the look after the turn is due now."""
        if not self.settling:
            cmd = self.turn.step(pose, now)
            if not cmd.done:
                return cmd, False
            self.settling = True
            self.settle.start(now)
        return Command(0.0, 0.0, False), self.settle.done(now, detections_time)
