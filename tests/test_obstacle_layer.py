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


# Rule 5 (obstacle_layer.forget_movers): what moved in, and what was only glimpsed, is
# forgotten by time; the rest as above.

PERSON = "clutter:\n  - {kind: person, pose: [1.0, 0.0, 0]}\n"
AWAY = Pose2D(0.0, 0.0, math.pi)  # the robot turned round: the person is out of view


def _movers_layer(config, on: bool = True) -> ObstacleLayer:
    config = config.with_values({"obstacle_layer.forget_movers": on})
    return ObstacleLayer(config, CameraModel.from_config(config))


def _person_cells(layer: ObstacleLayer) -> np.ndarray:
    """Which occupied cells are on the person's legs, 1 m ahead."""
    cells = layer.occupied_points()
    return np.hypot(cells[:, 0] - 1.0, cells[:, 1]) <= 0.25 if len(cells) else \
        np.zeros(0, dtype=bool)


def _walk_in(make_sim, layer, config) -> tuple[float, np.ndarray]:
    """Floor seen empty, then a person standing on it once it has been floor for longer
    than motion_window; when they were last hit, and the empty view."""
    empty = room_ahead(make_sim, 2.4).get_point_cloud()
    walked_in = room_ahead(make_sim, 2.4, PERSON).get_point_cloud()
    t = 0.0
    for _ in range(3):
        layer.add_view(empty, ORIGIN, 0.0, t)
        t += 0.1
    t += config.obstacle_layer.motion_window
    layer.add_view(walked_in, ORIGIN, 0.0, t)
    return t, empty


def test_a_person_who_walked_in_is_a_mover_forgotten_out_of_view_after_mover_memory(
        make_sim, config):
    layer = _movers_layer(config)
    last_hit, empty = _walk_in(make_sim, layer, config)
    legs = _person_cells(layer)
    assert np.count_nonzero(legs) >= 4
    assert np.all(layer.occupied_moving()[legs])
    assert layer.moving_near(1.0, 0.0, 0.25) and not layer.moving_near(-1.0, 0.0, 0.25)
    memory = config.obstacle_layer.mover_memory
    layer.add_view(empty, AWAY, 0.0, last_hit + memory - 0.05)
    assert np.count_nonzero(_person_cells(layer)) == np.count_nonzero(legs)
    layer.add_view(empty, AWAY, 0.0, last_hit + memory + 0.05)
    assert not np.any(_person_cells(layer))


def test_a_person_first_seen_standing_is_kept_out_of_view(make_sim, config):
    """No floor was seen where they stand, so nothing says they moved in: kept as a wall
    is, by rules 1-4."""
    walked_in = room_ahead(make_sim, 2.4, PERSON).get_point_cloud()
    empty = room_ahead(make_sim, 2.4).get_point_cloud()
    layer = _movers_layer(config)
    layer.add_view(walked_in, ORIGIN, 0.0, 0.0)
    legs = np.count_nonzero(_person_cells(layer))
    assert legs >= 4 and not np.any(layer.occupied_moving())
    layer.add_view(empty, AWAY, 0.0, config.obstacle_layer.mover_memory + 1.0)
    assert np.count_nonzero(_person_cells(layer)) == legs


def test_a_leg_that_swept_by_leaves_the_floor_its_time_as_floor(make_sim, config):
    """A cell occupied for fewer than settle_views views and seen through again keeps the
    time it was first seen as floor: the foot that lands there is a mover's at once."""
    layer = _movers_layer(config)
    empty = room_ahead(make_sim, 2.4).get_point_cloud()
    walked_in = room_ahead(make_sim, 2.4, PERSON).get_point_cloud()
    t = 0.0
    layer.add_view(empty, ORIGIN, 0.0, t)
    t += config.obstacle_layer.motion_window + 0.1
    layer.add_view(walked_in, ORIGIN, 0.0, t)  # the swinging leg, a view
    for _ in range(config.obstacle_layer.clear_views):
        t += 0.1
        layer.add_view(empty, ORIGIN, 0.0, t)
    assert not np.any(_person_cells(layer))
    t += 0.1
    layer.add_view(walked_in, ORIGIN, 0.0, t)  # and the foot landing, 0.1 s after
    legs = _person_cells(layer)
    assert np.any(legs) and np.all(layer.occupied_moving()[legs])


def test_with_rules_5_and_6_off_nothing_is_forgotten_by_time(make_sim, config):
    layer = _movers_layer(config.with_values({"obstacle_layer.cell_memory": 0.0}), on=False)
    last_hit, empty = _walk_in(make_sim, layer, config)
    legs = np.count_nonzero(_person_cells(layer))
    assert legs >= 4 and not np.any(layer.occupied_moving())
    layer.add_view(empty, AWAY, 0.0, last_hit + 100.0)
    assert np.count_nonzero(_person_cells(layer)) == legs


