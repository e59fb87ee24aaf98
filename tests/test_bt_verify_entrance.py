"""VerifyEntrance on a scripted robot."""


from __future__ import annotations

import math

from py_trees.common import Status

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import Harness, node, pillars_in_view, seen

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


def test_verify_fails_when_the_pillars_are_not_where_the_estimate_puts_them(config):
    """Seed 11 #15 + push: the push turned the odometry frame, the gate estimate went 22 cm
    off, and the robot stood at a staging point from which both pillars never fit the view
    together. Seeing them elsewhere, the check fails so that the recovery plans again."""
    x, y = staging(config)
    wrong = GarageEstimate(Pose2D(GARAGE.x + 0.2, GARAGE.y, GARAGE.yaw), 0.02, 0.05, "pillars",
                           gate_views=1)
    h = Harness(node("VerifyEntrance"), config, Pose2D(x, y, 1.5), view=view)
    h.writer.garage = wrong
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message == "the gate is 20 cm from where the map put it"
    assert h.command == (0.0, 0.0)


def test_close_in_front_of_the_gate_each_pillar_is_looked_at_in_turn(config):
    """An obstacle kept the staging point 0.22 m from the entrance: the pillars do not fit
    one view, so the robot turns to each and both must show where the estimate says."""
    x, y = GARAGE.transform(default_shape().outer_depth / 2 + 0.22, 0)
    h = Harness(node("VerifyEntrance"), config, Pose2D(x, y, GARAGE.yaw + 1.5), view=view)
    h.writer.garage = GATE
    shown = set()
    for _ in range(600):
        status = h.tick()
        shown.add(len(view(h.pose).pillars))
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
    assert 2 not in shown  # never both at once: each was looked at on its own
    assert h.behaviour.confirmed == {0, 1}


def test_close_in_a_misplaced_gate_is_not_confirmed(config):
    x, y = GARAGE.transform(default_shape().outer_depth / 2 + 0.22, 0)
    wrong = GarageEstimate(Pose2D(GARAGE.x, GARAGE.y + 0.15, GARAGE.yaw), 0.02, 0.05,
                           "pillars", gate_views=1)
    h = Harness(node("VerifyEntrance", {"max_turns": 4}), config,
                Pose2D(x, y, GARAGE.yaw + 1.5), view=view)
    h.writer.garage = wrong
    assert h.run() == Status.FAILURE
    assert h.behaviour.feedback_message == "entrance not confirmed"


def test_close_in_both_pillars_are_confirmed_against_one_estimate(config):
    """The inner walls may realign the estimate between two looks: a pillar confirmed
    against the old estimate does not count for the new one."""
    x, y = GARAGE.transform(default_shape().outer_depth / 2 + 0.22, 0)
    h = Harness(node("VerifyEntrance"), config, Pose2D(x, y, GARAGE.yaw + 1.5), view=view)
    h.writer.garage = GATE
    moved = GarageEstimate(Pose2D(GARAGE.x, GARAGE.y + 0.07, GARAGE.yaw), 0.02, 0.05,
                           "aligned", gate_views=1)
    for _ in range(600):
        status = h.tick()
        if len(h.behaviour.confirmed) == 1 and h.writer.garage is GATE:
            h.writer.garage = moved  # realigned after the first pillar was confirmed
            h.tick()
            assert h.behaviour.confirmed != {0, 1}
        if status != Status.RUNNING:
            break
    assert status == Status.SUCCESS
    assert h.behaviour.confirmed_against == default_shape().pillar_centres(moved.pose)


def test_verify_fails_when_the_map_shows_an_obstacle_on_the_way_in(config):
    """The staging point was chosen before an obstacle near the entrance was mapped, and
    the robot stopped at the free cell nearest it: with the way in blocked from there, the
    attempt fails so that the recovery chooses the staging point again."""
    from franklin_bt.testing import with_map

    x, y = staging(config)
    for obstacles, expected in (([], Status.SUCCESS),
                                ([("red", *GARAGE.transform(0.25 + 0.35, 0.03))],
                                 Status.FAILURE)):
        h = Harness(node("VerifyEntrance"), config, Pose2D(x, y, 1.5), view=view)
        h.writer.garage = GATE
        with_map(h, obstacles)
        assert h.run() == expected
    assert h.behaviour.feedback_message == "an obstacle stands on the way into the garage"
