"""Worlds for the sensing leaves on their own against the simulated TurtleBot
(franklin_bt.testing.sensing_tree)."""

from __future__ import annotations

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
