"""The depth obstacle layer: room walls and furniture marked where the world file puts
them, the floor not; free space cleared by the rays that cross it, what is out of view
remembered; drift rules; and the map's use of it (inflation, the garage left to its model,
backing up, a path newly blocked)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.mapping import WorldMap
from franklin_bt.skills.obstacle_layer import ObstacleLayer
from franklin_bt.testing import FIRST_FRAMES

ORIGIN = Pose2D(0.0, 0.0, 0.0)


def room_ahead(make_sim, wall_x: float = 1.6, clutter: str = "", seed: int = 4):
    """The robot at the origin facing +x, the room's wall `wall_x` ahead, the garage
    behind it (out of view); depth noise as the simulator's defaults."""
    text = f"""
version: 1
robot: {{pose: [0, 0, 0]}}
garage: {{pose: [-1.0, 0.0, 0]}}
room: {{size: [{wall_x + 1.6}, 4.0], centre: [{(wall_x - 1.6) / 2}, 0.0]}}
{clutter}"""
    sim = make_sim(text, seed=seed)
    sim.advance(FIRST_FRAMES)
    return sim


@pytest.fixture
def layer(config):
    return ObstacleLayer(config, CameraModel.from_config(config))


def test_a_room_wall_is_marked_where_the_world_puts_it_and_the_floor_is_not(make_sim, layer):
    layer.add_view(room_ahead(make_sim).get_point_cloud(), ORIGIN, 0.0)
    cells = layer.occupied_points()
    assert len(cells) > 20
    assert np.all(np.abs(cells[:, 0] - 1.6) <= 0.035)  # its face, to the depth noise
    # The wall is marked across the view: the camera's 55 deg less a few degrees.
    half_width = 1.55 * math.tan(math.radians(25.0))
    across = np.arange(-half_width, half_width, layer.res)
    covered = [np.any(np.abs(cells[:, 1] - y) <= layer.res) for y in across]
    assert np.mean(covered) > 0.9


def test_clutter_of_no_colour_is_marked_on_its_footprint(make_sim, layer):
    clutter = "clutter:\n  - {kind: box, pose: [1.0, 0.0, 0], size: [0.3, 0.3, 0.25]}\n"
    layer.add_view(room_ahead(make_sim, 2.4, clutter).get_point_cloud(), ORIGIN, 0.0)
    cells = layer.occupied_points()
    box = (np.abs(cells[:, 0] - 1.0) <= 0.15 + layer.res) & \
        (np.abs(cells[:, 1]) <= 0.15 + layer.res)
    front = box & (np.abs(cells[:, 0] - 0.85) <= layer.res)
    assert np.count_nonzero(front) >= 8  # its front face, 30 cm wide, and its top behind
    others = cells[~box]
    assert np.all(others[:, 0] > 2.3)  # beside the box, only the far wall


def test_seen_through_floor_clears_a_cell_after_clear_views_and_not_before(make_sim, layer,
                                                                         config):
    cloud = room_ahead(make_sim).get_point_cloud()
    layer.add_hazard(1.0, 0.0, 0.0)
    for _ in range(config.obstacle_layer.clear_views - 1):
        layer.add_view(cloud, ORIGIN, 0.0)
        assert _marked(layer, 1.0, 0.0)
    layer.add_view(cloud, ORIGIN, 0.0)
    assert not _marked(layer, 1.0, 0.0)


def test_a_cell_hit_in_one_view_is_cleared_by_the_next_free_view(make_sim, layer, config):
    """False depth (a ghost cluster, flying pixels) is rarely there again in the next view:
    a cell hit once goes with one view through it; hit twice, it needs clear_views."""
    box = "clutter:\n  - {kind: box, pose: [1.0, 0.0, 0], size: [0.3, 0.3, 0.25]}\n"
    with_box = room_ahead(make_sim, 2.4, box).get_point_cloud()
    without = room_ahead(make_sim, 2.4).get_point_cloud()
    layer.add_view(with_box, ORIGIN, 0.0)
    assert _marked(layer, 0.86, 0.0)
    layer.add_view(without, ORIGIN, 0.0)
    assert not _marked(layer, 0.86, 0.0)
    layer.add_view(with_box, ORIGIN, 0.0)
    layer.add_view(with_box, ORIGIN, 0.0)
    for _ in range(config.obstacle_layer.clear_views - 1):
        layer.add_view(without, ORIGIN, 0.0)
        assert _marked(layer, 0.86, 0.0)
    layer.add_view(without, ORIGIN, 0.0)
    assert not _marked(layer, 0.86, 0.0)


