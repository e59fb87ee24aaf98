"""Generated worlds follow their variant's rules and are solvable; the check itself works."""

from __future__ import annotations

import math

import numpy as np
import pytest
from franklin_bt.robot.camera_model import CameraModel
from franklin_bt.robot.generator import WorldGenerator, is_solvable
from franklin_bt.robot.world import load_world, write_world

from tests.conftest import world_from

COUNT = 12


@pytest.fixture(scope="module", params=[1, 2, 3])
def worlds(request, config):
    generator = WorldGenerator(request.param, seed=11, config=config)
    return request.param, [generator.generate(i) for i in range(COUNT)]


def test_every_generated_world_is_solvable_and_valid(worlds, config, tmp_path):
    _, items = worlds
    for world in items:
        assert is_solvable(world, config)
        write_world(world, tmp_path / "w.yaml")
        assert load_world(tmp_path / "w.yaml", config).obstacles == world.obstacles


def test_variant_rules_hold(worlds, config):
    variant, items = worlds
    camera = CameraModel.from_config(config)
    for w in items:
        robot, garage = w.robot_pose, w.garage_pose
        ex, ey = w.garage.entrance_centre(garage)
        if variant == 1:
            assert 0.8 <= math.hypot(ex - robot.x, ey - robot.y) <= 2.5
            to_robot = math.atan2(robot.y - ey, robot.x - ex)
            facing = abs((garage.yaw - to_robot + math.pi) % (2 * math.pi) - math.pi)
            assert facing <= math.radians(45) + 1e-9
            for px, py in w.garage.pillar_centres(garage):
                local = np.array([[*robot.inverse_transform(px, py), 0.1]])
                u, v = camera.project(camera.robot_to_optical(local))[0]
                assert 0 <= u < camera.width and 0 <= v < camera.height
        else:
            assert 0.8 <= math.hypot(garage.x - robot.x, garage.y - robot.y) <= 3.0
        if variant == 3:
            assert 2 <= len(w.obstacles) <= 6
            footprint = w.garage.footprint(garage)
            for i, a in enumerate(w.obstacles):
                assert footprint.distance(a.x, a.y) - a.radius >= 0.5 - 1e-9
                for b in w.obstacles[:i]:
                    assert math.hypot(a.x - b.x, a.y - b.y) >= 0.5 - 1e-9
        else:
            assert w.obstacles == ()


def test_variant_two_puts_the_garage_all_around(config):
    generator = WorldGenerator(2, seed=5, config=config)
    bearings = []
    for i in range(40):
        w = generator.generate(i)
        b = math.atan2(w.garage_pose.y - w.robot_pose.y, w.garage_pose.x - w.robot_pose.x)
        bearings.append(abs((b - w.robot_pose.yaw + math.pi) % (2 * math.pi) - math.pi))
    assert max(bearings) > math.radians(150)  # often behind the robot


def test_some_variant_three_obstacles_stand_on_the_way(config):
    generator = WorldGenerator(3, seed=5, config=config)
    for i in range(10):
        w = generator.generate(i)
        # The way in: from the robot to a point 0.45 m in front of the entrance.
        ex, ey = w.garage_pose.transform(w.garage.outer_depth / 2 + 0.45, 0.0)
        rx, ry = w.robot_pose.x, w.robot_pose.y
        length = math.hypot(ex - rx, ey - ry)
        near = [abs((ex - rx) * (ry - o.y) - (rx - o.x) * (ey - ry)) / length < 0.4
                for o in w.obstacles]
        assert any(near)


def test_same_seed_same_worlds(config):
    a = WorldGenerator(3, 4, config).generate(2)
    b = WorldGenerator(3, 4, config).generate(2)
    c = WorldGenerator(3, 5, config).generate(2)
    assert a == b and a != c


def test_solvability_check_sees_a_walled_in_robot(config):
    ring = "\n".join(f"  - {{position: [{0.33 * math.cos(k * math.pi / 8):.4f}, "
                     f"{0.33 * math.sin(k * math.pi / 8):.4f}], colour: red}}"
                     for k in range(16))
    w = world_from(f"version: 1\nrobot: {{pose: [0, 0, 0]}}\ngarage: {{pose: [2, 0, 180]}}\n"
                   f"obstacles:\n{ring}\n")
    assert not is_solvable(w, config)
    open_world = world_from("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2, 0, 180]}\n")
    assert is_solvable(open_world, config)
    backwards = world_from("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2, 0, 0]}\n"
                           "room: {size: [3.6, 2], centre: [0.7, 0]}\n")
    assert not is_solvable(backwards, config)  # the entrance faces a room wall
