"""Recordings as ROS 1 bags: what `rosbags` alone reads in them, the cloud rebuilt from
depth, replays that decide as the run did, and a bag from `rosbag record` on the lab
robot (raw images and the point cloud under the lab's topic names)."""

from __future__ import annotations

import json
from collections import Counter

import cv2
import numpy as np
import pytest
from PIL import Image as PILImage
from rosbags.rosbag1 import Reader, Writer
from rosbags.typesys import Stores, get_typestore

from franklin_bt.bt.tree_paths import resolve_tree
from franklin_bt.core.config import load_config
from franklin_bt.core.errors import InputError
from franklin_bt.missions.mission import run_simulated
from franklin_bt.missions.replay_video import replay
from franklin_bt.robot.bag_recording import depth_mm, fit_pinhole
from franklin_bt.robot.bag_replay import cloud_from_depth
from franklin_bt.robot.bag_types import BUTTON_EVENT_MD5, typestore
from franklin_bt.robot.sim.world import load_world

WORLD = "worlds/visible_entrance.yaml"


def record(folder, config):
    bag = folder / "run.bag"
    result = run_simulated(resolve_tree("park_visible"), WORLD, config, out_dir=folder,
                           record_dir=bag)
    return bag, result


@pytest.fixture(scope="module")
def jpeg_bag(tmp_path_factory):
    return record(tmp_path_factory.mktemp("jpeg"), load_config())


@pytest.fixture(scope="module")
def png_bag(tmp_path_factory):
    folder = tmp_path_factory.mktemp("png")
    overrides = folder / "png.yaml"
    overrides.write_text("bag:\n  colour_format: png\n")
    return record(folder, load_config(overrides))


