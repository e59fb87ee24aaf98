"""Frames with their capture time: the simulator's latency, the pose history, the cloud
carried to the colour frame's capture, and what latency costs the map."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.bench.lab import map_error_turning
from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.sensor_stream import SensorStream
from franklin_bt.skills.cloud_alignment import carried_to
from franklin_bt.skills.danger_zone import DangerZone
from franklin_bt.skills.pose_history import PoseHistory
from franklin_bt.testing import FIRST_FRAMES, NOISELESS

FACING = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [2.0, 0.6, 180]}
obstacles:
  - {position: [1.2, -0.2], colour: red}
  - {position: [0.45, 0.0], colour: blue}
"""


def test_a_stream_delivers_after_its_latency_in_capture_order():
    stream = SensorStream(1 / 30, 0.05, 0.2, np.random.default_rng(3))  # jitter > period
    arrivals, t = [], 0.0
    while t < 3.0:
        t += 0.001
        if stream.advance(t):
            arrivals.append((t, stream.newest))
    seqs = [k for _, k in arrivals]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)
    assert all(t >= stream.capture_time(k) + 0.05 - 1e-9 for t, k in arrivals)
    assert all(t <= stream.capture_time(k) + 0.05 + 0.2 + 0.002 for t, k in arrivals)


def test_a_frame_shows_the_world_from_the_pose_at_its_capture(make_sim, config):
    sim = make_sim(FACING + NOISELESS)
    sim.advance(FIRST_FRAMES)
    sim.cmd_velocity(0.0, 1.0)
    sim.advance(1.0)  # turning at full rate now
    image, stamp = sim.get_rgb_image(), sim.get_rgb_stamp()
    cloud_stamp = sim.get_point_cloud_stamp()
    s = config.simulator
    assert sim.time - s.colour_latency - s.colour_latency_jitter - 1 / config.camera.frame_rate \
        - 1e-9 <= stamp.time <= sim.time - s.colour_latency + 1e-9
    assert cloud_stamp.time <= sim.time - s.cloud_latency + 1e-9
    assert cloud_stamp.time < stamp.time  # the cloud is the later topic
    at_capture = sim.renderer.render(sim.pose_at(stamp.time), stamp.seq, stamp.time)
    now = sim.renderer.render(sim.pose, stamp.seq, stamp.time)
    assert np.array_equal(image, at_capture.bgr)
    assert not np.array_equal(image, now.bgr)


def test_pose_history_interpolates_between_stamps_and_across_the_yaw_seam():
    history = PoseHistory(span=1.0)
    assert history.at(0.0) is None
    history.add(1.0, Pose2D(0.0, 0.0, math.radians(170)))
    history.add(1.1, Pose2D(0.1, 0.2, math.radians(-170)))
    mid = history.at(1.05)
    assert (mid.x, mid.y) == pytest.approx((0.05, 0.1))
    assert abs(abs(math.degrees(mid.yaw)) - 180.0) < 1e-6
    assert history.at(0.5) == history.at(1.0) and history.at(2.0) == history.at(1.1)
    history.add(2.5, Pose2D(1.0, 0.0, 0.0))
    assert len(history) == 1  # older than the span: gone
    motion = PoseHistory(1.0)
    motion.add(0.0, Pose2D(0.0, 0.0, 0.0))
    motion.add(1.0, Pose2D(0.0, 0.0, math.pi / 2))
    seen_then = motion.motion(0.0, 1.0)  # the old pose, seen from the new one
    assert seen_then.yaw == pytest.approx(-math.pi / 2)


def test_a_cloud_carried_by_the_robots_motion_matches_the_view_from_the_new_pose(
        make_sim, config):
    sim = make_sim(FACING + NOISELESS)
    camera = CameraModel.from_config(config)
    before = Pose2D(0.0, 0.0, 0.0)
    after = Pose2D(0.03, 0.01, math.radians(5.0))
    cloud = sim.renderer.render(before, 1).cloud()
    truth = sim.renderer.render(after, 2).cloud()
    carried = carried_to(cloud, camera, before.relative_to(after),
                         config.perception.carry_fill_gap)
    both = np.isfinite(carried[..., 2]) & np.isfinite(truth[..., 2])
    assert both.mean() > 0.7
    gap = np.abs(carried[..., 2] - truth[..., 2])[both]
    assert np.median(gap) < 0.005 and np.mean(gap < 0.03) > 0.95
    uncarried = np.abs(cloud[..., 2] - truth[..., 2])[both]
    assert np.mean(uncarried < 0.03) < np.mean(gap < 0.03) - 0.1  # the carry mattered


def test_the_emergency_stop_carries_an_old_cloud_into_the_present(make_sim, config):
    sim = make_sim(FACING + NOISELESS)
    zone = DangerZone(config, CameraModel.from_config(config))
    cloud = sim.renderer.render(Pose2D(0.0, 0.0, 0.0), 1).cloud()  # the blue one ahead
    assert zone.check(cloud, 0.5) is not None
    # The robot has turned 90 degrees since the capture: the blue one is beside it now.
    turned = Pose2D(0.0, 0.0, 0.0).relative_to(Pose2D(0.0, 0.0, math.pi / 2))
    assert zone.check(cloud, 0.5, moved=turned) is None


def test_latency_compensation_keeps_an_obstacle_seen_while_turning_in_place(config):
    kwargs = dict(distance=2.0, turn_rate=1.0, cloud_latency=0.12, seconds=7.0,
                  start_deg=-40.0)
    compensated = map_error_turning(config, True, **kwargs)
    assert compensated.views >= 8 and compensated.placed >= 0.8 * compensated.views
    assert compensated.landmarks == 1 and compensated.error_m <= 0.03
    # Without it, a view placed from the present pose is off by the turn since capture.
    paired = map_error_turning(config, False, paired=True, **kwargs)
    assert paired.error_m > 0.15
