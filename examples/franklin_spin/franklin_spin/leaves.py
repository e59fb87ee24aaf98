"""The plugin's leaves and key. franklin_bt imports this module through the entry point
`franklin_bt.behaviours`; importing it registers the nodes and declares the key."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, read_or
from franklin_bt.behaviours.conditions import Condition
from franklin_bt.bt.blackboard import Key, declare_keys
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register
from franklin_bt.core.geometry import wrap_angle

declare_keys({
    "spin_turns": Key("float", "SpinInPlace",
                      "full turns the running or last SpinInPlace has made, from the pose"),
})


@register
class SpinInPlace(FranklinBehaviour):
    """Turn on the spot by a number of turns, counted from the filtered pose, easing in at
    the end.

    SUCCESS once the turn is done; while it runs, `spin_turns` says how far it is."""

    PARAMS = (
        Param("turns", float, "turn", "how many full turns", default="config:spin.turns"),
        Param("rate", float, "rad/s", "turn rate before easing in",
              default="config:spin.turn_rate"),
    )
    READS = ("pose",)
    WRITES = ("cmd_vel", "spin_turns")

    def initialise(self) -> None:
        self.last_yaw = self.bb.pose.yaw
        self.turned = 0.0  # rad, however the pose wraps
        self.bb.spin_turns = 0.0

    def update(self) -> Status:
        yaw = self.bb.pose.yaw
        self.turned += abs(wrap_angle(yaw - self.last_yaw))
        self.last_yaw = yaw
        self.bb.spin_turns = self.turned / math.tau
        remaining = self.params["turns"] * math.tau - self.turned
        settings = self.config.spin
        if remaining <= math.radians(settings.finish_tolerance):
            self.drive(0.0, 0.0)
            return Status.SUCCESS
        rate = min(self.params["rate"],
                   max(settings.min_turn_rate, settings.slow_down_gain * remaining))
        self.drive(0.0, rate)
        self.feedback_message = f"{self.bb.spin_turns:.2f} of {self.params['turns']:g} turns"
        return Status.RUNNING


@register
class SpunAtLeast(Condition):
    """The last SpinInPlace has made at least `turns` turns."""

    PARAMS = (Param("turns", float, "turn", "turns needed", required=True, minimum=0.0,
                    maximum=5.0),)
    READS = ("spin_turns",)

    def check(self) -> bool:
        return read_or(self.bb, "spin_turns", 0.0) >= self.params["turns"]
