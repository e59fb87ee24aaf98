"""VerifyEntrance on a scripted robot."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.garage_estimation import GarageEstimate
from franklin_bt.garage_model import default_shape
from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node, pillars_in_view, seen

GARAGE = Pose2D(1.5, 0.3, math.radians(170))
PILLARS = list(default_shape().pillar_centres(GARAGE))


GATE = GarageEstimate(GARAGE, 0.02, 0.05, "pillars", gate_views=1)
def view(pose):
    return seen(pillars=tuple(pillars_in_view(pose, PILLARS)))


def staging(config):
    x, y = GARAGE.transform(default_shape().outer_depth / 2 + config.goals.staging_distance, 0)
    return x, y


def test_verify_faces_the_gate_and_sees_both_pillars(config):
    x, y = staging(config)
    h = Harness(node("VerifyEntrance"), config, Pose2D(x, y, 1.5), view=view)
    h.writer.garage = GATE
    assert h.run() == Status.SUCCESS
    assert len(view(h.pose).pillars) == 2


def test_verify_gives_up_when_no_pillar_shows(config):
    h = Harness(node("VerifyEntrance", {"max_turns": 3}), config, view=lambda p: seen())
    h.writer.garage = GATE
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message == "entrance not confirmed"
