"""DriveAroundGarage on a scripted robot."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from tests.harness import Harness, node, pillars_in_view, seen, with_map

GARAGE = Pose2D(2.5, 0.0, math.pi)  # entrance facing the robot at the origin
GATE = GarageEstimate(GARAGE, 0.02, 0.05, "pillars", gate_views=1)


def test_drive_around_garage_reaches_the_entrance_side(config):
    pillars = default_shape().pillar_centres(GARAGE)

    def view(pose):  # the garage's walls hide the pillars unless seen from the front
        in_front = GARAGE.inverse_transform(pose.x, pose.y)[0] > default_shape().outer_depth / 2
        return seen(pillars=tuple(pillars_in_view(pose, list(pillars))) if in_front else ())

    start = Pose2D(2.5 + 1.0, 0.2, math.pi)  # behind the garage, looking at its back
    h = Harness(node("DriveAroundGarage"), config, start, view=view, gate=GATE)
    with_map(h)
    h.writer.garage = GarageEstimate(Pose2D(2.5, 0.0, 0.0), 0.05, 0.1, "wall")  # entrance
    # unknown: the one-wall guess has it facing away
    status = h.run(max_ticks=2000)
    assert status == Status.SUCCESS
    assert len(view(h.pose).pillars) == 2
    assert h.pose.x < 2.5  # went round to the entrance side
