"""The emergency stop from the raw cloud: the corridor check, and the decorator stopping a
robot that drives straight at a cylinder, whatever the map says."""

from __future__ import annotations

import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.danger_zone import DangerZone
from franklin_bt.testing import FIRST_FRAMES, NOISELESS
from tests.scene_blind_drive import BlindDrive


def scene(make_sim, obstacle_at=None, garage="[3.0, 2.5, 180]"):
    text = f"version: 1\nrobot: {{pose: [0, 0, 0]}}\ngarage: {{pose: {garage}}}\n"
    if obstacle_at:
        text += f"obstacles:\n  - {{position: {list(obstacle_at)}, colour: blue}}\n"
    sim = make_sim(text + NOISELESS)
    sim.advance(FIRST_FRAMES)
    return sim


@pytest.fixture
def zone(config):
    return DangerZone(config, CameraModel.from_config(config))


def test_something_inside_the_stopping_distance_is_danger(make_sim, zone):
    sim = scene(make_sim, (0.45, 0.0))
    danger = zone.check(sim.get_point_cloud(), 0.5)
    assert danger is not None
    surface_gap = 0.45 - 0.0265 - 0.177
    assert danger.gap == pytest.approx(surface_gap, abs=0.02)
    assert zone.check(sim.get_point_cloud(), 0.05) is None  # crawling, it stops in time
    assert zone.check(sim.get_point_cloud(), 0.0) is None


def test_floor_and_things_beside_the_corridor_are_not_danger(make_sim, zone):
    assert zone.check(scene(make_sim).get_point_cloud(), 0.7) is None
    assert zone.check(scene(make_sim, (0.5, 0.3)).get_point_cloud(), 0.7) is None


def test_the_known_garage_is_not_danger(make_sim, zone, config):
    sim = scene(make_sim, garage="[0.6, 0.0, 0]")  # its back wall 0.35 m ahead
    cloud = sim.get_point_cloud()
    assert zone.check(cloud, 0.5) is not None
    believed = Pose2D(0.6, 0.0, 0.0)  # the robot is at the origin: robot frame = world
    assert zone.check(cloud, 0.5, (believed, default_shape())) is None


def drive_at(make_sim, config, faults="", garage="[3.0, 2.5, 180]",
             obstacles="obstacles:\n  - {position: [1.2, 0.0], colour: red}\n"):
    sim = make_sim(f"version: 1\nrobot: {{pose: [0, 0, 0]}}\ngarage: {{pose: {garage}}}\n"
                   + obstacles + NOISELESS + faults)
    drive = BlindDrive(sim, config, keys=("cmd_vel", "map", "garage"))
    trail = []
    for _ in range(80):
        drive.step()
        trail.append((sim.time, sim.pose.x))
    return sim, drive.guard, drive.board, trail


def test_the_robot_stops_short_of_a_cylinder_and_maps_it(make_sim, config):
    sim, guard, board, _ = drive_at(make_sim, config)
    assert sim.contacts == []
    assert guard.stops > 0
    gap = 1.2 - 0.0265 - config.robot.radius - sim.pose.x
    assert 0.0 < gap < 0.2
    assert board.map.layer.hazards > 0  # the spot it stopped for, in the depth layer
    cells = board.map.layer.occupied_points()
    assert np.min(np.hypot(cells[:, 0] - 1.17, cells[:, 1])) < 0.06


def test_without_fresh_frames_the_robot_holds_still(make_sim, config):
    _, guard, _, trail = drive_at(make_sim, config, "faults:\n  - {kind: camera_drop, "
                                    "at: 1.0, duration: 2.0}\n")
    x_at = dict((round(t, 1), x) for t, x in trail)
    assert x_at[2.9] - x_at[1.6] < 0.01  # blind from 1.5 s (0.5 s without a frame) to 3 s
    assert x_at[3.6] > x_at[2.9] + 0.05  # and on again once frames come back
    assert guard.blind_ticks > 10


def test_a_garage_known_from_its_walls_alone_still_stops_the_robot(make_sim, config):
    """Driving at the garage's back: no pillar in view, so the estimate comes from the wall
    and may be off by more than the clearance; its walls must count as danger."""
    sim, guard, board, _ = drive_at(make_sim, config, garage="[1.2, 0.0, 0]", obstacles="")
    assert board.garage is not None and not board.garage.gate_known
    assert sim.contacts == [] and guard.stops > 0
    back_wall = 1.2 - default_shape().outer_depth / 2
    assert 0.0 < back_wall - config.robot.radius - sim.pose.x < 0.2


def test_the_corridor_follows_the_commanded_arc(make_sim, zone):
    """A cylinder beside the robot, to its front left: driving straight passes it, driving
    while turning left sweeps into it."""
    sim = scene(make_sim, (0.5, 0.235))  # just outside the straight corridor, in view
    cloud = sim.get_point_cloud()
    assert zone.check(cloud, 0.7) is None
    danger = zone.check(cloud, 0.7, curvature=1.5)  # a 0.67 m turn to the left
    assert danger is not None and danger.y > 0.19
    assert zone.check(cloud, 0.7, curvature=-1.5) is None  # turning away from it


def test_a_ghost_in_one_cloud_does_not_stop_the_robot_a_real_object_does(make_sim, config):
    """Big ghost clusters a bumper-length ahead in a fifth of the clouds, on an empty floor:
    each is in the corridor for one cloud, and the robot drives on; asking for one cloud
    only, the same run stops for them."""
    ghosts = ("sensors: {depth_camera: {ghost_rate: 0.2, ghost_depth: [0.22, 0.28], "
              "ghost_radius: [40, 40]}}\n")
    runs = {}
    for confirm in (config.safety.confirm_clouds, 1):
        sim = make_sim("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [6.0, 3.0, 180]}\n"
                       + ghosts, seed=3)
        drive = BlindDrive(sim, config.with_values({"safety.confirm_clouds": confirm}))
        for _ in range(40):
            drive.step()
        runs[confirm] = drive.guard
    confirmed, single = runs[config.safety.confirm_clouds], runs[1]
    assert single.stops >= 3  # the ghosts were in the corridor
    # Only two ghosts in a row stop it now, and rarely: a fifth of the clouds have one.
    assert confirmed.unconfirmed >= 3 and 3 * confirmed.stops <= single.stops
