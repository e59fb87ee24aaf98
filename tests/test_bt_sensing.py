"""Localise and Perceive against the simulated TurtleBot."""

from __future__ import annotations

import math

import py_trees
from franklin_bt.behaviours.sensing import Localise, Perceive
from py_trees.common import Status

from franklin_bt import blackboard
from tests.conftest import world_from

WORLD = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [1.6, 0.1, 175]}
obstacles:
  - {position: [0.9, -0.35], colour: red}
"""


def sensing_tree(config, sim):
    blackboard.reset()
    root = py_trees.composites.Sequence("Sense", memory=False,
                                        children=[Localise("Localise"), Perceive("Perceive")])
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(robot=sim, clock=sim.clock, config=config)
    reader = py_trees.blackboard.Client(name="reader")
    for key in ("pose", "garage", "map", "detections"):
        reader.register_key(key=key, access=py_trees.common.Access.READ)
    return tree, root, reader


def test_localise_waits_for_odometry_then_publishes_the_filtered_pose(config):
    from franklin_bt.robot.simulated import SimulatedTurtlebot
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


def test_perceive_fills_map_and_garage_from_the_camera(config):
    from franklin_bt.robot.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(WORLD), config)
    tree, _, reader = sensing_tree(config, sim)
    for _ in range(5):
        sim.clock.sleep(0.1)
        tree.tick()
    assert reader.detections.garage_seen
    assert [(lm.colour, round(lm.x, 1), round(lm.y, 1)) for lm in reader.map.obstacles] == \
        [("red", 0.9, -0.3)] or abs(reader.map.obstacles[0].y + 0.35) < 0.03
    g = reader.garage
    assert g.gate_known
    assert math.hypot(g.pose.x - 1.6, g.pose.y - 0.1) < 0.03
