"""Localise against the simulated TurtleBot."""


from __future__ import annotations

from py_trees.common import Status

from tests.conftest import world_from
from tests.scene_sensing import WORLD, sensing_tree


def test_localise_waits_for_odometry_then_publishes_the_filtered_pose(config):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(WORLD), config)
    tree, root, reader = sensing_tree(config, sim)
    tree.tick()
    assert root.children[0].status == Status.RUNNING  # no odometry yet at t = 0
    for _ in range(10):
        sim.cmd_velocity(0.1, 0.0)
        sim.clock.sleep(0.1)
        tree.tick()
    assert root.status == Status.SUCCESS
    assert abs(reader.pose.x - sim.pose.x) < 0.01
