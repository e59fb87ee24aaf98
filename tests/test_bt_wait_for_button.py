"""WaitForButton on a scripted robot."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.testing import Harness, node


def test_wait_for_button_needs_a_press_after_it_starts(config):
    h = Harness(node("WaitForButton"), config)
    h.board.button.event(0, 1)  # pressed before the leaf ever ran: does not count
    h.board.button.presses = 0
    assert h.tick(5) == Status.RUNNING
    h.board.button.event(1, 1)
    assert h.tick() == Status.SUCCESS
