"""A robot driving straight at 0.3 m/s, blind to everything (a broken planner), under the
emergency stop: Localise, Perceive and the guarded drive, ticked with the simulator."""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour
from franklin_bt.behaviours.emergency_stop import EmergencyStop
from franklin_bt.behaviours.sensing import Localise, Perceive
from franklin_bt.bt import blackboard


class DriveOn(FranklinBehaviour):
    """Drives straight at a fixed speed, blind to everything."""

    WRITES = ("cmd_vel",)

    def update(self) -> Status:
        self.drive(0.3, 0.0)
        return Status.RUNNING


class BlindDrive:
    """The guarded tree on `sim`; `board` holds `keys` for the test to read."""

    def __init__(self, sim, config, keys: tuple[str, ...] = ("cmd_vel",)) -> None:
        blackboard.reset()
        self.sim = sim
        self.guard = EmergencyStop("EmergencyStop", DriveOn("DriveOn"))
        root = py_trees.composites.Sequence("Franklin", memory=False, children=[
            Localise("Localise"), Perceive("Perceive"), self.guard])
        self.tree = py_trees.trees.BehaviourTree(root)
        self.tree.setup(robot=sim, clock=sim.clock, config=config)
        self.board = py_trees.blackboard.Client(name="test")
        for key in keys:
            self.board.register_key(key=key, access=py_trees.common.Access.WRITE)

    def step(self) -> None:
        """One tick, its command sent, 0.1 s simulated (the runner's order)."""
        self.board.cmd_vel = (0.0, 0.0)
        self.tree.tick()
        self.sim.cmd_velocity(*self.board.cmd_vel)
        self.sim.advance(0.1)
