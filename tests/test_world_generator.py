"""Generated worlds follow the task's rules and are solvable; the check itself is plain
geometry and knows nothing of the mission's strategy."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.robot.sim.generator import WorldGenerator
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import load_world, write_world
from franklin_bt.testing import world_from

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
                assert math.hypot(a.x - robot.x, a.y - robot.y) >= 0.45 - 1e-9
                for b in w.obstacles[:i]:  # no overlap: closer than 0.5 m is allowed
                    assert math.hypot(a.x - b.x, a.y - b.y) >= a.radius + b.radius - 1e-9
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


def _garage_frame(world, obstacle):
    """(distance out of the entrance plane, distance beside the axis) of an obstacle."""
    x, y = world.garage_pose.inverse_transform(obstacle.x, obstacle.y)
    return x - world.garage.outer_depth / 2, abs(y)


def test_variant_three_puts_obstacles_between_and_in_front_of_the_entrance(config):
    generator = WorldGenerator(3, seed=5, config=config)
    between = in_front = 0
    for i in range(40):
        w = generator.generate(i)
        rx, ry, gx, gy = w.robot_pose.x, w.robot_pose.y, w.garage_pose.x, w.garage_pose.y
        length = math.hypot(gx - rx, gy - ry)
        between += any(abs((gx - rx) * (ry - o.y) - (rx - o.x) * (gy - ry)) / length < 0.4
                       for o in w.obstacles)
        # The rule's limit, which the strategy's old staging point never allowed.
        in_front += any(0.5 <= out <= 0.7 and side < 0.3
                        for out, side in (_garage_frame(w, o) for o in w.obstacles))
    assert between >= 20
    assert in_front >= 2


def test_the_generator_counts_what_it_rejects(config):
    """Only unsolvable draws are thrown away, and the caller hears how many."""
    generator = WorldGenerator(3, seed=5, config=config)
    for i in range(5):
        world, rejected = generator.draw_solvable(i)
        assert rejected >= 0 and is_solvable(world, config)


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


def _world(obstacles: str = "", room: str = "") -> object:
    return world_from("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2.5, 0, 180]}\n"
                      + (f"obstacles:\n{obstacles}\n" if obstacles else "") + room)


def test_an_obstacle_on_the_axis_at_the_limit_is_solvable(config):
    """0.5 m in front of the entrance leaves 0.5 m for a 0.354 m robot: it comes in from
    the side, turns in place and drives in."""
    x = 2.25 - 0.5 - 0.0265
    assert is_solvable(_world(f"  - {{position: [{x}, 0.0], colour: red}}"), config)


def test_a_garage_walled_in_by_obstacles_is_not_solvable(config):
    """A ring of cylinders 1 m round the garage centre (0.5 m from its footprint, as the
    rule allows), 0.3 m apart: a 0.354 m robot cannot pass between them."""
    count = 21
    ring = "\n".join(f"  - {{position: [{2.5 + math.cos(2 * math.pi * k / count):.4f}, "
                     f"{math.sin(2 * math.pi * k / count):.4f}], colour: blue}}"
                     for k in range(count))
    assert not is_solvable(_world(ring), config)


def test_the_check_knows_no_strategy(config):
    """No staging distance or approach point enters it: changing them changes nothing."""
    x = 2.25 - 0.5 - 0.0265
    world = _world(f"  - {{position: [{x}, 0.0], colour: red}}")
    other = config.with_values({"goals.staging_distance": 0.3, "goals.nearest_staging": 0.5})
    assert is_solvable(world, config) == is_solvable(world, other)


def test_too_close_a_room_wall_in_front_of_the_entrance_is_not_solvable(config):
    def facing_wall(room_x: float):
        return world_from("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.9, 0, 0]}\n"
                          f"room: {{size: [{room_x + 0.65}, 3.0], "
                          f"centre: [{(room_x - 0.65) / 2}, 0]}}\n")
    assert not is_solvable(facing_wall(2.15 + 0.3), config)  # 0.3 m: the robot cannot stand
    assert is_solvable(facing_wall(2.15 + 0.45), config)  # 0.45 m: it can, and turn in


# -- generated clutter --------------------------------------------------------------------

@pytest.fixture(scope="module")
def cluttered(config):
    plain = WorldGenerator(3, seed=23, config=config)
    messy = WorldGenerator(3, seed=23, config=config, clutter=(3, 8))
    return [(plain.generate(i), messy.generate(i)) for i in range(COUNT)]


def test_clutter_goes_round_the_same_arena_and_keeps_it_solvable(cluttered, config, tmp_path):
    from franklin_bt.robot.sim.clutter import bodies

    for plain, messy in cluttered:
        assert (messy.robot_pose, messy.garage_pose, messy.obstacles, messy.room) == \
            (plain.robot_pose, plain.garage_pose, plain.obstacles, plain.room)
        assert 3 <= len(messy.clutter) <= 8
        assert is_solvable(messy, config)
        write_world(messy, tmp_path / "w.yaml")
        again = load_world(tmp_path / "w.yaml", config)
        assert again.clutter == messy.clutter and again.light == messy.light
        footprint = messy.garage.footprint(messy.garage_pose)
        for solid, _ in bodies(messy.clutter, config):
            assert not solid.overlaps(footprint)
            assert all(solid.distance(o.x, o.y) >= o.radius for o in messy.obstacles)


def test_tapes_lie_inside_and_the_rest_stands_outside_or_at_the_edge(cluttered, config):
    edge = config.clutter_generator.edge_band
    outside = inside = 0
    for _, world in cluttered:
        room = world.room
        for item in world.clutter:
            x, y = item.pose.x - room.centre_x, item.pose.y - room.centre_y
            to_wall = min(room.size_x / 2 - abs(x), room.size_y / 2 - abs(y))
            if item.kind == "tape":
                assert all(room.contains_disc(*s.rectangle().corners()[k], 0.0)
                           for s in item.solids() for k in range(4))
            elif to_wall < 0:
                outside += 1
            else:
                assert to_wall <= edge + 1e-6
                inside += 1
    assert outside > 0 and inside > 0


def test_clutter_comes_in_the_tasks_colours_on_purpose(cluttered):
    colours = {c for _, w in cluttered for item in w.clutter
               for c in (item.settings.get("colour"), item.settings.get("legs"),
                         item.settings.get("edge"))}
    assert {"red", "green", "blue"} <= colours
    assert {"yellow", "tape_yellow"} & colours


def test_the_same_seed_gives_the_same_clutter(config):
    first = WorldGenerator(3, 5, config, clutter=(4, 4)).generate(2)
    again = WorldGenerator(3, 5, config, clutter=(4, 4)).generate(2)
    assert first == again and len(first.clutter) == 4


# -- tight rooms ----------------------------------------------------------------------------

def _outermost(world, config) -> tuple[float, float, float, float]:
    """The outermost objects' edges: robot disc, garage corners, cylinders."""
    corners = world.garage.footprint(world.garage_pose).corners()
    r, robot = config.robot.radius, world.robot_pose
    xs = [robot.x - r, robot.x + r, *corners[:, 0]]
    ys = [robot.y - r, robot.y + r, *corners[:, 1]]
    for o in world.obstacles:
        xs += [o.x - o.radius, o.x + o.radius]
        ys += [o.y - o.radius, o.y + o.radius]
    return min(xs), max(xs), min(ys), max(ys)


