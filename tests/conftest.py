"""Shared fixtures: the default config and small worlds written inline."""

from __future__ import annotations

import textwrap

import pytest

from franklin_bt.core.config import load_config
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.robot.sim.world import World, parse_world_text


@pytest.fixture(scope="session")
def config():
    return load_config()


# s: a robot standing still has its first colour frame and cloud by then (the first cloud
# is captured at 1/15 s and arrives up to 0.12 s later)
FIRST_FRAMES = 0.2


def world_from(text: str, source: str = "test.yaml") -> World:
    return parse_world_text(textwrap.dedent(text), source)


@pytest.fixture
def make_sim(config):
    def make(text: str, seed: int | None = None) -> SimulatedTurtlebot:
        return SimulatedTurtlebot(world_from(text), config, seed=seed)
    return make


NOISELESS = """
sensors: {depth_noise: 0.0, depth_dropout: 0.0, registration_shift: [0, 0], colour_jitter: 4}
odometry: {scale_error: 0.0, yaw_drift: 0.0}
"""
