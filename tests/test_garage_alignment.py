"""Aligning the garage estimate to the inner walls in view (garage_alignment.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D, wrap_angle
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.skills.garage_alignment import align_to_walls, sees_inner_faces
from franklin_bt.skills.garage_estimation import GarageEstimate, GarageEstimator
from franklin_bt.skills.perception import Perception
from franklin_bt.testing import world_from

TRUE = Pose2D(1.6, 0.3, math.radians(160))
SHAPE = default_shape()


def inner_points(pose: Pose2D, faces=("back", "left", "right"), noise=0.003, seed=0):
    """Points on the inner faces, as 1 cm cells of a noisy cloud."""
    back = -SHAPE.outer_depth / 2 + SHAPE.wall_thickness
    side = SHAPE.interior_width / 2
    front = SHAPE.outer_depth / 2 - SHAPE.pillar_depth
    local = []
    if "back" in faces:
        local += [(back, y) for y in np.arange(-side, side, 0.01)]
    for name, sign in (("left", 1), ("right", -1)):
        if name in faces:
            local += [(x, sign * side) for x in np.arange(back, front, 0.01)]
    local = np.array(local) + np.random.default_rng(seed).normal(0, noise, (len(local), 2))
    return np.round(pose.transform_points(local) / 0.01) * 0.01


BELIEVABLE = (0.02, math.radians(4))  # the prior's spread: 2 cm, 4 deg


def align(start: Pose2D, points, config, sigma=BELIEVABLE):
    g = config.garage_model
    return align_to_walls(start, sigma[0], sigma[1], points, SHAPE, g.align_gate,
                          g.align_face_sigma, int(g.align_min_points), int(g.align_iterations))


def error(a: Pose2D, b: Pose2D) -> tuple[float, float]:
    return math.hypot(a.x - b.x, a.y - b.y), abs(math.degrees(wrap_angle(a.yaw - b.yaw)))


def test_three_faces_pull_a_pushed_estimate_back(config):
    """A 4 cm push and 5 deg of turn the odometry missed: the walls show where it is."""
    start = TRUE.compose(Pose2D(0.03, -0.04, math.radians(5)))
    sigma = (0.001, math.radians(0.1))  # the prior barely gives way...
    held = align(start, inner_points(TRUE), config, sigma)
    assert error(held.pose, start)[0] < 0.005
    aligned = align(start, inner_points(TRUE), config)  # ...a believable one does
    distance, turn = error(aligned.pose, TRUE)
    assert distance < 0.01 and turn < 1.0
    assert aligned.faces == 3 and aligned.sigma_xy < 0.02


def test_the_back_wall_alone_leaves_the_lateral_position_to_the_prior(config):
    start = TRUE.compose(Pose2D(0.04, 0.03, 0.0))  # 4 cm deep, 3 cm to the side
    aligned = align(start, inner_points(TRUE, ("back",)), config)
    depth, lateral = aligned.pose.relative_to(TRUE).x, aligned.pose.relative_to(TRUE).y
    assert abs(depth) < 0.01  # the back wall fixes depth...
    assert lateral == pytest.approx(0.03, abs=0.005)  # ...but cannot see sideways
    assert aligned.faces == 1


def test_points_far_from_every_face_are_not_used(config):
    clutter = np.random.default_rng(3).uniform(-1, 1, (200, 2)) + np.array([TRUE.x + 2, TRUE.y])
    assert align(TRUE, clutter, config) is None
    mixed = np.vstack((inner_points(TRUE), clutter))
    assert error(align(TRUE, mixed, config).pose, TRUE)[0] < 0.005


def test_only_in_front_of_the_entrance(config):
    ahead = Pose2D(*TRUE.transform(0.9, 0.0), 0.0)
    beside = Pose2D(*TRUE.transform(0.0, 0.7), 0.0)
    behind = Pose2D(*TRUE.transform(-0.9, 0.0), 0.0)
    assert sees_inner_faces(TRUE, ahead, SHAPE, 1.2)
    assert not sees_inner_faces(TRUE, beside, SHAPE, 1.2)
    assert not sees_inner_faces(TRUE, behind, SHAPE, 1.2)
    assert not sees_inner_faces(TRUE, Pose2D(*TRUE.transform(2.0, 0.0), 0.0), SHAPE, 1.2)


def test_rendered_views_correct_an_estimate_the_odometry_moved(config):
    """The simulated camera, in front of the entrance, and an estimate 5 cm and 4 deg off
    (as after a wheel slip): a few views bring it to the world file's garage."""
    world = world_from("version: 1\nrobot: {pose: [0.9, 0.0, 180]}\n"
                       "garage: {pose: [0.0, 0.0, 0]}\n")
    sim = SimulatedTurtlebot(world, config)
    perception = Perception(config)
    est = GarageEstimator(config)
    est.estimate = GarageEstimate(Pose2D(-0.05, 0.03, math.radians(4)), 0.01,
                                  math.radians(2), "pillars", gate_views=1)
    for _ in range(5):
        sim.clock.sleep(0.1)
        d = perception.detect(sim.get_rgb_image(), sim.get_point_cloud())
        _, points = d.placed_in(sim.pose)
        est._align(points, sim.pose)
    distance, turn = error(est.estimate.pose, world.garage_pose)
    assert distance < 0.012 and turn < 1.5
    assert est.estimate.source == "aligned" and est.estimate.gate_known
