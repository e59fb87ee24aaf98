"""GarageSeen."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.testing import check, seen


def test_garage_seen(config):
    assert check("GarageSeen", config, detections=seen(garage=True)) == Status.SUCCESS
    assert check("GarageSeen", config, detections=seen(garage=False)) == Status.FAILURE
