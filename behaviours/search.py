"""Leaves that turn in steps and look: finding the garage, centring on it, finding the
second pillar."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.behaviours.base import gate_known, read_or
from franklin_bt.behaviours.turn_and_look import SETTLE, TurnAndLook
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register


@register
class SearchRotate(TurnAndLook):
    """Turn in steps until the garage is seen (write-up: 20 deg)."""

    PARAMS = (Param("step", float, "deg", "turn between looks",
                    default="config:behaviours.search_step"),
              Param("max_steps", int, "count", "turns before giving up",
                    default="config:behaviours.search_max_steps"),
              SETTLE)

    def after_look(self) -> Status:
        if self.bb.detections.garage_seen:
            return Status.SUCCESS
        if self.looks > self.params["max_steps"]:
            return self.fail("garage not found")
        return self.turn_to_offset(self.looks * self.params["step"])


@register
class TurnToMostYellow(TurnAndLook):
    """Turn until the garage's yellow is centred in the view, which shows the most of it:
    each look turns by the bearing of the yellow centroid, until within tolerance."""

    PARAMS = (Param("tolerance", float, "deg", "centred when the yellow is this close to "
                    "the image centre", default="config:behaviours.yellow_tolerance"),
              Param("max_looks", int, "count", "looks before giving up",
                    default="config:behaviours.yellow_looks"),
              SETTLE)

    READS = (*TurnAndLook.READS, "garage_heading")

    def initialise(self) -> None:
        super().initialise()
        self.turned_back = False

    def after_look(self) -> Status:
        u = self.bb.detections.yellow_u
        if u is None:
            # The view may have turned away since (a wiggle for a pillar): face the garage
            # where it was last seen, once, before giving up.
            heading = read_or(self.bb, "garage_heading")
            if heading is None or self.turned_back:
                return self.fail("no yellow in view")
            self.turned_back = True
            self.turner.begin_heading(heading)
            return Status.RUNNING
        camera = self.config.camera
        bearing = math.degrees(math.atan2(camera.cx - u, camera.fx))  # left positive
        if abs(bearing) <= self.params["tolerance"]:
            return Status.SUCCESS
        if self.looks >= self.params["max_looks"]:
            return Status.SUCCESS  # as centred as it gets: carry on
        return self.turn(bearing)


@register
class LookForSecondPillar(TurnAndLook):
    """With one pillar in view, turn a little each way to bring the other in (write-up:
    5 deg, twice each way); succeeds once both pillars have shown the gate."""

    PARAMS = (Param("step", float, "deg", "turn between looks",
                    default="config:behaviours.wiggle_step"),
              Param("count", int, "count", "turns each way",
                    default="config:behaviours.wiggle_count"),
              SETTLE)

    def initialise(self) -> None:
        super().initialise()
        step, n = self.params["step"], self.params["count"]
        # Offsets from the start: out one way, over to the other, back to the start.
        self.plan = [step * k for k in range(1, n + 1)] + \
            [step * k for k in range(n - 1, -n - 1, -1)] + [step * k for k in range(-n + 1, 1)]

    READS = (*TurnAndLook.READS, "garage")

    def after_look(self) -> Status:
        if gate_known(self.bb):
            return Status.SUCCESS
        if not self.plan:
            return self.fail("second pillar not found")
        return self.turn_to_offset(self.plan.pop(0))


@register
class LookAround(TurnAndLook):
    """A full turn in steps, looking after each: the map and the garage estimate are
    refreshed all round before the task is tried again."""

    PARAMS = (Param("step", float, "deg", "turn between looks",
                    default="config:behaviours.look_around_step"),
              SETTLE)

    def after_look(self) -> Status:
        offset = self.looks * self.params["step"]
        if offset > 360.0 + 1e-6:
            return Status.SUCCESS
        return self.turn_to_offset(offset)
