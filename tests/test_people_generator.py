"""Generated walkers (`--people`), and the scoring of what they leave in a map."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.generator import WorldGenerator
from franklin_bt.robot.sim.people import Stance, path_fault, point_segment_distance
from franklin_bt.robot.sim.scoring import DepthTruth
from franklin_bt.robot.sim.solvability import is_solvable
from franklin_bt.robot.sim.world import load_world, parse_world_text, write_world


@pytest.fixture(scope="module")
def drawn(config):
    """Six variant-3 worlds, each with and without its walkers."""
    with_people = WorldGenerator(3, 41, config, people=(1, 2))
    without = WorldGenerator(3, 41, config)
    return [(without.generate(i), with_people.generate(i)) for i in range(6)]


def test_walkers_come_into_the_same_arena_the_seed_gives_without_them(drawn):
    for plain, walked in drawn:
        assert 1 <= len(walked.people) <= 2 and not plain.people
        assert (walked.robot_pose, walked.garage_pose, walked.obstacles, walked.room,
                walked.seed) == (plain.robot_pose, plain.garage_pose, plain.obstacles,
                                 plain.room, plain.seed)


def test_generated_walkers_cross_the_robots_way_or_stop_beside_the_entrance(drawn, config):
    p = config.people_generator
    kinds = set()
    for _, world in drawn:
        garage = world.garage.footprint(world.garage_pose)
        start = world.robot_pose
        entrance = world.garage.entrance_centre(world.garage_pose)
        for walker in world.people:
            assert path_fault(walker, garage, start, config.robot.radius) is None
            assert p.speed[0] <= walker.speed <= p.speed[1]
            (ax, ay), (bx, by) = walker.path
            if _segments_cross((start.x, start.y), entrance, (ax, ay), (bx, by)):
                kinds.add("crosses")
            else:  # a watcher: stands for good beside the entrance, off its axis
                assert not walker.repeat
                assert p.watch_distance[0] - 1e-3 <= math.dist((bx, by), entrance) <= \
                    p.watch_distance[1] + 1e-3
                lx, ly = world.garage_pose.inverse_transform(bx, by)
                off_axis = abs(math.degrees(math.atan2(ly, lx - world.garage.outer_depth / 2)))
                assert p.watch_side[0] - 1 <= off_axis <= p.watch_side[1] + 1
                kinds.add("watches")
        assert is_solvable(world, config)
    assert kinds == {"crosses", "watches"}


def _segments_cross(a, b, c, d) -> bool:
    def side(p, q, r) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    return side(a, b, c) * side(a, b, d) < 0 and side(c, d, a) * side(c, d, b) < 0


def test_generated_walkers_are_written_and_read_back(drawn, config, tmp_path):
    _, world = drawn[0]
    write_world(world, tmp_path / "w.yaml")
    again = load_world(tmp_path / "w.yaml", config)
    assert again.people == world.people


def test_a_walker_who_stays_standing_can_make_an_arena_unsolvable(config):
    """Standing for good in the garage's mouth closes it; walking on through it does not."""
    head = ("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2.0, 0.0, 180]}\n"
            "room: {size: [6, 4], centre: [1, 0]}\n")
    mouth = "people:\n  - {path: [[1.55, -1.5], [1.55, 0.0]], repeat: %s}\n"
    assert not is_solvable(parse_world_text(head + mouth % "false", config=config), config)
    assert is_solvable(parse_world_text(head + mouth % "true", config=config), config)


def test_a_map_cell_where_only_a_walker_stood_is_their_trail(config):
    world = parse_world_text(
        "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [4.0, 3.0, 180]}\n"
        "obstacles: [{position: [1.5, -0.5], colour: red}]\n"
        "people:\n  - {path: [[1.5, -1.0], [1.5, 1.0]]}\n", config=config)
    here = Pose2D(0.0, 0.0, 0.0)
    truth = DepthTruth(world, config, lambda t: here, [(0.0, here)], (here, here))
    cells = np.array([[1.55, 0.3],   # on the walker's way, nothing static near: a trail
                      [1.52, -0.48],  # on it too, but by the red cylinder: not only theirs
                      [2.5, 0.3]])   # nowhere near their way: a phantom of another kind
    assert truth.trail(cells, np.array([1, 1, 1])) == 1
    assert point_segment_distance((1.55, 0.3), (1.5, -1.0), (1.5, 1.0)) == pytest.approx(0.05)
    # Where the walker stands at the end, a cell is them, not their trail:
    standing = Stance(1.5, 1.0, math.pi / 2, 0.0, False).solids(world.people[0], 0.65)
    judged = DepthTruth(world, config, lambda t: here, [(0.0, here)], (here, here),
                        walkers_at=lambda t: standing)
    at_the_end = np.array([[1.5, 0.93]])
    assert truth.trail(at_the_end, np.array([1])) == 1
    assert judged.trail(at_the_end, np.array([1])) == 0


def test_a_halt_for_a_walker_in_the_way_is_not_a_false_halt(config):
    world = parse_world_text(
        "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [4.0, 3.0, 180]}\n"
        "people:\n  - {path: [[0.8, -1.0], [0.8, 1.0]]}\n", config=config)
    here = Pose2D(0.0, 0.0, 0.0)
    walker = world.people[0]
    in_the_way = Stance(0.8, 0.0, math.pi / 2, 0.0, False).solids(walker, 0.65)
    hazard = [(0.72, 0.0, 1)]  # a report 8 cm in front of the walker's legs
    blind = DepthTruth(world, config, lambda t: here, [(1.0, here)], (here, here))
    seeing = DepthTruth(world, config, lambda t: here, [(1.0, here)], (here, here),
                        walkers_at=lambda t: in_the_way)
    assert blind.halts(hazard) == (1, 1)
    assert seeing.halts(hazard) == (1, 0)


def test_a_tight_room_gets_its_walkers_with_paths_cut_short_at_its_walls(config):
    """A 2.1 x 2.5 m room, where a crossing of 1-2.5 m each side of the robot's way
    reaches past the walls: the paths are cut at them, and every walker keeps inside."""
    world = WorldGenerator(3, 3, config, clutter=(3, 8), tight_room=True,
                           people=(2, 2)).generate(27)
    r, gap = world.room, config.people_generator.wall_gap
    assert len(world.people) == 2
    for walker in world.people:
        for x, y in walker.path:
            assert abs(x - r.centre_x) <= r.size_x / 2 - gap + 1e-3
            assert abs(y - r.centre_y) <= r.size_y / 2 - gap + 1e-3
        assert math.dist(*walker.path) >= config.people_generator.min_path - 1e-3


def test_a_path_cut_short_at_a_wall_is_written_and_read_back(config, tmp_path):
    """#56 of the people suite: a walker's path cut at the room's walls, whose numbers
    come from the room's (the generator keeps them plain floats, which YAML writes)."""
    world = WorldGenerator(3, 3, config, people=(1, 2)).generate(56)
    write_world(world, tmp_path / "cut.yaml")
    assert load_world(tmp_path / "cut.yaml", config).people == world.people
