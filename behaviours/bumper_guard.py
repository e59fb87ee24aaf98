"""The bumper guard: on contact, stop everything below it in the same tick."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from franklin_bt.behaviours.base import garage_pose, read_or
from franklin_bt.bt.blackboard import declare
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register


@register
class BumperGuard(py_trees.decorators.Decorator):
    """On a bumper press the robot is stopped at once, the child is halted and the guard
    fails with reason `bumper`; with `recovery: back_off` it first backs up and restarts
    the child, at most `retries` times."""

    KIND = "decorator"
    PARAMS = (Param("recovery", str, "name", "what to do on contact", default="none",
                    choices=("none", "back_off")),
              Param("retries", int, "count", "recoveries before failing",
                    default="config:behaviours.bumper_retries"),
              Param("back_off_distance", float, "m", "how far to back up",
                    default="config:behaviours.bumper_back_off_distance"),
              Param("back_off_speed", float, "m/s", "how fast to back up",
                    default="config:behaviours.reverse_speed"))
    READS = ("bumper",)
    OPTIONAL_READS = ("pose", "map", "garage")  # what is known behind, where there is a map
    WRITES = ("cmd_vel", "failure_reason")

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour,
                 params: dict | None = None, remap: dict[str, str] | None = None) -> None:
        super().__init__(name=name, child=child)
        self.params = dict(params or {})
        self.bb = self.attach_blackboard_client(name=name)
        declare(self.bb, type(self).__name__, self.READS, self.WRITES, remap,
                self.OPTIONAL_READS)
        self.robot = None
        self.clock = None
        self.recoveries = 0
        self.backing_until: float | None = None

    def setup(self, **kwargs) -> None:
        self.robot = kwargs["robot"]
        self.clock = kwargs["clock"]

    def initialise(self) -> None:
        self.seen_presses = self.bb.bumper.presses
        self.recoveries = 0
        self.backing_until = None

    def tick(self):
        """As py_trees' Decorator.tick, but the child is not ticked on a tick that starts
        with a press pending, nor while backing off: it must not drive one more step."""
        if self.status != Status.RUNNING:
            self.initialise()
        if self.backing_until is None and self._pressed():
            self._contact()
        if self.backing_until is None:
            yield from self.decorated.tick()
        new_status = self.update()
        if new_status != Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self

    def _pressed(self) -> bool:
        return self.bb.bumper.presses > self.seen_presses or bool(self.bb.bumper.pressed)

    def _contact(self) -> None:
        self.robot.cmd_velocity(0.0, 0.0)
        self.bb.cmd_vel = (0.0, 0.0)
        if self.decorated.status == Status.RUNNING:
            self.decorated.stop(Status.INVALID)
        self.seen_presses = self.bb.bumper.presses
        if self.params.get("recovery") == "back_off" and self.recoveries < self.params["retries"]:
            self.recoveries += 1
            distance = self.params["back_off_distance"]
            if not self._clear_behind(distance):
                distance = 0.0  # something known behind: stopped is as far as it goes
            self.backing_until = self.clock.now() + distance / self.params["back_off_speed"]
        else:
            self.backing_until = -1.0  # failed

    def _clear_behind(self, distance: float) -> bool:
        world_map, pose = read_or(self.bb, "map"), read_or(self.bb, "pose")
        if world_map is None or pose is None:
            return True  # no map yet: nothing is known behind
        return world_map.clear_behind(pose, distance, garage_pose(self.bb))

    def update(self) -> Status:
        if self.backing_until is None and self._pressed():
            self._contact()
        if self.backing_until is not None:
            if self.backing_until < 0:
                self.bb.failure_reason = "bumper"
                self.feedback_message = "bumper pressed: stopped"
                return Status.FAILURE
            if self.clock.now() < self.backing_until:
                self.bb.cmd_vel = (-self.params["back_off_speed"], 0.0)
                self.feedback_message = "backing off after contact"
                return Status.RUNNING
            self.backing_until = None
            self.bb.cmd_vel = (0.0, 0.0)
            return Status.RUNNING  # the child starts again next tick
        return self.decorated.status
