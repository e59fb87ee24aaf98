"""AtGoal."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import check


def test_at_goal(config):
    assert check("AtGoal", config, {"tolerance": 0.05}, pose=Pose2D(1.0, 0.03, 0),
                 goal=(1.0, 0.0)) == Status.SUCCESS
    assert check("AtGoal", config, {"tolerance": 0.05}, pose=Pose2D(1.0, 0.1, 0),
                 goal=(1.0, 0.0)) == Status.FAILURE
