"""DriveAroundGarage on a scripted robot."""


from __future__ import annotations

import math

import numpy as np
import pytest
from py_trees.common import Status

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.testing import Harness, node, pillars_in_view, seen, with_map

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


def room(world_map, x0: float, x1: float, y0: float, y1: float) -> None:
    """Room walls of no colour, in the map's depth layer."""
    res = world_map.layer.res
    for x in np.arange(x0, x1 + res, res):
        world_map.add_hazard(float(x), y0)
        world_map.add_hazard(float(x), y1)
    for y in np.arange(y0, y1 + res, res):
        world_map.add_hazard(x0, float(y))
        world_map.add_hazard(x1, float(y))


def test_legs_the_walls_leave_no_way_to_are_skipped_for_the_next_one_round(config):
    """The garage stands against the room's wall on the side the short way round goes:
    the legs beyond it are skipped, and the robot goes on round the other side."""
    pillars = default_shape().pillar_centres(GARAGE)

    def view(pose):
        in_front = GARAGE.inverse_transform(pose.x, pose.y)[0] > default_shape().outer_depth / 2
        return seen(pillars=tuple(pillars_in_view(pose, list(pillars))) if in_front else ())

    start = Pose2D(3.5, 0.1, math.pi)  # behind the garage; the short way is past the wall
    h = Harness(node("DriveAroundGarage"), config, start, view=view, gate=GATE)
    room(with_map(h), 0.0, 4.5, -2.0, 0.35)  # 6 cm above the garage's side
    h.writer.garage = GarageEstimate(Pose2D(2.5, 0.0, 0.0), 0.05, 0.1, "wall")
    status = h.run(max_ticks=3000)
    assert status == Status.SUCCESS
    assert len(view(h.pose).pillars) == 2 and h.pose.x < 2.25


def test_a_garage_walled_in_all_round_has_no_way_round(config):
    """The robot shut in a box 1.7 m behind the garage: no leg round it can be reached."""
    start = Pose2D(4.6, 0.0, math.pi)
    h = Harness(node("DriveAroundGarage"), config, start, view=lambda pose: seen(), gate=GATE)
    room(with_map(h), 4.2, 5.0, -0.4, 0.4)
    h.writer.garage = GarageEstimate(Pose2D(2.5, 0.0, 0.0), 0.05, 0.1, "wall")
    assert h.run(max_ticks=3000) == Status.FAILURE
    assert h.behaviour.feedback_message == "no way round the garage"


@pytest.mark.parametrize("off_axis", [0.0, 22.5])
def test_from_the_circle_both_pillars_fit_in_one_view(config, off_axis):
    """A leg ends `circle_radius` from the garage centre, facing it, at most half a step
    (22.5 deg) off the entrance's axis: the camera must hold both pillars there, placed,
    or no look of the round shows the gate."""
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    from franklin_bt.skills.perception import Perception
    from franklin_bt.testing import FIRST_FRAMES, world_from

    r = config.behaviours.circle_radius
    world = world_from(f"version: 1\nrobot: {{pose: [0, 0, 0]}}\n"
                       f"garage: {{pose: [{r}, 0, {180 + off_axis}]}}\n")
    sim = SimulatedTurtlebot(world, config, seed=1)
    sim.advance(FIRST_FRAMES)
    pillars = Perception(config).detect(sim.get_rgb_image(), sim.get_point_cloud()).pillars
    assert len(pillars) == 2 and all(p.placed for p in pillars), \
        [(p.blob.box, p.placed) for p in pillars]
