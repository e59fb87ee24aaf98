"""Perceive against the simulated TurtleBot."""


from __future__ import annotations

import math

from tests.conftest import world_from
from tests.scene_sensing import WORLD, sensing_tree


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
    # The yellow's centroid is near the garage's centre, 3.6 deg left.
    assert abs(math.degrees(reader.garage_heading) - 3.6) < 3.0
