"""Conditions: SUCCESS or FAILURE at once from the blackboard. Each also serves as an
EternalGuard's condition through `check()`."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, gate_known, read_or
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register
from franklin_bt.core.garage_model import default_shape


class Condition(FranklinBehaviour):
    KIND = "condition"

    def check(self) -> bool:
        raise NotImplementedError

    def update(self) -> Status:
        return Status.SUCCESS if self.check() else Status.FAILURE


@register
class GarageSeen(Condition):
    """The newest frame shows the garage."""

    READS = ("detections",)

    def check(self) -> bool:
        return bool(read_or(self.bb, "detections")) and self.bb.detections.garage_seen


@register
class PillarsSeen(Condition):
    """The newest frame shows at least `count` pillars."""

    PARAMS = (Param("count", int, "count", "pillars needed", default=2, minimum=1, maximum=2),)
    READS = ("detections",)

    def check(self) -> bool:
        detections = read_or(self.bb, "detections")
        return detections is not None and len(detections.pillars) >= self.params["count"]


@register
class GateKnown(Condition):
    """The garage estimate includes a view of both pillars: the entrance is known."""

    READS = ("garage",)

    def check(self) -> bool:
        return gate_known(self.bb)


@register
class CloseToGarage(Condition):
    """The robot's centre is within `distance` of the estimated garage footprint."""

    PARAMS = (Param("distance", float, "m", "how close counts",
                    default="config:behaviours.close_to_garage"),)
    READS = ("pose", "garage")

    def check(self) -> bool:
        garage = read_or(self.bb, "garage")
        if garage is None:
            return False
        pose = self.bb.pose
        footprint = default_shape().footprint(garage.pose)
        return footprint.distance(pose.x, pose.y) <= self.params["distance"]


@register
class AtGoal(Condition):
    """The robot is within `tolerance` of the goal."""

    PARAMS = (Param("tolerance", float, "m", "how close counts",
                    default="config:behaviours.arrival_tolerance"),)
    READS = ("pose", "goal")

    def check(self) -> bool:
        goal = read_or(self.bb, "goal")
        if goal is None:
            return False
        pose = self.bb.pose
        return math.hypot(goal[0] - pose.x, goal[1] - pose.y) <= self.params["tolerance"]
