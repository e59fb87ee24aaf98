"""What every franklin behaviour shares: the robot, clock and config from setup(), blackboard
keys declared by name, and one way to command the base."""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Status

from franklin_bt.bt.blackboard import declare, read_or
from franklin_bt.bt.node_spec import Param
from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D


class FranklinBehaviour(py_trees.behaviour.Behaviour):
    """A leaf with typed parameters (`PARAMS`, checked values in `self.params`) and declared
    keys (`READS`, `OPTIONAL_READS`, `WRITES`, on the blackboard client `self.bb`).

    `setup(robot=..., clock=..., config=...)` hands in the robot, the mission's clock and
    the config; the leaf commands the base by writing `cmd_vel`, which the runner sends
    after the tick, so a leaf that is halted or finished leaves the robot stopped.
    `docs/writing-behaviours.md` walks through writing one.
    """

    KIND = "behaviour"
    PARAMS: tuple[Param, ...] = ()
    READS: tuple[str, ...] = ()  # the tree must have a writer of each (tree loader)
    OPTIONAL_READS: tuple[str, ...] = ()  # read with read_or, where some node writes them
    WRITES: tuple[str, ...] = ()

    def __init__(self, name: str, params: dict[str, Any] | None = None,
                 remap: dict[str, str] | None = None) -> None:
        super().__init__(name=name)
        self.params = dict(params or {})
        self.bb = self.attach_blackboard_client(name=name)
        writes = self.WRITES if "failure_reason" in self.WRITES else \
            (*self.WRITES, "failure_reason")  # every leaf may say why it failed
        declare(self.bb, type(self).__name__, self.READS, writes, remap, self.OPTIONAL_READS)
        self.robot = None
        self.clock = None
        self.config: Config | None = None

    def setup(self, **kwargs: Any) -> None:
        self.robot = kwargs["robot"]
        self.clock = kwargs["clock"]
        self.config = kwargs["config"]

    def tick(self):
        """py_trees' tick; a leaf starting anew (not RUNNING) first drops what it said last
        time, so a message is never older than the leaf's current run."""
        if self.status != Status.RUNNING:
            self.feedback_message = ""
        yield from super().tick()

    def now(self) -> float:
        return self.clock.now()

    def drive(self, linear: float, angular: float) -> None:
        self.bb.cmd_vel = (float(linear), float(angular))

    def fail(self, reason: str) -> Status:
        """FAILURE, with the reason the mission reports if this ends it."""
        self.feedback_message = reason
        self.bb.failure_reason = reason
        return Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        if "cmd_vel" in self.WRITES:
            self.bb.cmd_vel = (0.0, 0.0)


def garage_pose(bb) -> Pose2D | None:
    """Where the garage estimate puts the garage; None before there is one."""
    garage = read_or(bb, "garage")
    return garage.pose if garage is not None else None


def gate_known(bb) -> bool:
    """The garage estimate includes a view in which both pillars formed the gate."""
    garage = read_or(bb, "garage")
    return garage is not None and garage.gate_known
