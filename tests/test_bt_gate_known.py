"""GateKnown."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import check

GATE = GarageEstimate(Pose2D(2.0, 0.0, math.pi), 0.02, 0.05, "pillars", gate_views=1)
WALLS = GarageEstimate(Pose2D(2.0, 0.0, math.pi), 0.05, 0.1, "walls")


def test_gate_known(config):
    assert check("GateKnown", config, garage=GATE) == Status.SUCCESS
    assert check("GateKnown", config, garage=WALLS) == Status.FAILURE
    assert check("GateKnown", config, garage=None) == Status.FAILURE
