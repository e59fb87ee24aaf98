"""Conditions answer at once from the blackboard, and serve EternalGuard."""

from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.garage_estimation import GarageEstimate
from franklin_bt.geometry import Pose2D
from tests.harness import Harness, node, seen

GATE = GarageEstimate(Pose2D(2.0, 0.0, math.pi), 0.02, 0.05, "pillars", gate_views=1)
WALLS = GarageEstimate(Pose2D(2.0, 0.0, math.pi), 0.05, 0.1, "walls")


def check(name, config, params=None, **board):
    h = Harness(node(name, params), config)
    for key, value in board.items():
        setattr(h.writer, key, value)
    return h.tick()


def test_garage_seen(config):
    assert check("GarageSeen", config, detections=seen(garage=True)) == Status.SUCCESS
    assert check("GarageSeen", config, detections=seen(garage=False)) == Status.FAILURE


def test_pillars_seen(config):
    two = seen(pillars=((1, 0.2), (1, -0.3)))
    assert check("PillarsSeen", config, {"count": 2}, detections=two) == Status.SUCCESS
    one = seen(pillars=((1, 0.2),))
    assert check("PillarsSeen", config, {"count": 2}, detections=one) == Status.FAILURE
    assert check("PillarsSeen", config, {"count": 1}, detections=one) == Status.SUCCESS


def test_gate_known(config):
    assert check("GateKnown", config, garage=GATE) == Status.SUCCESS
    assert check("GateKnown", config, garage=WALLS) == Status.FAILURE
    assert check("GateKnown", config, garage=None) == Status.FAILURE


def test_close_to_garage(config):
    near = Pose2D(2.0 + 0.25 + 0.5, 0.0, 0.0)  # 0.5 m in front of the footprint
    assert check("CloseToGarage", config, {"distance": 0.65}, pose=near,
                 garage=WALLS) == Status.SUCCESS
    assert check("CloseToGarage", config, {"distance": 0.4}, pose=near,
                 garage=WALLS) == Status.FAILURE
    assert check("CloseToGarage", config, pose=near, garage=None) == Status.FAILURE


def test_at_goal(config):
    assert check("AtGoal", config, {"tolerance": 0.05}, pose=Pose2D(1.0, 0.03, 0),
                 goal=(1.0, 0.0)) == Status.SUCCESS
    assert check("AtGoal", config, {"tolerance": 0.05}, pose=Pose2D(1.0, 0.1, 0),
                 goal=(1.0, 0.0)) == Status.FAILURE
