"""The garage model: from pillars, from wall lines, fused over views."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.skills.garage_estimation import GarageEstimator, fit_line_ransac
from franklin_bt.skills.perception import Perception
from franklin_bt.testing import world_from

TRUE = Pose2D(1.6, 0.3, math.radians(160))


def wall_points(pose: Pose2D, parts=("back_wall", "side_wall_left"), step=0.01):
    """Outer-face points of some walls, as the cloud shows them."""
    pts = []
    for name, rect in default_shape().parts(pose).items():
        if name not in parts:
            continue
        frame = Pose2D(rect.cx, rect.cy, rect.yaw)
        along_x = rect.half_x > rect.half_y
        faces = [(0, s * rect.half_y) if along_x else (s * rect.half_x, 0) for s in (-1, 1)]
        # The outer face is the one farther from the garage's centre.
        ox, oy = max(faces, key=lambda f: math.dist(frame.transform(*f), (pose.x, pose.y)))
        for c in np.linspace(-1, 1, int(2 * max(rect.half_x, rect.half_y) / step)):
            lx, ly = (c * rect.half_x, oy) if along_x else (ox, c * rect.half_y)
            pts.append(frame.transform(lx, ly))
    return np.array(pts)


def test_pillars_give_the_pose(config):
    est = GarageEstimator(config)
    a, b = default_shape().pillar_centres(TRUE)
    e = est.from_pillars(a, b, Pose2D(0, 0, 0), np.empty((0, 2)))
    assert (e.pose.x, e.pose.y) == pytest.approx((TRUE.x, TRUE.y), abs=1e-9)
    assert e.pose.yaw == pytest.approx(TRUE.yaw)
    assert est.from_pillars(a, (a[0] + 0.3, a[1]), Pose2D(0, 0, 0), np.empty((0, 2))) is None


def test_yellow_points_decide_the_side_of_the_gate(config):
    est = GarageEstimator(config)
    a, b = default_shape().pillar_centres(TRUE)
    behind_robot = Pose2D(3.0, 0.3, math.pi)  # robot on the garage's far side
    e = est.from_pillars(a, b, behind_robot, wall_points(TRUE, ("back_wall",)))
    assert e.pose.yaw == pytest.approx(TRUE.yaw)


def test_ransac_fits_a_line_in_clutter(config):
    rng = np.random.default_rng(1)
    t = np.linspace(0, 1, 60)
    line = np.column_stack((t, 0.5 * t + 0.2)) + rng.normal(0, 0.005, (60, 2))
    clutter = rng.uniform(-1, 2, (30, 2))
    fit = fit_line_ransac(np.vstack((line, clutter)), 300, 0.05, 20, rng)
    slope = fit.direction[1] / fit.direction[0]
    assert slope == pytest.approx(0.5, abs=0.03)
    assert fit_line_ransac(clutter[:10], 300, 0.05, 20, rng) is None


def test_two_walls_give_a_corner_and_the_pose(config):
    est = GarageEstimator(config)
    pts = wall_points(TRUE)
    e = est.from_walls(pts, Pose2D(3.5, 0.0, math.pi))
    assert e.source == "walls"
    assert math.hypot(e.pose.x - TRUE.x, e.pose.y - TRUE.y) < 0.02
    assert abs((e.pose.yaw - TRUE.yaw + math.pi) % (2 * math.pi) - math.pi) < math.radians(8)


def test_fusion_over_views_tightens_the_estimate(config):
    est = GarageEstimator(config)
    rng = np.random.default_rng(2)
    a, b = default_shape().pillar_centres(TRUE)
    for _ in range(10):
        na = (a[0] + rng.normal(0, 0.01), a[1] + rng.normal(0, 0.01))
        nb = (b[0] + rng.normal(0, 0.01), b[1] + rng.normal(0, 0.01))
        est.add(est.from_pillars(na, nb, Pose2D(0, 0, 0), np.empty((0, 2))))
    e = est.estimate
    floor = config.garage_model.fusion_floor * config.garage_model.pillar_sigma[0]
    assert e.views == 10 and e.sigma_xy == pytest.approx(floor)
    assert math.hypot(e.pose.x - TRUE.x, e.pose.y - TRUE.y) < 0.01


def test_the_gate_replaces_a_walls_only_estimate_and_walls_never_move_it(config):
    est = GarageEstimator(config)
    wrong = Pose2D(TRUE.x + 0.1, TRUE.y, TRUE.yaw + math.pi / 2)  # walls misread by 90 deg
    for _ in range(50):
        est.add(est._from_one_wall(fit_line_ransac(wall_points(wrong, ("back_wall",)), 300,
                                                   0.05, 20, np.random.default_rng(0)),
                                   Pose2D(0, 0, 0)))
    assert not est.estimate.gate_known
    a, b = default_shape().pillar_centres(TRUE)
    est.add(est.from_pillars(a, b, Pose2D(0, 0, 0), np.empty((0, 2))))
    assert est.estimate.gate_known and est.estimate.pose.yaw == pytest.approx(TRUE.yaw)
    est.add(est.from_walls(wall_points(wrong), Pose2D(0, 0, 0)))
    assert est.estimate.pose.yaw == pytest.approx(TRUE.yaw)


def test_a_wrong_estimate_does_not_outlast_repeated_disagreement(config):
    est = GarageEstimator(config)
    a, b = default_shape().pillar_centres(TRUE)
    moved = Pose2D(TRUE.x + 0.5, TRUE.y, TRUE.yaw)
    c, d = default_shape().pillar_centres(moved)
    est.add(est.from_pillars(a, b, Pose2D(0, 0, 0), np.empty((0, 2))))
    for _ in range(4):
        est.add(est.from_pillars(a, b, Pose2D(0, 0, 0), np.empty((0, 2))))
    for _ in range(5):  # a rival with less support than the estimate: ignored
        est.add(est.from_pillars(c, d, Pose2D(0, 0, 0), np.empty((0, 2))))
    assert est.estimate.pose.x == pytest.approx(TRUE.x)
    est.add(est.from_pillars(c, d, Pose2D(0, 0, 0), np.empty((0, 2))))  # now it has more
    assert est.estimate.pose.x == pytest.approx(moved.x)


def gate_view(est, garage: Pose2D, shift=(0.0, 0.0)):
    a, b = default_shape().pillar_centres(garage)
    return est.from_pillars((a[0] + shift[0], a[1] + shift[1]), (b[0] + shift[0], b[1] + shift[1]),
                            Pose2D(0, 0, 0), np.empty((0, 2)))


def test_after_a_push_the_gate_restarts_from_the_views_that_keep_disagreeing(config):
    """Seen 40 times at rest, then the robot is turned 5 deg by a push the odometry does not
    see: in the odometry frame the gate, 2 m off, moves 17 cm. Fused at 20 % a view it would
    take 10 gate views to follow, and the robot seldom has both pillars in view; three in a
    row restart it."""
    est = GarageEstimator(config)
    for _ in range(40):
        est.add(gate_view(est, TRUE))
    turned = Pose2D(0, 0, math.radians(5)).compose(TRUE)
    for _ in range(config.garage_model.reset_views - 1):
        est.add(gate_view(est, turned))
    assert math.hypot(est.estimate.pose.x - turned.x, est.estimate.pose.y - turned.y) > 0.05
    est.add(gate_view(est, turned))
    e = est.estimate
    assert math.hypot(e.pose.x - turned.x, e.pose.y - turned.y) < 1e-6
    assert e.pose.yaw == pytest.approx(turned.yaw)


def test_gate_views_straying_to_every_side_do_not_restart_it(config):
    est = GarageEstimator(config)
    for _ in range(40):
        est.add(gate_view(est, TRUE))
    for k in range(12):
        est.add(gate_view(est, TRUE, (0.0, 0.08 if k % 2 else -0.08)))
    e = est.estimate
    assert math.hypot(e.pose.x - TRUE.x, e.pose.y - TRUE.y) < 0.02


def test_estimate_from_simulated_views(config):
    world = world_from("version: 1\nrobot: {pose: [0, 0, 10]}\ngarage: {pose: [1.6, 0.3, 160]}\n")
    sim = SimulatedTurtlebot(world, config)
    perception = Perception(config)
    est = GarageEstimator(config)
    for _ in range(5):
        sim.clock.sleep(0.1)
        d = perception.detect(sim.get_rgb_image(), sim.get_point_cloud())
        pillars, points = d.placed_in(sim.pose)
        est.add_view(pillars, points, sim.pose)
    e = est.estimate
    assert math.hypot(e.pose.x - TRUE.x, e.pose.y - TRUE.y) < 0.03
    assert abs(math.degrees(e.pose.yaw - TRUE.yaw)) < 4


def test_the_inner_walls_turn_the_estimate_no_farther_than_a_push_could(config):
    """Walls matched to the wrong faces (from a misplaced staging point, after a push)
    turned a gate estimate 20 deg in two views, and the robot drove into a pillar on the
    wrong axis. No slip or push turns the robot that far on its way in, so an alignment
    that turns the estimate more than `garage_model.align_max_turn` from where the gate
    last put it is refused, whatever the walls say; VerifyEntrance and the recovery then
    look at the gate again."""
    import math

    from franklin_bt.core.garage_model import default_shape
    from franklin_bt.core.geometry import Pose2D, wrap_angle
    from franklin_bt.skills.garage_estimation import GarageEstimate, GarageEstimator

    shape = default_shape()
    truth = Pose2D(1.2, 0.0, math.pi)
    inner = np.array([truth.transform(-0.2, y) for y in np.linspace(-0.2, 0.2, 41)] +
                     [truth.transform(x, s * 0.2425) for x in np.linspace(-0.18, 0.18, 37)
                      for s in (-1, 1)])
    robot = Pose2D(0.5, 0.0, 0.0)
    for turn_deg, accepted in ((4.0, True), (20.0, False)):
        estimator = GarageEstimator(config, shape)
        believed = Pose2D(truth.x, truth.y, truth.yaw + math.radians(turn_deg))
        estimator.estimate = GarageEstimate(believed, 0.02, math.radians(4.0), "fused",
                                            views=5, gate_views=5)
        estimator._align(inner, robot)
        moved = abs(wrap_angle(estimator.estimate.pose.yaw - believed.yaw)) > math.radians(1)
        assert moved == accepted, turn_deg
