"""franklin_bt.testing builds nodes as a tree file does and runs short scenes on the real
simulated TurtleBot; its fixtures reach every test through the pytest plugin alone."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from franklin_bt.core.errors import InputError
from franklin_bt.testing import NOISELESS, node, run_scene


def test_a_node_is_built_with_a_tree_files_checks_and_defaults(config):
    turn = node("SearchRotate", {"step": 30}, config)
    assert turn.params == {"step": 30.0, "max_steps": config.behaviours.search_max_steps,
                           "settle": config.behaviours.settle_time}
    with pytest.raises(InputError, match=r"SearchRotate\.step: expected at most 90 deg"):
        node("SearchRotate", {"step": 120}, config)
    with pytest.raises(InputError, match=r"unknown parameter of SearchRotate \(its parameters: "
                       r"max_steps, settle, step\)"):
        node("SearchRotate", {"steps": 3}, config)
    with pytest.raises(InputError, match="required parameter of TurnBy is missing"):
        node("TurnBy", {}, config)


def test_the_harness_fixture_ticks_a_node_built_by_name(harness):
    h = harness("TurnBy", {"angle": 90})
    assert h.run(max_ticks=100) == Status.SUCCESS
    assert math.degrees(h.pose.yaw) == pytest.approx(90.0, abs=1.5)


def test_a_scene_runs_the_node_on_the_simulated_turtlebot(config):
    world = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.6, 0.1, 175]}\n" + NOISELESS
    scene = run_scene(node("TurnBy", {"angle": 90}, config), world, config, seconds=6.0)
    assert scene.status == "success"
    assert math.degrees(scene.robot.pose.yaw) == pytest.approx(90.0, abs=3.0)
    assert scene.outcome.board["pose"] is not None  # Localise ran before it on every tick
    assert scene.robot.commands[-1][1:] == (0.0, 0.0)  # left stopped