def test_a_coloured_leg_that_walked_in_is_no_landmark(make_sim, config):
    """Denim legs pass for a blue cylinder; where the layer saw them walk in, the map
    keeps no landmark of them. With rule 5 off, it does."""
    from franklin_bt.skills.perception import Blob, Detections, Placed

    leg = Detections(obstacles=[Placed(Blob(320, 240, 500, (300, 200, 340, 280)), 1.0, 0.06,
                                       "blue")])
    empty = room_ahead(make_sim, 2.4).get_point_cloud()
    walked_in = room_ahead(make_sim, 2.4, PERSON).get_point_cloud()
    for on, landmarks in ((True, 0), (False, 1)):
        on_config = config.with_values({"obstacle_layer.forget_movers": on})
        world_map = WorldMap(on_config, camera=CameraModel.from_config(on_config))
        t = 0.0
        for _ in range(3):
            world_map.add_view(Detections(), ORIGIN, seen_at=t, cloud=empty)
            t += 0.1
        t += on_config.obstacle_layer.motion_window
        world_map.add_view(leg, ORIGIN, seen_at=t, cloud=walked_in)
        assert len(world_map.obstacles) == landmarks


def test_a_standing_thing_seen_shifted_by_a_turns_pose_error_is_no_mover(make_sim, config):
    """While the robot turns, a view's pose may be a degree and a half off: the box and
    the walls land a cell or two beside where they were, on floor seen long before."""
    box = "clutter:\n  - {kind: box, pose: [1.6, 0.3, 0], size: [0.3, 0.3, 0.25]}\n"
    for gap, movers in ((config.obstacle_layer.settled_gap, False), (0.0, True)):
        layer = _movers_layer(config.with_values({"obstacle_layer.settled_gap": gap}))
        cloud = room_ahead(make_sim, 2.4, box).get_point_cloud()
        t = 0.0
        for _ in range(3):
            layer.add_view(cloud, ORIGIN, 0.0, t)
            t += 0.1
        layer.add_view(cloud, Pose2D(0.0, 0.0, math.radians(1.5)), 0.0,
                       t + config.obstacle_layer.motion_window)
        assert bool(np.any(layer.occupied_moving())) == movers


# Rule 6 (obstacle_layer.cell_memory): cells not hit for a while are forgotten, but not
# beside the robot.

def _aged_layer(config, memory: float) -> ObstacleLayer:
    config = config.with_values({"obstacle_layer.cell_memory": memory})
    return ObstacleLayer(config, CameraModel.from_config(config))


def _standing_at(make_sim, x: float):
    return room_ahead(make_sim, 2.4, f"clutter:\n  - {{kind: person, pose: [{x}, 0.0, 0]}}\n"
                      ).get_point_cloud()


def _cells_near(layer: ObstacleLayer, x: float) -> int:
    cells = layer.occupied_points()
    return int(np.count_nonzero(np.hypot(cells[:, 0] - x, cells[:, 1]) <= 0.12)) \
        if len(cells) else 0


def test_a_cell_not_hit_for_cell_memory_is_forgotten_out_of_view(make_sim, config):
    """A person seen standing 1.6 m ahead, then the robot turned away: their cells stay
    for cell_memory after their last hit, and go after it."""
    memory = 10.0
    layer = _aged_layer(config, memory)
    layer.add_view(_standing_at(make_sim, 1.6), ORIGIN, 0.0, 0.0)
    legs = _cells_near(layer, 1.6)
    assert legs >= 4
    away = room_ahead(make_sim, 2.4).get_point_cloud()
    layer.add_view(away, AWAY, 0.0, memory - 0.05)
    assert _cells_near(layer, 1.6) == legs
    layer.add_view(away, AWAY, 0.0, memory + 0.05)
    assert _cells_near(layer, 1.6) == 0


def test_cells_beside_the_robot_and_with_cell_memory_off_are_kept(make_sim, config):
    away = room_ahead(make_sim, 2.4).get_point_cloud()
    near = config.obstacle_layer.memory_keep_near - 0.15  # the legs' far side within it
    for memory, x in ((10.0, near), (0.0, 1.6)):  # beside the robot; rule 6 off
        layer = _aged_layer(config, memory)
        layer.add_view(_standing_at(make_sim, x), ORIGIN, 0.0, 0.0)
        legs = _cells_near(layer, x)
        assert legs >= 4
        layer.add_view(away, AWAY, 0.0, 100.0)
        assert _cells_near(layer, x) == legs


def test_a_hazard_cell_is_aged_from_when_the_stop_found_it(config):
    """The emergency stop's cell takes the newest view's time, as a hit would."""
    layer = _aged_layer(config, 10.0)
    empty = np.full((config.camera.height, config.camera.width, 3), np.nan, np.float32)
    layer.add_view(empty, ORIGIN, 0.0, 20.0)
    layer.add_hazard(2.0, 0.0, 0.0)
    layer.add_view(empty, ORIGIN, 0.0, 25.0)
    assert _cells_near(layer, 2.0) == 1
    layer.add_view(empty, ORIGIN, 0.0, 30.5)
    assert _cells_near(layer, 2.0) == 0
