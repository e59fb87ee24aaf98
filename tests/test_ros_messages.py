"""The adapter's numpy reading of the lab robot's messages against the library's own
point-by-point reading, for every layout the driver may send."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.robot import ros_messages as ros


def random_cloud(shape, seed=0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    cloud = rng.uniform(-3.0, 3.0, (*shape, 3)).astype(np.float32)
    cloud[rng.random(shape) < 0.2] = np.nan  # holes, kept where they are
    return cloud


def one_by_one(msg, shape) -> np.ndarray:
    return np.array(ros.read_points_one_by_one(msg), dtype=np.float32).reshape(*shape, 3)


@pytest.mark.parametrize("shape", ros.CLOUD_SHAPES)
def test_numpy_reading_equals_the_librarys_point_by_point_reading(shape):
    cloud = random_cloud(shape)
    msg = ros.cloud_message(cloud, 12.5, 7)
    read = ros.cloud_array(msg)
    assert read.shape == (*shape, 3) and read.dtype == np.float32
    np.testing.assert_array_equal(read, one_by_one(msg, shape))
    np.testing.assert_array_equal(read, cloud)
    assert not read.flags.writeable
    assert np.shares_memory(read, np.frombuffer(msg.data, np.uint8))  # read in place


def test_float32_points_with_other_fields_first_and_padded_rows_are_read_in_place():
    h, w = ros.CLOUD_SHAPES[1]
    cloud = random_cloud((h, w), seed=3)
    # an intensity, then x, y, z, then an rgb: 20 bytes a point, 12 bytes of padding a row
    words = np.zeros((h, w * 5 + 3), np.float32)
    words[:, :w * 5].reshape(h, w, 5)[..., 1:4] = cloud
    fields = [ros.PointField("intensity", 0, ros.FLOAT32),
              *(ros.PointField(name, 4 + 4 * k, ros.FLOAT32) for k, name in enumerate("xyz")),
              ros.PointField("rgb", 16, ros.FLOAT32)]
    msg = ros.PointCloud2(ros.header(1.0, 1, "cam"), h, w, fields, False, 20, w * 20 + 12,
                          words.tobytes())
    read = ros.cloud_array(msg)
    np.testing.assert_array_equal(read, cloud)
    np.testing.assert_array_equal(read, one_by_one(msg, (h, w)))
    assert np.shares_memory(read, np.frombuffer(msg.data, np.uint8))
    assert not read.flags.writeable


def test_padded_rows_big_endian_float64_and_unorganised_clouds_are_read_by_their_layout():
    shape = ros.CLOUD_SHAPES[1]
    cloud = random_cloud(shape, seed=1).astype(np.float64)
    h, w = shape
    # An intensity first, then x, y, z in float64, big-endian, 40 bytes a point, 16 bytes
    # of padding a row:
    points = np.zeros((h, w * 40 + 16), np.uint8)
    for name, offset in (("x", 8), ("y", 16), ("z", 24)):
        values = cloud[..., "xyz".index(name)].astype(">f8").view(np.uint8).reshape(h, w, 8)
        points[:, :w * 40].reshape(h, w, 40)[..., offset:offset + 8] = values
    fields = [ros.PointField("intensity", 0, ros.FLOAT32),
              ros.PointField("x", 8, ros.FLOAT64), ros.PointField("y", 16, ros.FLOAT64),
              ros.PointField("z", 24, ros.FLOAT64)]
    msg = ros.PointCloud2(ros.header(1.0, 1, "cam"), h, w, fields, True, 40, w * 40 + 16,
                          points.tobytes())
    np.testing.assert_array_equal(ros.cloud_array(msg), cloud.astype(np.float32))
    np.testing.assert_array_equal(ros.cloud_array(msg), one_by_one(msg, shape))
    flat = ros.cloud_message(cloud.reshape(1, h * w, 3).astype(np.float32), 1.0, 1)
    assert ros.cloud_array(flat).shape == (h, w, 3)  # laid out in the camera's size


def test_a_cloud_without_xyz_or_too_short_says_what_is_wrong():
    msg = ros.cloud_message(random_cloud((4, 5)), 0.0, 0)
    msg.fields = [f for f in msg.fields if f.name != "y"]
    with pytest.raises(ValueError, match="no field y"):
        ros.cloud_array(msg)
    msg = ros.cloud_message(random_cloud((4, 5)), 0.0, 0)
    msg.data = msg.data[:-1]
    with pytest.raises(ValueError, match="does not hold 4 rows"):
        ros.cloud_array(msg)


@pytest.mark.parametrize("encoding", ["bgr8", "rgb8", "bgra8", "rgba8"])
def test_colour_images_are_read_as_bgr_whatever_their_encoding(encoding):
    rng = np.random.default_rng(2)
    bgr = rng.integers(0, 256, (6, 5, 3), dtype=np.uint8)
    pixels = {"bgr8": bgr, "rgb8": bgr[..., ::-1],
              "bgra8": np.dstack((bgr, np.full((6, 5), 255, np.uint8))),
              "rgba8": np.dstack((bgr[..., ::-1], np.full((6, 5), 255, np.uint8)))}[encoding]
    channels = pixels.shape[2]
    rows = np.zeros((6, 5 * channels + 4), np.uint8)  # a step longer than the row
    rows[:, :5 * channels] = pixels.reshape(6, -1)
    msg = ros.Image(ros.header(0.0, 0, "cam"), 6, 5, encoding, 0, 5 * channels + 4,
                    rows.tobytes())
    np.testing.assert_array_equal(ros.image_array(msg), bgr)
    with pytest.raises(ValueError, match="encoding 'yuv422'"):
        ros.image_array(ros.Image(msg.header, 6, 5, "yuv422", 0, 10, b""))


def test_stamps_and_headings_come_from_the_header_and_the_quaternion():
    msg = ros.odometry_message(1.0, 2.0, math.radians(-135.0), 1_700_000_012.25, 42)
    stamp = ros.stamp_of(msg)
    assert stamp.seq == 42 and stamp.time == pytest.approx(1_700_000_012.25, abs=1e-6)
    assert math.degrees(ros.yaw_of(msg.pose.pose.orientation)) == pytest.approx(-135.0)
    assert ros.stamp_of(object()) is None
