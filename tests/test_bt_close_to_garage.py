"""CloseToGarage."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import check

WALLS = GarageEstimate(Pose2D(2.0, 0.0, math.pi), 0.05, 0.1, "walls")


def test_close_to_garage(config):
    near = Pose2D(2.0 + 0.25 + 0.5, 0.0, 0.0)  # 0.5 m in front of the footprint
    assert check("CloseToGarage", config, {"distance": 0.65}, pose=near,
                 garage=WALLS) == Status.SUCCESS
    assert check("CloseToGarage", config, {"distance": 0.4}, pose=near,
                 garage=WALLS) == Status.FAILURE
    assert check("CloseToGarage", config, pose=near, garage=None) == Status.FAILURE
