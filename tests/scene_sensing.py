"""The sensing leaves on their own against the simulated TurtleBot."""

from __future__ import annotations

import py_trees

from franklin_bt.behaviours.sensing import Localise, Perceive
from franklin_bt.bt import blackboard

WORLD = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [1.6, 0.1, 175]}
obstacles:
  - {position: [0.9, -0.35], colour: red}
"""

THREE_CYLINDERS = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [2.2, 0.9, 180]}
obstacles:
  - {position: [1.0, -0.3], colour: red}
  - {position: [1.6, 0.25], colour: blue}
  - {position: [0.8, 0.35], colour: green}
"""


def sensing_tree(config, sim):
    blackboard.reset()
    root = py_trees.composites.Sequence("Sense", memory=False,
                                        children=[Localise("Localise"), Perceive("Perceive")])
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup(robot=sim, clock=sim.clock, config=config)
    reader = py_trees.blackboard.Client(name="reader")
    for key in ("pose", "garage", "map", "detections", "garage_heading"):
        reader.register_key(key=key, access=py_trees.common.Access.READ)
    return tree, root, reader
