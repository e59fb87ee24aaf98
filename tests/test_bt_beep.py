"""Beep on a scripted robot."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.testing import Harness, node


def test_beep_plays_the_named_sound(config):
    h = Harness(node("Beep", {"sound": "error"}), config)
    assert h.tick() == Status.SUCCESS
    assert h.robot.sounds == [4]
