"""The simulated D435's depth against the sensor's published figures and its physics:
noise, steps and drift on a flat board; flying pixels and the occlusion shadow at a depth
edge; no depth nearer than min-Z, on black plastic or on thin legs at range; ghosts as the
world asks; the same world and seed giving the same depth."""

from __future__ import annotations

import numpy as np
import pytest

from franklin_bt.bench.depth_probe import measure
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.rendering import Renderer
from franklin_bt.testing import world_from

BOARD = """version: 1
robot: {{pose: [0, 0, 0]}}
garage: {{pose: [9, 9, 0]}}
clutter:
  - {{kind: box, pose: [{x}, 0, 90], size: [6.0, 0.02, 2.0], colour: {colour}}}
{extra}"""


def depth_of(config, text: str, seed: int = 1, index: int = 0, time: float = 0.0):
    frame = Renderer(world_from(text, config=config), config, seed).render(Pose2D(0, 0, 0), index,
                                                                   time)
    truth = frame._shot.distance.copy()
    return truth, np.array(frame.depth)


@pytest.fixture(scope="module")
def figures(config):
    return measure(config, seed=3, frames=12)


def test_spatial_noise_is_the_published_subpixel_rms_at_1_2_and_3_m(figures):
    assert [w.distance_m for w in figures.walls] == [1.0, 2.0, 3.0]
    for wall in figures.walls:
        assert 0.6 <= wall.ratio <= 1.6, wall


def test_a_patch_mean_moves_as_a_real_d435s_and_comes_in_steps(figures):
    assert 1.5 <= figures.patch_mean_jitter_mm <= 8.0
    assert figures.patch_distinct_depths <= 300


def test_a_cylinder_before_a_wall_has_flying_pixels_and_a_shadow(figures):
    assert figures.points_between_per_row >= 0.5
    # The shadow is f B (1/z_near - 1/z_far) wide, in colour pixels, to a pixel or two.
    assert figures.shadow_px >= 4
    assert figures.shadow_px == pytest.approx(figures.published_shadow_px, abs=3)


def test_depth_sits_on_the_disparity_steps(config):
    p = config.depth_camera
    truth, depth = depth_of(config, BOARD.format(x=2.01, colour="room_wall", extra=""))
    z = depth[np.isfinite(depth) & np.isfinite(truth)]
    disparity = p.focal * p.baseline / z
    steps = disparity / p.subpixel_step
    # Depth is rounded to the driver's millimetre, so the steps are whole to that.
    slack = p.focal * p.baseline / z ** 2 * p.depth_unit / p.subpixel_step
    assert np.all(np.abs(steps - np.round(steps)) <= slack + 1e-6)


def test_nothing_nearer_than_min_z(config):
    p = config.depth_camera
    min_z = p.focal * p.baseline / p.search_range
    # The board as near as the robot's disc lets it stand: 13 cm ahead of the camera.
    truth, depth = depth_of(config, BOARD.format(x=0.19, colour="cardboard", extra=""))
    near = truth < min_z * 0.95
    assert near.sum() > 1000
    assert np.isnan(depth[near]).all()


@pytest.mark.parametrize(("colour", "low", "high"), [("robot_dark", 0.0, 0.3),
                                                     ("cardboard", 0.9, 1.0)])
def test_black_plastic_gives_sparse_depth_cardboard_full(config, colour, low, high):
    truth, depth = depth_of(config, BOARD.format(x=1.01, colour=colour, extra=""))
    board = np.isfinite(truth) & (np.abs(truth - 1.0) < 0.3)
    share = np.isfinite(depth[board]).mean()
    assert low <= share <= high


def test_a_thin_leg_at_range_loses_its_depth_a_cylinder_keeps_it(config):
    legs = ("obstacles:\n  - {position: [2.5, -0.3], colour: red, radius: 0.003}\n"
            "  - {position: [2.5, 0.3], colour: red}\n")
    truth, depth = depth_of(config, BOARD.format(x=4.0, colour="room_wall", extra=legs))
    row = 130  # above the floor at 4 m: only the board behind the legs
    near = np.flatnonzero(truth[row] < 3.0)
    thin, thick = near[near > 320], near[near < 320]  # +y is left in the image
    assert len(thin) >= 1 and len(thick) >= 10
    rows = slice(100, 160)
    thin_cols = slice(thin.min(), thin.max() + 1)
    thick_cols = slice(thick.min() + 2, thick.max() - 1)  # inside its edges' flying pixels
    measured = np.abs(depth[rows, thin_cols] - truth[rows, thin_cols]) < 0.2
    assert measured.mean() < 0.1
    assert (np.abs(depth[rows, thick_cols] - truth[rows, thick_cols]) < 0.2).mean() > 0.9


