"""The plugin's leaves tested with franklin_bt's testing kit alone: the `config` and
`harness` fixtures come from its pytest plugin, nothing from franklin_bt's checkout."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from franklin_bt.core.errors import InputError
from franklin_bt.testing import NOISELESS, Harness, check, node, run_scene


def test_spins_the_turns_asked_and_counts_them(harness):
    h = harness("SpinInPlace", {"turns": 1.0})
    assert h.run(max_ticks=200) == Status.SUCCESS
    assert h.read("spin_turns") == pytest.approx(1.0, abs=0.01)
    assert abs(h.pose.yaw) < math.radians(2.0)  # back where it started
    assert h.command == (0.0, 0.0)


def test_the_turn_rate_comes_from_the_config_section_and_can_be_overridden(config):
    h = Harness(node("SpinInPlace", config=config), config)
    h.tick()
    assert h.command[1] == pytest.approx(config.spin.turn_rate)
    slow = config.with_values({"spin.turn_rate": 0.5})
    h = Harness(node("SpinInPlace", config=slow), slow)
    h.tick()
    assert h.command[1] == pytest.approx(0.5)


def test_a_value_a_tree_could_not_give_is_refused_naming_the_parameter(config):
    with pytest.raises(InputError, match=r"SpinInPlace\.turns: expected at least 0\.25"):
        node("SpinInPlace", {"turns": 0.1}, config)
    with pytest.raises(InputError, match="unknown parameter of SpinInPlace"):
        node("SpinInPlace", {"speed": 1.0}, config)


def test_the_condition_reads_the_plugins_own_key(config):
    assert check("SpunAtLeast", config, {"turns": 0.9}, spin_turns=0.95) == Status.SUCCESS
    assert check("SpunAtLeast", config, {"turns": 0.9}, spin_turns=0.5) == Status.FAILURE


WORLD = """
version: 1
robot: {pose: [0, 0, 30]}
garage: {pose: [1.6, 0.1, 175]}
""" + NOISELESS


def test_on_the_simulated_turtlebot_it_turns_once_and_stops(config):
    scene = run_scene(node("SpinInPlace", {"turns": 1.0}, config), WORLD, config, seconds=10.0)
    assert scene.status == "success"
    turned = math.degrees(scene.robot.pose.yaw) - 30.0
    assert abs((turned + 180.0) % 360.0 - 180.0) < 8.0  # a whole turn, within the ramp's lag
    assert not scene.robot.contacts