def test_out_of_view_and_too_near_for_depth_is_remembered(make_sim, layer):
    cloud = room_ahead(make_sim).get_point_cloud()
    layer.add_hazard(0.0, 1.0, 0.0)  # beside the robot, out of the 55 deg view
    layer.add_hazard(0.30, 0.0, 0.0)  # ahead, below the view (the floor shows from 0.43 m)
    for _ in range(5):
        layer.add_view(cloud, ORIGIN, 0.0)
    assert _marked(layer, 0.0, 1.0) and _marked(layer, 0.30, 0.0)


def test_a_cell_not_hit_again_is_forgotten_after_forget_distance(layer, config):
    layer.add_hazard(0.0, 1.0, 0.0)
    empty = np.full((48, 64, 3), np.nan, dtype=np.float32)  # a view that shows nothing
    forget = config.obstacle_layer.forget_distance
    layer.add_view(empty, ORIGIN, forget - 0.1)
    assert _marked(layer, 0.0, 1.0)
    layer.add_view(empty, ORIGIN, forget + 0.1)
    assert not _marked(layer, 0.0, 1.0)


def test_the_robots_own_disc_is_cleared(layer):
    layer.add_hazard(0.05, 0.05, 0.0)  # under the robot: drift put it there
    layer.add_hazard(2.0, 2.0, 0.0)
    empty = np.full((48, 64, 3), np.nan, dtype=np.float32)
    layer.add_view(empty, ORIGIN, 0.0)
    assert not _marked(layer, 0.05, 0.05) and _marked(layer, 2.0, 2.0)


def test_the_grid_keeps_the_robot_its_radius_and_margin_off_a_wall(config, make_sim):
    world_map = WorldMap(config, camera=CameraModel.from_config(config))
    world_map.layer.add_view(room_ahead(make_sim).get_point_cloud(), ORIGIN, 0.0)
    grid = world_map.grid(ORIGIN, None, extra_points=((2.0, 0.0),))
    keep = config.robot.radius + config.mapping.obstacle_margin
    assert grid.is_free(1.6 - keep - 0.02, 0.0)
    assert not grid.is_free(1.6 - keep + 0.02, 0.0)


def test_cells_on_the_believed_garage_are_left_to_its_model(config):
    world_map = WorldMap(config)
    garage = Pose2D(2.0, 0.0, 0.0)
    back = world_map.garage_shape.footprint(garage)
    on_wall = (back.cx - back.half_x, 0.0)  # the garage's back wall, as depth sees it
    near = (back.cx, back.cy + back.half_y + config.obstacle_layer.garage_exclusion + 0.05)
    for x, y in (on_wall, near):
        world_map.add_hazard(x, y)
    kept = world_map.layer_points(garage)
    assert len(kept) == 1 and math.dist(kept[0], near) < world_map.layer.res
    assert len(world_map.layer_points(None)) == 2


def test_backing_up_is_refused_toward_a_wall_behind_but_not_away_from_one_ahead(config):
    world_map = WorldMap(config)
    world_map.add_hazard(-0.35, 0.0)  # behind the robot
    assert not world_map.clear_behind(ORIGIN, 0.2)
    ahead = WorldMap(config)
    ahead.add_hazard(0.2, 0.0)  # what it just bumped into
    assert ahead.clear_behind(ORIGIN, 0.2)


def test_a_wall_seen_beside_the_path_blocks_it(config):
    world_map = WorldMap(config)
    path = np.column_stack((np.linspace(0.0, 2.0, 201), np.zeros(201)))
    assert not world_map.path_blocked(path, None)
    world_map.add_hazard(1.0, 0.5)  # farther than the planner keeps
    assert not world_map.path_blocked(path, None)
    world_map.add_hazard(1.0, 0.15)
    assert world_map.path_blocked(path, None)


def _marked(layer: ObstacleLayer, x: float, y: float) -> bool:
    cells = layer.occupied_points()
    return bool(len(cells)) and bool(np.min(np.hypot(cells[:, 0] - x, cells[:, 1] - y))
                                     <= layer.res)
