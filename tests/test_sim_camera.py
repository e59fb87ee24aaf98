"""The simulated D435: objects where the world puts them, in the optical frame, with the
world file's noise; colours inside the task's thresholds as the real paint is."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.testing import FIRST_FRAMES, NOISELESS

FACING_GARAGE = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [1.5, 0, 180]}
obstacles:
  - {position: [1.0, 0.35], colour: red}
"""


def first_frame(sim):
    sim.advance(FIRST_FRAMES)
    return sim.current_frame()


def hsv_mask(bgr, lower, upper):
    return cv2.inRange(cv2.cvtColor(np.ascontiguousarray(bgr), cv2.COLOR_BGR2HSV),
                       np.array(lower), np.array(upper)) > 0


VIOLET = ([118, 70, 65], [140, 255, 135])
YELLOW = ([22, 120, 85], [35, 255, 255])
RED = ([0, 150, 80], [10, 255, 255])


def expected_column(config, x, y, z):
    """Pinhole projection by hand: camera at the mount, pitched down, optical z forward."""
    c = config.camera
    pitch = math.radians(c.pitch)
    fwd, left, up = x - c.mount_x, y - c.mount_y, z - c.mount_z
    z_opt = fwd * math.cos(pitch) - up * math.sin(pitch)
    return c.cx + c.fx * (-left) / z_opt


def test_no_frame_before_the_first_camera_message(make_sim):
    sim = make_sim(FACING_GARAGE)
    assert sim.get_rgb_image() is None and sim.get_point_cloud() is None
    frame = first_frame(sim)
    assert sim.get_rgb_image().shape == (480, 640, 3) and sim.get_rgb_image().dtype == np.uint8
    cloud = sim.get_point_cloud()
    assert cloud.shape == (480, 640, 3) and cloud.dtype == np.float32
    assert frame is sim.current_frame()  # stale until the next 1/30 s


def test_pillars_appear_in_the_expected_columns(make_sim, config):
    sim = make_sim(FACING_GARAGE + NOISELESS)
    frame = first_frame(sim)
    violet = hsv_mask(frame.bgr, *VIOLET)
    left, right = sim.world.garage.pillar_centres(sim.world.garage_pose)
    front_x = sim.world.garage_pose.transform(sim.world.garage.outer_depth / 2, 0)[0]
    row = 200
    cols = np.nonzero(violet[row])[0]
    assert cols.size > 10
    halves = [cols[cols < 320], cols[cols >= 320]]
    for (px, py), found in zip((right, left), halves, strict=True):
        # The world's left pillar (y > 0) is in the image's left half, and vice versa.
        u = expected_column(config, front_x, py, 0.2)
        assert found.size > 0
        assert abs(found.mean() - u) < 6.0, (found.mean(), u, px)


def test_cloud_points_lie_on_the_surfaces_they_show(make_sim, config):
    sim = make_sim(FACING_GARAGE + NOISELESS)
    frame = first_frame(sim)
    camera = CameraModel.from_config(config)
    robot_pts = camera.optical_to_robot(frame.cloud())
    pillars = [r for n, r in sim.world.garage_parts().items() if n.startswith("pillar")]
    violet = hsv_mask(frame.bgr, *VIOLET)
    pts = robot_pts[violet]
    pts = pts[np.isfinite(pts[:, 0])]
    gaps = np.minimum(*(rectangle_distance(r, pts[:, 0], pts[:, 1]) for r in pillars))
    assert len(gaps) > 200 and np.percentile(gaps, 95) < 0.004
    red = hsv_mask(frame.bgr, *RED)
    pts = robot_pts[red]
    radial = np.hypot(pts[:, 0] - 1.0, pts[:, 1] - 0.35)
    assert len(radial) > 100
    assert np.median(np.abs(radial - 0.0265)) < 0.002
    assert pts[:, 2].min() >= 0.0 and pts[:, 2].max() <= 0.35 + 1e-3


def test_floor_is_level_at_the_right_height_in_the_optical_convention(make_sim, config):
    sim = make_sim("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [0, 3, 90]}\n"
                   + NOISELESS)
    cloud = first_frame(sim).cloud()
    floor = cloud[300:]
    assert np.all(floor[..., 1] > 0)  # below the camera: optical y points down
    assert np.all(floor[..., 2] > 0)  # in front: optical z forward
    assert np.all(floor[:, 400:, 0] > 0) and np.all(floor[:, :200, 0] < 0)  # x right
    robot = CameraModel.from_config(config).optical_to_robot(floor)
    assert np.abs(robot[..., 2]).max() < 1e-4  # rotated by the pitch: level, at z = 0
    # The image's bottom row sees the floor where the camera's lower view edge meets it.
    c = config.camera
    angle = math.radians(c.pitch) + math.atan2(479 - c.cy, c.fy)
    assert robot[-1, 320, 0] == pytest.approx(c.mount_x + c.mount_z / math.tan(angle), abs=1e-3)


