"""PillarsSeen."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.testing import check, seen


def test_pillars_seen(config):
    two = seen(pillars=((1, 0.2), (1, -0.3)))
    assert check("PillarsSeen", config, {"count": 2}, detections=two) == Status.SUCCESS
    one = seen(pillars=((1, 0.2),))
    assert check("PillarsSeen", config, {"count": 2}, detections=one) == Status.FAILURE
    assert check("PillarsSeen", config, {"count": 1}, detections=one) == Status.SUCCESS
