"""The mission map: remembers obstacles out of view, clears what is seen clear, inflates
by the robot's radius and margin, grows with what is known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.goals import free_goal, parking_approach, short_of, staging_point
from franklin_bt.skills.mapping import WorldMap
from franklin_bt.skills.perception import Blob, Detections, Placed
from franklin_bt.skills.planning import plan

BLOB = Blob(320, 240, 500, (300, 200, 340, 280))


def view(*obstacles):
    return Detections(obstacles=[Placed(BLOB, x, y, colour) for colour, x, y in obstacles])


def test_obstacle_stays_known_after_leaving_the_view(config):
    m = WorldMap(config)
    m.add_view(view(("red", 1.0, 0.2)), Pose2D(0, 0, 0))
    for _ in range(10):  # turned away: the obstacle is behind the robot now
        m.add_view(view(), Pose2D(0, 0, math.pi))
    assert [(lm.colour, round(lm.x, 3), round(lm.y, 3)) for lm in m.obstacles] == \
        [("red", 1.0, 0.2)]


def test_obstacle_seen_clear_again_is_cleared(config):
    m = WorldMap(config)
    m.add_view(view(("red", 1.0, 0.0)), Pose2D(0, 0, 0))
    for _ in range(config.mapping.clear_after - 1):
        m.add_view(view(), Pose2D(0, 0, 0))
    assert len(m.obstacles) == 1
    m.add_view(view(), Pose2D(0, 0, 0))
    assert m.obstacles == []


def test_views_fuse_into_one_landmark_in_the_odometry_frame(config):
    m = WorldMap(config)
    rng = np.random.default_rng(0)
    for k in range(20):
        pose = Pose2D(0.05 * k, 0.0, 0.0)
        x, y = 1.5 - pose.x + rng.normal(0, 0.01), 0.3 + rng.normal(0, 0.01)
        m.add_view(view(("green", x, y), ("blue", 1.0 - pose.x + 0.6, -0.5)), pose)
    assert len(m.obstacles) == 2
    green = next(lm for lm in m.obstacles if lm.colour == "green")
    assert math.hypot(green.x - 1.5, green.y - 0.3) < 0.01 and green.seen == 20


def test_after_a_wheel_slip_a_few_views_move_the_landmark_to_where_it_now_is(config):
    """Seen 30 times at rest, then the odometry over-counts 12 cm over a metre driven: in
    the odometry frame the obstacle now sits 12 cm farther on, and the map must follow
    (a plain running mean would stay 11 cm behind)."""
    m = WorldMap(config)
    for _ in range(30):
        m.add_view(view(("red", 1.5, 0.0)), Pose2D(0, 0, 0))
    for k in range(1, 11):  # 1 m driven in odometry, 0.88 m really: the slip
        m.add_view(view(), Pose2D(0.1 * k, 0.0, math.pi))  # looking away meanwhile
    pose = Pose2D(1.0, 0.0, 0.0)
    for _ in range(3):  # really 1.5 - 0.88 = 0.62 m ahead: it shows at 1.62 in odometry
        m.add_view(view(("red", 0.62, 0.0)), pose)
    (red,) = m.obstacles
    assert red.x == pytest.approx(1.62, abs=0.02)


def test_after_a_push_a_landmark_seen_long_at_rest_restarts_from_the_new_views(config):
    """Seen 50 times at rest (spread 3 mm), then the robot is pushed 7 cm sideways, which
    odometry does not see: the obstacle now shows 7 cm off in the odometry frame. The Kalman
    update alone would move it 1 % a view (seed 11 #4 + push: the map stayed 6.8 cm off and
    Park refused a passable way in); `reset_views` views in a row restart it there."""
    m = WorldMap(config)
    for _ in range(50):
        m.add_view(view(("red", 1.0, 0.0)), Pose2D(0, 0, 0))
    for _ in range(config.mapping.reset_views - 1):
        m.add_view(view(("red", 1.0, 0.07)), Pose2D(0, 0, 0))
    (red,) = m.obstacles
    assert red.y < 0.01  # not yet: a view or two may be strays
    m.add_view(view(("red", 1.0, 0.07)), Pose2D(0, 0, 0))
    assert (red.x, red.y) == (pytest.approx(1.0, abs=1e-9), pytest.approx(0.07, abs=1e-9))


def test_strays_to_every_side_do_not_restart_a_settled_landmark(config):
    """Views as far off as a push, but to alternate sides: noise, so the landmark stays."""
    m = WorldMap(config)
    for _ in range(50):
        m.add_view(view(("red", 1.0, 0.0)), Pose2D(0, 0, 0))
    for k in range(12):
        m.add_view(view(("red", 1.0, 0.07 if k % 2 else -0.07)), Pose2D(0, 0, 0))
    (red,) = m.obstacles
    assert abs(red.y) < 0.01 and red.x == pytest.approx(1.0)


def test_a_path_counts_as_on_an_obstacle_only_if_it_brings_the_robot_nearer(config):
    """The robot stands 21 cm from an obstacle (closer than Park's clearance allows): a
    way leading off is not on it, a way passing nearer than it stands now is."""
    m = WorldMap(config)
    m.add_view(view(("red", 0.21, 0.0)), Pose2D(0, 0, 0))
    away = np.column_stack((np.linspace(0.0, -0.5, 51), np.zeros(51)))
    assert m.obstacle_on(away, config.goals.park_clearance) is None
    nearer = np.array([(0.0, 0.0), (0.02, 0.05), (0.02, 0.5)])  # 20.6 cm at its nearest
    assert m.obstacle_on(nearer, config.goals.park_clearance) is m.obstacles[0]


def test_an_obstacle_hidden_behind_a_nearer_one_is_not_cleared(config):
    m = WorldMap(config)
    m.add_view(view(("red", 0.4, 0.0), ("blue", 1.2, 0.01)), Pose2D(0, 0, 0))
    for _ in range(config.mapping.clear_after + 2):  # only the near one shows now
        m.add_view(view(("red", 0.4, 0.0)), Pose2D(0, 0, 0))
    assert sorted(lm.colour for lm in m.obstacles) == ["blue", "red"]
    beside = WorldMap(config)  # 14 deg off the near one's line of sight: in the open
    beside.add_view(view(("red", 0.4, 0.0), ("blue", 1.2, 0.3)), Pose2D(0, 0, 0))
    for _ in range(config.mapping.clear_after):
        beside.add_view(view(("red", 0.4, 0.0)), Pose2D(0, 0, 0))
    assert [lm.colour for lm in beside.obstacles] == ["red"]


def test_an_obstacle_behind_what_the_depth_layer_holds_is_not_cleared(config):
    """A walker standing in front of a cylinder hides it from the colour camera: missing
    it then is no evidence that it has gone (lab-day world #7 lost one so)."""
    for leg, kept in (((0.8, 0.0), ["blue"]), ((0.8, 0.3), []), ((1.17, 0.0), [])):
        m = WorldMap(config)
        m.add_view(view(("blue", 1.2, 0.01)), Pose2D(0, 0, 0))
        m.add_hazard(*leg)  # in front / 20 deg off the line of sight / at the face itself
        for _ in range(config.mapping.clear_after + 2):
            m.add_view(view(), Pose2D(0, 0, 0))
        assert [lm.colour for lm in m.obstacles] == kept, leg


def test_an_obstacle_behind_the_garage_is_not_cleared(config):
    """The garage's walls are as tall as a cylinder: missing one behind them is no
    evidence that it has gone (a garage ringed by obstacles lost its far ones)."""
    garage = Pose2D(1.2, 0.0, math.pi)
    behind = ("blue", 2.0, 0.05)  # 0.55 m behind the back wall, on the line of sight
    for known, kept in ((garage, ["blue"]), (None, [])):
        m = WorldMap(config)
        m.add_view(view(behind), Pose2D(0, 0, 0), known)
        for _ in range(config.mapping.clear_after + 2):
            m.add_view(view(), Pose2D(0, 0, 0), known)
        assert [lm.colour for lm in m.obstacles] == kept


def test_inflation_and_growth(config):
    m = WorldMap(config)
    m.add_view(view(("red", 2.0, 0.0)), Pose2D(0, 0, 0))
    grid = m.grid(Pose2D(0, 0, 0), None)
    reach = config.perception.obstacle_radius + config.robot.radius + \
        config.mapping.obstacle_margin
    assert not grid.is_free(2.0 - reach + 0.015, 0.0)
    assert grid.is_free(2.0 - reach - 0.015, 0.0)
    assert grid.is_free(2.0 + reach + 0.015, 0.0)
    far = m.grid(Pose2D(6.0, 4.0, 0), None)
    assert far.free.shape[1] > grid.free.shape[1]  # the grid grows with the robot's travel


def test_garage_is_forbidden_outside_and_open_inside(config):
    m = WorldMap(config)
    garage = Pose2D(2.0, 0.0, math.pi)
    grid = m.grid(Pose2D(0, 0, 0), garage, garage_margin=0.0)
    inside = m.garage_shape.interior_centre(garage)
    assert grid.is_free(*inside)  # 6 cm of clearance each side
    assert not grid.is_free(2.0 + 0.25 + 0.1, 0.0)  # right behind the back wall
    padded = m.grid(Pose2D(0, 0, 0), garage)
    assert not padded.is_free(*inside)  # with the travel margin the interior is closed


def test_goals_follow_the_task_rules(config):
    garage = Pose2D(2.0, 0.0, math.pi)
    shape = WorldMap(config).garage_shape
    sx, sy = staging_point(garage, shape, config)
    assert (sx, sy) == pytest.approx((2.0 - 0.25 - config.goals.staging_distance, 0.0))
    assert short_of(Pose2D(0, 0, 0), (1.0, 0.0), 0.4) == pytest.approx((0.6, 0.0))
    points = parking_approach(garage, shape, config)
    assert len(points) == config.goals.approach_points + 2
    assert points[-1] == pytest.approx(shape.interior_centre(garage))


def test_goal_in_a_forbidden_cell_moves_to_the_nearest_free_one(config):
    m = WorldMap(config)
    m.add_view(view(("red", 1.0, 0.0)), Pose2D(0, 0, 0))
    grid = m.grid(Pose2D(0, 0, 0), None)
    moved = free_goal((1.0, 0.05), grid, config)
    assert grid.is_free(*moved) and not grid.is_free(1.0, 0.05)
    assert math.hypot(moved[0] - 1.0, moved[1] - 0.0) == pytest.approx(0.26, abs=0.02)


def test_planned_path_avoids_remembered_obstacles(config):
    m = WorldMap(config)
    m.add_view(view(("red", 1.0, 0.0), ("blue", 1.0, 0.45)), Pose2D(0, 0, 0))
    grid = m.grid(Pose2D(0, 0, 0), None, extra_points=((2.0, 0.0),))
    result = plan(grid, (0.0, 0.0), (2.0, 0.0))
    assert result.found
    for lm in m.obstacles:
        d = np.hypot(result.path[:, 0] - lm.x, result.path[:, 1] - lm.y)
        assert d.min() >= config.robot.radius + config.perception.obstacle_radius


def _berth(path: np.ndarray, obstacle: tuple[float, float]) -> float:
    return float(np.hypot(path[:, 0] - obstacle[0], path[:, 1] - obstacle[1]).min())


def _gap_map(config, upper_y: float) -> tuple[WorldMap, tuple[float, float], tuple[float, float]]:
    """Two obstacles across the way at x = 1 m, one at y = 0 and one at `upper_y`."""
    m = WorldMap(config)
    m.add_view(view(("red", 1.0, 0.0), ("blue", 1.0, upper_y)), Pose2D(0, 0, 0))
    return m, (1.0, 0.0), (1.0, upper_y)


def test_path_keeps_to_the_middle_of_a_gap_with_room(config):
    """A 0.62 m gap (centre to centre) whose shortest line grazes one side: the proximity
    penalty moves the path to the middle, about 5 cm more berth each side than the
    keep-out margin alone; without it the path keeps the bare margin."""
    m, lower, upper = _gap_map(config, 0.62)
    start, goal = (0.0, 0.45), (2.0, 0.45)
    grid = m.grid(Pose2D(*start, 0), None, extra_points=(goal,))
    p = config.planning
    kept = plan(grid, start, goal, comfort=p.comfort_distance,
                proximity_cost=p.proximity_cost).path
    bare = plan(grid, start, goal).path
    keep_out = config.robot.radius + config.perception.obstacle_radius + \
        config.mapping.obstacle_margin
    assert _berth(bare, upper) < keep_out + 0.02
    assert min(_berth(kept, lower), _berth(kept, upper)) > keep_out + 0.035
    assert all(grid.is_free(x, y) for x, y in kept)


def test_path_still_squeezes_through_a_gap_without_room(config):
    """A 0.56 m gap leaves 5 cm of free space for the robot's centre, in a row of
    obstacles too close to pass between elsewhere: the penalty costs more there but is no
    wall, so the path goes through rather than 1.5 m round the row's end."""
    m = WorldMap(config)
    row = [0.0, 0.56, -0.4, -0.8, 0.96, 1.36]
    m.add_view(view(*(("red", 1.0, y) for y in row)), Pose2D(0, 0, 0))
    start, goal = (0.0, 0.28), (2.0, 0.28)
    grid = m.grid(Pose2D(*start, 0), None, extra_points=(goal,))
    p = config.planning
    path = plan(grid, start, goal, comfort=p.comfort_distance,
                proximity_cost=p.proximity_cost).path
    through = path[np.abs(path[:, 0] - 1.0) < 0.05]
    assert len(through) and np.all((through[:, 1] > 0.0) & (through[:, 1] < 0.56))


def test_penalty_leaves_paths_in_open_space_alone(config):
    m = WorldMap(config)
    m.add_view(view(("red", 1.0, 1.0)), Pose2D(0, 0, 0))
    grid = m.grid(Pose2D(0, 0, 0), None, extra_points=((2.0, 0.0),))
    p = config.planning
    kept = plan(grid, (0.0, 0.0), (2.0, 0.0), comfort=p.comfort_distance,
                proximity_cost=p.proximity_cost).path
    assert np.array_equal(kept, plan(grid, (0.0, 0.0), (2.0, 0.0)).path)


def test_a_depth_layer_cell_blocks_every_grid_cell_within_reach_and_none_beyond(config):
    """The grid's layer cells, grown over their bounding box only, against growing each
    cell by hand over the whole grid: walls near the grid's border and in its middle."""
    m = WorldMap(config)
    rng = np.random.default_rng(4)
    points = np.vstack([rng.uniform(-0.5, 2.5, (40, 2)),
                        np.column_stack([np.linspace(0.0, 2.0, 60), np.full(60, 1.2)])])
    m._layer = lambda garage_pose: (points, np.zeros(len(points), dtype=bool))
    grid = m.grid(Pose2D(1.0, 1.0, 0.0), None)
    res = grid.resolution
    reach = m.robot_radius + m.m.obstacle_margin
    rows, cols = np.indices(grid.free.shape)
    centres = np.column_stack([grid.x0 + cols.ravel() * res, grid.y0 + rows.ravel() * res])
    cells = np.round((points - [grid.x0, grid.y0]) / res)
    h, w = grid.free.shape
    cells = cells[(cells >= 0).all(axis=1) & (cells < [w, h]).all(axis=1)]  # on the grid
    cells = cells * res + [grid.x0, grid.y0]
    nearest = np.full(len(centres), np.inf)
    for cell in cells:
        nearest = np.minimum(nearest, np.hypot(*(centres - cell).T))
    expected_free = (nearest > reach + 1e-9).reshape(grid.free.shape)
    assert (grid.free == expected_free).mean() > 0.9995  # rounding at exactly `reach`
    assert not grid.free[~expected_free & (nearest < reach - res).reshape(grid.free.shape)].any()
    assert grid.free[(nearest > reach + res).reshape(grid.free.shape)].all()
