"""pytest fixtures of franklin_bt's testing kit, registered through the `pytest11` entry
point: any test run where franklin_bt is installed has them, a plugin package's too.

- `config`: the default config (franklin's parameters and every plugin section), once a
  session.
- `make_sim(world_yaml, seed=None)`: the simulated TurtleBot in a world written inline.
- `harness(name_or_node, params=None, **options)`: a `Harness` ticking a node built by
  name with a tree file's checks (or one given), on the `config` fixture.

Everything heavy is imported when a fixture is first used, so a test run that uses none
of them pays nothing for the plugin.
"""

from __future__ import annotations

from typing import Any

import pytest


@pytest.fixture(scope="session")
def config():
    from franklin_bt.core.config import load_config

    return load_config()


@pytest.fixture
def make_sim(config):
    from franklin_bt.testing.scene import simulated_robot

    def make(text: str, seed: int | None = None):
        return simulated_robot(text, config, seed)
    return make


@pytest.fixture
def harness(config):
    from franklin_bt.testing.harness import Harness, node

    def make(behaviour: Any, params: dict[str, Any] | None = None, **options: Any) -> Harness:
        built = node(behaviour, params, config) if isinstance(behaviour, str) else behaviour
        return Harness(built, config, **options)
    return make
