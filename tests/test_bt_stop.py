"""Stop on a scripted robot."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.testing import Harness, node


def test_stop_runs_until_the_robot_is_at_rest(config):
    h = Harness(node("Stop"), config)
    h.writer.velocity = (0.2, 0.0)
    h.tree.tick()
    assert h.behaviour.status == Status.RUNNING and h.command == (0.0, 0.0)
    h.writer.velocity = (0.001, 0.0)
    h.tree.tick()
    assert h.behaviour.status == Status.SUCCESS
