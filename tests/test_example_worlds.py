"""The worlds shipped with the package load and are solvable."""

from __future__ import annotations

from importlib import resources

import pytest

from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import load_world

EXAMPLES = sorted(p.name for p in resources.files("franklin_bt.worlds").iterdir()
                  if p.name.endswith(".yaml"))


def test_there_are_examples():
    assert len(EXAMPLES) >= 4


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_is_valid_and_solvable(name, config):
    world = load_world(str(resources.files("franklin_bt.worlds").joinpath(name)), config)
    assert is_solvable(world, config)