def test_a_tight_room_closes_in_on_the_same_arena_and_leaves_a_way_in(config, tmp_path):
    wide = WorldGenerator(3, seed=31, config=config)
    tight = WorldGenerator(3, seed=31, config=config, tight_room=True)
    low, high = config.generator.tight_room_margin
    gaps = []
    for i in range(COUNT):
        plain, close = wide.generate(i), tight.generate(i)
        assert (close.robot_pose, close.garage_pose, close.obstacles) == \
            (plain.robot_pose, plain.garage_pose, plain.obstacles)
        x0, x1, y0, y1 = _outermost(close, config)
        room = close.room
        walls = (x0 - (room.centre_x - room.size_x / 2), room.centre_x + room.size_x / 2 - x1,
                 y0 - (room.centre_y - room.size_y / 2), room.centre_y + room.size_y / 2 - y1)
        assert all(low - 1e-5 <= gap <= high + 1e-5 for gap in walls), walls
        gaps += walls
        assert is_solvable(close, config, clearance=config.generator.tight_room_clearance)
        write_world(close, tmp_path / "w.yaml")
        assert load_world(tmp_path / "w.yaml", config).room == close.room
    assert max(gaps) - min(gaps) > (high - low) / 2  # drawn wall by wall, not one margin


def test_the_clearance_closes_a_way_the_bare_disc_squeezes_through(config):
    """A room wall 0.4 m in front of the entrance: the disc stands there and turns in, but
    cannot get there 5 cm clear of both the wall and the garage's corners."""
    world = world_from("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.9, 0, 0]}\n"
                       "room: {size: [3.2, 3.0], centre: [0.95, 0]}\n")
    assert is_solvable(world, config)
    assert not is_solvable(world, config, clearance=0.05)