def ticks(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


@pytest.mark.slow  # a whole recorded mission, replayed
def test_rosbags_alone_reads_every_topic_with_its_standard_type(jpeg_bag):
    bag, result = jpeg_bag
    store = get_typestore(Stores.ROS1_NOETIC)  # rosbags' own, none of this project's code
    counts: Counter = Counter()
    with Reader(bag) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        md5 = {c.topic: c.digest for c in reader.connections}
        for connection, _, raw in reader.messages():
            counts[connection.topic] += 1
            if connection.msgtype.startswith(("sensor_msgs", "nav_msgs", "geometry_msgs",
                                              "std_msgs")) and counts[connection.topic] == 1:
                first = store.deserialize_ros1(raw, connection.msgtype)
                if connection.topic.endswith("/compressed"):
                    image = cv2.imdecode(np.asarray(first.data), cv2.IMREAD_COLOR)
                    assert first.format == "jpeg" and image.shape == (480, 640, 3)
                if connection.topic.endswith("/compressedDepth"):
                    depth = cv2.imdecode(np.asarray(first.data[12:]), cv2.IMREAD_UNCHANGED)
                    assert "compressedDepth" in first.format and depth.dtype == np.uint16
    assert types == {
        "/camera/color/image_raw/compressed": "sensor_msgs/msg/CompressedImage",
        "/camera/color/camera_info": "sensor_msgs/msg/CameraInfo",
        "/camera/depth_registered/image_raw/compressedDepth": "sensor_msgs/msg/CompressedImage",
        "/camera/depth_registered/camera_info": "sensor_msgs/msg/CameraInfo",
        "/odom": "nav_msgs/msg/Odometry",
        "/mobile_base/events/bumper": "kobuki_msgs/msg/BumperEvent",
        "/mobile_base/events/button": "kobuki_msgs/msg/ButtonEvent",
        "/mobile_base/commands/velocity": "geometry_msgs/msg/Twist",
        "/mobile_base/commands/sound": "kobuki_msgs/msg/Sound",
        "/mobile_base/commands/reset_odometry": "std_msgs/msg/Empty",
        "/tf": "tf2_msgs/msg/TFMessage",
        "/franklin/ticks": "std_msgs/msg/String",
        "/franklin/run": "std_msgs/msg/String"}
    assert md5["/mobile_base/events/bumper"] == "ffe360cd50f14f9251d9844083e72ac5"
    assert md5["/mobile_base/events/button"] == BUTTON_EVENT_MD5
    assert counts["/mobile_base/commands/velocity"] == len(result.sim.commands)
    assert counts["/franklin/ticks"] == result.outcome.ticks
    assert counts["/camera/color/image_raw/compressed"] > 50
    assert counts["/camera/color/camera_info"] == counts["/camera/color/image_raw/compressed"]
    assert counts["/camera/depth_registered/camera_info"] == \
        counts["/camera/depth_registered/image_raw/compressedDepth"] > 50
    assert counts["/mobile_base/events/button"] == 2  # the simulator's press and release
    assert counts["/mobile_base/commands/sound"] == 1  # the beep on parking
    assert counts["/tf"] == 1 and counts["/franklin/run"] == 2
    assert counts["/odom"] > 50


def test_the_cloud_is_rebuilt_from_its_depth_to_the_millimetre(config):
    sim = load_world(WORLD, config)
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    robot = SimulatedTurtlebot(sim, config, seed=3)
    robot.advance(0.5)
    cloud = np.asarray(robot.get_point_cloud())
    model = fit_pinhole(cloud)
    back = cloud_from_depth(depth_mm(cloud), model)
    assert np.array_equal(np.isnan(back[..., 2]), ~np.isfinite(cloud[..., 2]))
    assert np.nanmax(np.abs(back - cloud)) <= 0.0006  # half a mm of rounding, and the ray


def test_the_pinhole_fit_leaves_out_points_without_x_or_y(config):
    """A cloud whose point has a depth but no x (a driver's partial point) still gives its
    pinhole model, as the clean cloud does."""
    sim = load_world(WORLD, config)
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    robot = SimulatedTurtlebot(sim, config, seed=3)
    robot.advance(0.5)
    cloud = np.array(robot.get_point_cloud())
    clean = fit_pinhole(cloud)
    cloud[::4, ::4, 0][5:40] = np.nan
    assert np.allclose(fit_pinhole(cloud), clean, atol=0.01)


@pytest.mark.slow  # a whole recorded mission, replayed
def test_a_replay_of_an_exact_colour_bag_decides_and_detects_as_the_run(png_bag, tmp_path,
                                                                        config):
    bag, _ = png_bag
    log = tmp_path / "ticks.jsonl"
    replay(bag, tmp_path / "replay.gif", config, every=20, log_path=log)
    live, again = ticks(bag.parent / "ticks.jsonl"), ticks(log)
    assert len(again) == len(live)
    placed = 0
    for a, b in zip(live, again, strict=True):
        assert a["status"] == b["status"], f"tick {a['tick']}: the replay decided otherwise"
        da, db = a["blackboard"].get("detections"), b["blackboard"].get("detections")
        assert (da is None) == (db is None)
        if not da:
            continue
        assert da["garage"] == db["garage"]
        for kind in ("pillars", "obstacles"):
            assert len(da[kind]) == len(db[kind])
            for p, q in zip(da[kind], db[kind], strict=True):
                assert ("x" in p) == ("x" in q)
                if "x" in p:
                    placed += 1
                    assert abs(p["x"] - q["x"]) <= 0.002 and abs(p["y"] - q["y"]) <= 0.002
    assert placed > 50


@pytest.mark.slow  # a whole recorded mission, replayed
def test_a_replay_of_a_jpeg_bag_decides_as_the_run_and_opens_on_a_camera_frame(
        jpeg_bag, tmp_path, config):
    bag, _ = jpeg_bag
    log = tmp_path / "ticks.jsonl"
    result = replay(bag, tmp_path / "replay.gif", config, every=10, log_path=log)
    live, again = ticks(bag.parent / "ticks.jsonl"), ticks(log)
    assert [t["status"] for t in again] == [t["status"] for t in live]
    assert result.outcome.status == "success"
    with PILImage.open(tmp_path / "replay.gif") as gif:
        first = np.asarray(gif.convert("RGB"))
    camera = first[: first.shape[0] * 3 // 4, : first.shape[1] // 2]
    assert camera.mean() > 40 and camera.std() > 10  # the arena, not a black panel


def lab_bag(path, config, seconds: float = 3.0):
    """What `rosbag record` gives on the lab robot: raw bgr8 images, the organised cloud,
    odometry and the button, under the lab's topic names, at the robot's ROS time."""
    from franklin_bt.robot.bag_types import header, msg
    from franklin_bt.robot.ros_messages import cloud_message
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    store = typestore()
    sim = SimulatedTurtlebot(load_world(WORLD, config), config, seed=5)
    epoch = 1_765_000_000.0  # ROS time on the lab robot: seconds since 1970
    frames = []
    sim.advance(0.3)  # the first cloud has arrived
    with Writer(path) as writer:
        topics = {
            "image": writer.add_connection("/camera/color/image_raw", "sensor_msgs/msg/Image",
                                           typestore=store),
            "cloud": writer.add_connection("/camera/depth_registered/points",
                                           "sensor_msgs/msg/PointCloud2", typestore=store),
            "odom": writer.add_connection("/odom", "nav_msgs/msg/Odometry", typestore=store)}
        for k in range(int(seconds * 10)):
            sim.advance(0.1)
            t = epoch + sim.time
            bgr, cloud = np.asarray(sim.get_rgb_image()), np.asarray(sim.get_point_cloud())
            frames.append((bgr, cloud))
            image = msg("sensor_msgs/msg/Image", header=header(t, k, "camera"), height=480,
                        width=640, encoding="bgr8", is_bigendian=0, step=1920,
                        data=np.frombuffer(bgr.tobytes(), np.uint8))
            ours = cloud_message(cloud, t, k)
            points = msg("sensor_msgs/msg/PointCloud2", header=header(t, k, "camera"),
                         height=ours.height, width=ours.width,
                         fields=[msg("sensor_msgs/msg/PointField", name=f.name,
                                     offset=f.offset, datatype=f.datatype, count=1)
                                 for f in ours.fields],
                         is_bigendian=False, point_step=ours.point_step, row_step=ours.row_step,
                         data=np.frombuffer(ours.data, np.uint8), is_dense=False)
            x, y, yaw = sim.get_odometry()
            odom = msg("nav_msgs/msg/Odometry", header=header(t, k, "odom"),
                       child_frame_id="base_footprint",
                       pose=msg("geometry_msgs/msg/PoseWithCovariance", pose=msg(
                           "geometry_msgs/msg/Pose",
                           position=msg("geometry_msgs/msg/Point", x=x, y=y, z=0.0),
                           orientation=msg("geometry_msgs/msg/Quaternion", x=0.0, y=0.0,
                                           z=np.sin(yaw / 2), w=np.cos(yaw / 2))),
                           covariance=np.zeros(36)),
                       twist=msg("geometry_msgs/msg/TwistWithCovariance", twist=msg(
                           "geometry_msgs/msg/Twist",
                           linear=msg("geometry_msgs/msg/Vector3", x=0.0, y=0.0, z=0.0),
                           angular=msg("geometry_msgs/msg/Vector3", x=0.0, y=0.0, z=0.0)),
                           covariance=np.zeros(36)))
            for key, message in (("image", image), ("cloud", points), ("odom", odom)):
                writer.write(topics[key], round(t * 1e9),
                             store.serialize_ros1(message, message.__msgtype__))
    return frames


def test_a_bag_from_rosbag_record_on_the_lab_robot_replays(tmp_path, config):
    from franklin_bt.robot.bag_replay import BagRecording
    from franklin_bt.robot.replay import ReplayTurtlebot

    path = tmp_path / "lab.bag"
    frames = lab_bag(path, config)
    robot = ReplayTurtlebot(BagRecording(path, config))
    robot.clock.sleep(1.0)  # ten frames in
    image, cloud = robot.get_rgb_image(), robot.get_point_cloud()
    index = robot.get_rgb_stamp().seq
    assert np.array_equal(image, frames[index][0])  # raw frames come back exactly
    assert np.array_equal(np.nan_to_num(cloud), np.nan_to_num(frames[index][1]))
    with pytest.raises(InputError, match="--tree"):
        replay(path, tmp_path / "r.gif", config)
    result = replay(path, tmp_path / "r.gif", config, tree="park_visible", every=5)
    assert result.outcome.ticks >= 25 and result.pictures >= 5


def test_a_bag_without_the_expected_topics_names_them(tmp_path, config):
    path = tmp_path / "odd.bag"
    with Writer(path) as writer:
        writer.add_connection("/chatter", "std_msgs/msg/String", typestore=typestore())
    with pytest.raises(InputError, match=r"/camera/color/image_raw/compressed"):
        replay(path, tmp_path / "r.gif", config, tree="park_visible")
    (tmp_path / "junk.bag").write_bytes(b"not a bag at all")
    with pytest.raises(InputError, match="not a ROS 1 bag"):
        replay(tmp_path / "junk.bag", tmp_path / "r.gif", config, tree="park_visible")


def test_recording_to_an_existing_bag_is_refused_before_anything_runs(tmp_path, config):
    bag = tmp_path / "old.bag"
    bag.write_bytes(b"")
    with pytest.raises(InputError, match=r"new \.bag"):
        run_simulated(resolve_tree("park_visible"), WORLD, config, record_dir=bag)
    assert bag.read_bytes() == b""


def test_a_colour_format_other_than_jpeg_or_png_is_refused(tmp_path):
    overrides = tmp_path / "webp.yaml"
    overrides.write_text("bag:\n  colour_format: webp\n")
    with pytest.raises(InputError, match=r"bag\.colour_format: expected jpeg or png"):
        run_simulated(resolve_tree("park_visible"), WORLD, load_config(overrides),
                      record_dir=tmp_path / "run.bag")
    assert not (tmp_path / "run.bag").exists()