def test_ghosts_come_as_the_world_asks(config):
    text = BOARD.format(x=3.01, colour="room_wall", extra="")
    ghostly = text.replace("version: 1", "version: 1\nsensors: {depth_camera: {ghost_rate: 1.0, "
                           "ghost_depth: [0.3, 0.35], ghost_radius: [10, 10]}}")
    quiet = text.replace("version: 1", "version: 1\nsensors: {depth_camera: {ghost_rate: 0.0}}")
    for i in range(3):
        # Nearer than the nearest floor the camera sees (0.44 m): in free space anywhere.
        truth, depth = depth_of(config, ghostly, index=i)
        false = depth < truth - 0.08
        assert np.count_nonzero(false) >= 78  # a 10 px disc, a quarter of it in a corner
        truth, depth = depth_of(config, quiet, index=i)
        assert np.count_nonzero(depth < truth - 0.3) == 0


def test_the_same_world_and_seed_give_the_same_depth(config):
    text = BOARD.format(x=2.01, colour="room_wall", extra="")
    _, a = depth_of(config, text, seed=5, index=7, time=0.5)
    _, b = depth_of(config, text, seed=5, index=7, time=0.5)
    _, c = depth_of(config, text, seed=6, index=7, time=0.5)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(np.nan_to_num(a), np.nan_to_num(c))


def test_the_ideal_model_is_exact_without_noise(config):
    text = BOARD.format(x=2.01, colour="room_wall", extra="").replace(
        "version: 1", "version: 1\nsensors: {depth_model: ideal, depth_noise: 0, "
        "depth_dropout: 0}")
    truth, depth = depth_of(config, text)
    seen = np.isfinite(truth)
    np.testing.assert_allclose(depth[seen], truth[seen])


@pytest.mark.parametrize("pose, patch", [((0.0, 0.0, 0.0), (1.2, 0.25)),
                                         ((1.0, -2.0, 90.0), (0.75, -0.8))])
def test_a_shiny_patch_loses_depth_where_it_lies_on_the_floor(config, pose, patch):
    """Each floor pixel's own point, from its true depth through the camera model, decides
    whether it lies on the patch: the model's floor geometry must agree, at any heading."""
    text = BOARD.format(x=9.0, colour="room_wall", extra="").replace(
        "version: 1", "version: 1\nsensors: {depth_camera: {ghost_rate: 0.0}}")
    renderer = Renderer(world_from(text, config=config), config, seed=1)
    radius = 0.25
    renderer.depth_sensor.shiny = np.array([[*patch, radius]])
    robot = Pose2D(pose[0], pose[1], np.radians(pose[2]))
    frame = renderer.render(robot, 0, 0.0)
    floor = frame._shot.material == 0
    truth = np.where(floor, frame._shot.distance, np.nan)
    depth = np.array(frame.depth)
    camera = renderer.camera
    optical = np.stack((camera.normalised_columns()[None, :] * truth,
                        camera.normalised_rows()[:, None] * truth, truth), axis=-1)
    ahead_left = camera.optical_to_robot(optical)[..., :2]
    c, s = np.cos(robot.yaw), np.sin(robot.yaw)
    wx = robot.x + c * ahead_left[..., 0] - s * ahead_left[..., 1]
    wy = robot.y + s * ahead_left[..., 0] + c * ahead_left[..., 1]
    near = np.hypot(wx - patch[0], wy - patch[1])
    on, off = floor & (near < radius - 0.02), floor & (near > radius + 0.02) & (near < 0.6)
    assert np.count_nonzero(on) > 2000 and np.count_nonzero(off) > 2000
    kept_on = np.isfinite(depth[on]).mean()
    kept_off = np.isfinite(depth[off]).mean()
    assert kept_on < 1.0 - config.depth_camera.shiny_loss + 0.05
    assert kept_off > 0.9
