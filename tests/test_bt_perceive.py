"""Perceive against the simulated TurtleBot."""


from __future__ import annotations

import math

from franklin_bt.testing import sensing_tree, world_from
from tests.scene_sensing import WORLD


def test_perceive_fills_map_and_garage_from_the_camera(config):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(WORLD), config)
    tree, _, reader = sensing_tree(config, sim)
    for _ in range(5):
        sim.clock.sleep(0.1)
        tree.tick()
    assert reader.detections.garage_seen
    (red,) = reader.map.obstacles  # the one cylinder, and nothing else
    assert red.colour == "red" and math.hypot(red.x - 0.9, red.y + 0.35) < 0.03
    g = reader.garage
    assert g.gate_known
    assert math.hypot(g.pose.x - 1.6, g.pose.y - 0.1) < 0.03
    # The yellow's centroid is near the garage's centre, 3.6 deg left.
    assert abs(math.degrees(reader.garage_heading) - 3.6) < 3.0


def test_a_frame_read_again_as_a_new_array_is_not_new_and_not_frozen(config):
    """As robolab hands out a fresh array on every call: the stamp says it is the frame
    already processed, so it is neither processed again nor taken for a frozen camera."""
    import py_trees

    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    class CopyingRobot(SimulatedTurtlebot):
        def get_rgb_image(self):
            image = super().get_rgb_image()
            return None if image is None else image.copy()

    sim = CopyingRobot(world_from(WORLD), config)
    tree, root, _ = sensing_tree(config, sim)
    perceive = root.children[1]
    sim.clock.sleep(0.3)
    tree.tick()
    first = py_trees.blackboard.Blackboard.storage["/detections_time"]
    tree.tick()  # the same message again, in a new array
    assert perceive.feedback_message != "camera frozen"
    sim.clock.sleep(0.1)
    tree.tick()
    assert perceive.feedback_message != "camera frozen"
    assert py_trees.blackboard.Blackboard.storage["/detections_time"] > first
