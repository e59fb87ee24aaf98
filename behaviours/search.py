"""Leaves that turn in steps and look: finding the garage, centring on it, finding the
second pillar. Each step is turn, settle, look: never a blocking sleep."""

from __future__ import annotations

import math

from franklin_bt.behaviours.base import FranklinBehaviour, read_or
from franklin_bt.behaviours.helpers import StepTurner
from py_trees.common import Status

from franklin_bt.registry import Param, register

SETTLE = Param("settle", float, "s", "wait after each turn for a frame taken at rest",
               default="config:behaviours.settle_time", minimum=0.0, maximum=5.0)


class _Stepping(FranklinBehaviour):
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


@register
class SearchRotate(_Stepping):
    """Turn in steps until the garage is seen (write-up: 20 deg)."""

    PARAMS = (Param("step", float, "deg", "turn between looks",
                    default="config:behaviours.search_step", minimum=1.0, maximum=90.0),
              Param("max_steps", int, "count", "turns before giving up",
                    default="config:behaviours.search_max_steps", minimum=1, maximum=100),
              SETTLE)

    def after_look(self) -> Status:
        if self.bb.detections.garage_seen:
            return Status.SUCCESS
        if self.looks > self.params["max_steps"]:
            return self.fail("garage not found")
        return self.turn_to_offset(self.looks * self.params["step"])


@register
class TurnToMostYellow(_Stepping):
    """Turn until the garage's yellow is centred in the view, which shows the most of it:
    each look turns by the bearing of the yellow centroid, until within tolerance."""

    PARAMS = (Param("tolerance", float, "deg", "centred when the yellow is this close to "
                    "the image centre", default="config:behaviours.yellow_tolerance",
                    minimum=0.5, maximum=20.0),
              Param("max_looks", int, "count", "looks before giving up",
                    default="config:behaviours.yellow_looks", minimum=1, maximum=20),
              SETTLE)

    def after_look(self) -> Status:
        u = self.bb.detections.yellow_u
        if u is None:
            return self.fail("no yellow in view")
        camera = self.config.camera
        bearing = math.degrees(math.atan2(camera.cx - u, camera.fx))  # left positive
        if abs(bearing) <= self.params["tolerance"]:
            return Status.SUCCESS
        if self.looks >= self.params["max_looks"]:
            return Status.SUCCESS  # as centred as it gets: carry on
        return self.turn(bearing)


@register
class LookForSecondPillar(_Stepping):
    """With one pillar in view, turn a little each way to bring the other in (write-up:
    5 deg, twice each way); succeeds when two pillars are seen."""

    PARAMS = (Param("step", float, "deg", "turn between looks",
                    default="config:behaviours.wiggle_step", minimum=1.0, maximum=30.0),
              Param("count", int, "count", "turns each way",
                    default="config:behaviours.wiggle_count", minimum=1, maximum=10),
              SETTLE)

    def initialise(self) -> None:
        super().initialise()
        step, n = self.params["step"], self.params["count"]
        # Offsets from the start: out one way, over to the other, back to the start.
        self.plan = [step * k for k in range(1, n + 1)] + \
            [step * k for k in range(n - 1, -n - 1, -1)] + [step * k for k in range(-n + 1, 1)]

    def after_look(self) -> Status:
        if len(self.bb.detections.pillars) >= 2:
            return Status.SUCCESS
        if not self.plan:
            return self.fail("second pillar not found")
        return self.turn_to_offset(self.plan.pop(0))