def test_depth_noise_grows_with_depth_squared(make_sim):
    clean = make_sim(FACING_GARAGE + NOISELESS)
    noisy_text = FACING_GARAGE + NOISELESS.replace("depth_noise: 0.0", "depth_noise: 0.01")
    noisy = make_sim(noisy_text)
    z0, z1 = first_frame(clean).depth, first_frame(noisy).depth
    for depth in (1.0, 2.0):
        band = (z0 > depth * 0.95) & (z0 < depth * 1.05)
        std = np.std((z1 - z0)[band])
        assert std == pytest.approx(0.01 * depth ** 2, rel=0.15)


def test_dropout_range_and_registration_shift(make_sim):
    text = FACING_GARAGE + """
sensors: {depth_model: ideal, depth_noise: 0.0, depth_dropout: 0.1, depth_max: 1.2,
          registration_shift: [3, -2]}
"""
    frame = first_frame(make_sim(text))
    clean = first_frame(make_sim(FACING_GARAGE + NOISELESS))
    cloud = frame.cloud()
    within = clean.depth <= 1.2
    dropped = np.isnan(frame.depth) & within
    assert dropped.sum() / within.sum() == pytest.approx(0.1, abs=0.01)
    assert np.nanmax(cloud[..., 2]) <= 1.2
    # cloud[v, u] holds what colour pixel (u - 3, v + 2) sees.
    ref = clean.cloud()
    a, b = cloud[100:400, 100:500], ref[102:402, 97:497]
    both = np.isfinite(a[..., 2]) & np.isfinite(b[..., 2])
    np.testing.assert_allclose(a[both], b[both], atol=1e-6)


def test_rendered_paint_falls_inside_the_task_thresholds(make_sim, config):
    sim = make_sim(FACING_GARAGE.replace("[1.5, 0, 180]", "[1.3, 0.1, 165]"))
    frame = first_frame(sim)
    clean = first_frame(make_sim(FACING_GARAGE.replace("[1.5, 0, 180]", "[1.3, 0.1, 165]")
                                 + NOISELESS))
    camera = CameraModel.from_config(config)
    pts = camera.optical_to_robot(camera_cloud_unshifted(clean))
    parts = sim.world.garage_parts()
    hsv_yellow = hsv_mask(frame.bgr, *YELLOW)
    hsv_violet = hsv_mask(frame.bgr, *VIOLET)
    near = {name: rectangle_distance(rect, pts[..., 0], pts[..., 1]) < 0.002
            for name, rect in parts.items()}
    pillar = near["pillar_left"] | near["pillar_right"]
    yellow = near["back_wall"] | near["side_wall_left"] | near["side_wall_right"]
    assert yellow.sum() > 2000 and pillar.sum() > 300
    assert hsv_yellow[yellow].mean() > 0.97
    assert hsv_violet[pillar].mean() > 0.9
    hsv = cv2.cvtColor(np.ascontiguousarray(frame.bgr), cv2.COLOR_BGR2HSV)
    mean_h, mean_s, mean_v = hsv[yellow & hsv_yellow].mean(axis=0)
    assert abs(mean_h - 29) < 2 and abs(mean_s - 168) < 12 and abs(mean_v - 159) < 15


def rectangle_distance(rect, x, y):
    c, s = math.cos(rect.yaw), math.sin(rect.yaw)
    lx = c * (x - rect.cx) + s * (y - rect.cy)
    ly = -s * (x - rect.cx) + c * (y - rect.cy)
    return np.hypot(np.maximum(np.abs(lx) - rect.half_x, 0),
                    np.maximum(np.abs(ly) - rect.half_y, 0))


def camera_cloud_unshifted(frame):
    """With a zero registration shift the cloud lines up with the colour pixels."""
    assert frame.shift == (0, 0)
    return frame.cloud()


def test_same_world_and_seed_give_identical_frames_and_poses(make_sim):
    def run(seed):
        sim = make_sim(FACING_GARAGE, seed=seed)
        sim.advance(FIRST_FRAMES)
        frames = []
        for k in range(15):
            sim.cmd_velocity(0.2, 0.3 * math.sin(k))
            sim.clock.sleep(0.1)
            frames.append((sim.get_rgb_image().copy(), sim.get_point_cloud().copy(),
                           sim.get_odometry(), sim.pose))
        return frames

    a, b, other = run(5), run(5), run(6)
    for (ia, ca, oa, pa), (ib, cb, ob, pb) in zip(a, b, strict=True):
        assert np.array_equal(ia, ib) and np.array_equal(ca, cb, equal_nan=True)
        assert np.array_equal(oa, ob) and pa == pb
    assert not np.array_equal(a[-1][1], other[-1][1], equal_nan=True)


def test_frame_arrays_are_read_only(make_sim):
    sim = make_sim(FACING_GARAGE)
    sim.advance(FIRST_FRAMES)
    with pytest.raises(ValueError):
        sim.get_rgb_image()[0, 0] = 0
    with pytest.raises(ValueError):
        sim.get_point_cloud()[0, 0] = 0
