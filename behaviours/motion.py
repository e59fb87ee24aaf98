"""Leaves that move the base by a fixed amount, or stop it."""

from __future__ import annotations

import math
from typing import ClassVar

from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, garage_pose, read_or
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register
from franklin_bt.skills.control import TurnInPlace


@register
class TurnBy(FranklinBehaviour):
    """Turn in place by an angle (counter-clockwise positive)."""

    PARAMS = (Param("angle", float, "deg", "how far to turn", required=True,
                    minimum=-360.0, maximum=360.0),)
    READS = ("pose",)
    WRITES = ("cmd_vel",)

    def initialise(self) -> None:
        self.turn = TurnInPlace(self.bb.pose.yaw + math.radians(self.params["angle"]),
                                self.config)

    def update(self) -> Status:
        cmd = self.turn.step(self.bb.pose, self.now())
        self.drive(cmd.linear, cmd.angular)
        return Status.SUCCESS if cmd.done else Status.RUNNING


@register
class BackUp(FranklinBehaviour):
    """Reverse straight by a distance (odometry): room to turn and look after a failure.
    Nothing behind the robot is seen, so the distance is short and the speed slow."""

    PARAMS = (Param("distance", float, "m", "how far to reverse",
                    default="config:behaviours.back_up_distance"),
              Param("speed", float, "m/s", "how fast", default="config:behaviours.reverse_speed"))
    READS = ("pose", "map", "garage")
    WRITES = ("cmd_vel",)

    def initialise(self) -> None:
        self.start = self.bb.pose
        world_map = read_or(self.bb, "map")
        self.blocked = world_map is not None and not world_map.clear_behind(
            self.start, self.params["distance"], garage_pose(self.bb))

    def update(self) -> Status:
        p = self.bb.pose
        if self.blocked:  # something known behind: turning and looking will have to do
            self.feedback_message = "an obstacle behind: not backing up"
            return Status.SUCCESS
        if math.hypot(p.x - self.start.x, p.y - self.start.y) >= self.params["distance"]:
            self.drive(0.0, 0.0)
            return Status.SUCCESS
        self.drive(-self.params["speed"], 0.0)
        return Status.RUNNING


@register
class Stop(FranklinBehaviour):
    """Command zero velocity until the filtered speed says the robot is at rest."""

    PARAMS = (Param("speed", float, "m/s", "below this the robot counts as stopped",
                    default="config:behaviours.stopped_speed"),)
    READS = ("velocity",)
    WRITES = ("cmd_vel",)

    def update(self) -> Status:
        self.drive(0.0, 0.0)
        linear, angular = self.bb.velocity
        at_rest = abs(linear) <= self.params["speed"] and abs(angular) <= 0.02
        return Status.SUCCESS if at_rest else Status.RUNNING


@register
class Beep(FranklinBehaviour):
    """Play one of the Kobuki's sounds."""

    SOUNDS: ClassVar[dict[str, int]] = {"on": 0, "off": 1, "recharge": 2, "button": 3, "error": 4,
              "cleaning_start": 5, "cleaning_end": 6}
    PARAMS = (Param("sound", str, "name", "which sound", default="cleaning_end",
                    choices=tuple(SOUNDS)),)

    def update(self) -> Status:
        self.robot.play_sound(self.SOUNDS[self.params["sound"]])
        return Status.SUCCESS


@register
class WaitForButton(FranklinBehaviour):
    """Running until a button is pressed after this leaf starts (the run starts then)."""

    READS = ("button",)

    def initialise(self) -> None:
        self.start_count = self.bb.button.presses

    def update(self) -> Status:
        if self.bb.button.presses > self.start_count:
            return Status.SUCCESS
        self.feedback_message = "press the robot's button to start"
        return Status.RUNNING
