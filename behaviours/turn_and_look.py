"""The turn-settle-look cycle several leaves share: turn, wait for a frame taken at rest,
look, decide. Never a blocking sleep: each phase is one more RUNNING tick."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, read_or
from franklin_bt.bt.node_spec import Param
from franklin_bt.skills.step_turner import StepTurner

SETTLE = Param("settle", float, "s", "wait after each turn for a frame taken at rest",
               default="config:behaviours.settle_time")


class TurnAndLook(FranklinBehaviour):
    """Turn-settle-look cycles; subclasses say what to do after each look."""

    READS = ("pose", "detections", "detections_time")
    WRITES = ("cmd_vel", "failure_reason")

    def initialise(self) -> None:
        self.turner = StepTurner(self.config, self.params["settle"])
        self.turner.begin(self.bb.pose, 0.0, self.now())  # look before the first turn
        self.looks = 0
        self.start_yaw = self.bb.pose.yaw

    def update(self) -> Status:
        cmd, look_due = self.turner.step(self.bb.pose, self.now(),
                                         read_or(self.bb, "detections_time"))
        self.drive(cmd.linear, cmd.angular)
        if not look_due:
            return Status.RUNNING
        self.looks += 1
        return self.after_look()

    def turn(self, angle_deg: float) -> Status:
        """Turn by an angle from the current heading."""
        self.turner.begin(self.bb.pose, math.radians(angle_deg), self.now())
        return Status.RUNNING

    def turn_to_offset(self, offset_deg: float) -> Status:
        """Turn to a heading measured from where the leaf started: steps do not add up
        each turn's tolerance."""
        self.turner.begin_heading(self.start_yaw + math.radians(offset_deg))
        return Status.RUNNING

    def after_look(self) -> Status:
        raise NotImplementedError
