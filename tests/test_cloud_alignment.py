"""The carried cloud's pinholes: which are filled, and from what."""

from __future__ import annotations

import numpy as np

from franklin_bt.skills.cloud_alignment import _fill_pinholes

GAP = np.float32(0.05)  # m, as perception.carry_fill_gap


def _filled(depth: list[list[float]]) -> np.ndarray:
    """The z plane after filling a cloud whose x and y are 10 x its z (so a copied point
    shows where it came from)."""
    z = np.array(depth, dtype=np.float32)
    planes = np.stack((10 * z, 10 * z, z))
    holes = np.flatnonzero(np.isnan(z))
    _fill_pinholes(planes, GAP, holes)
    assert np.array_equal(planes[0], 10 * planes[2], equal_nan=True)  # whole points copied
    return planes[2]


def test_a_pinhole_on_one_surface_takes_the_nearer_neighbour():
    nan = np.nan
    z = _filled([[1.0, 1.0, 1.0, 1.0, 1.0],
                 [1.0, 1.02, nan, 1.0, 1.0],
                 [1.0, 1.0, 1.0, 1.0, 1.0]])
    assert z[1, 2] == np.float32(1.0)  # left 1.02, right 1.0: the nearer


def test_a_gap_between_two_surfaces_stays_empty():
    nan = np.nan
    z = _filled([[1.0, 1.0, 3.0, 1.0, 1.0],
                 [1.0, 1.0, nan, 2.0, 1.0],
                 [1.0, 1.0, 1.0, 1.0, 1.0]])
    assert np.isnan(z[1, 2])  # 1.0 beside 2.0, 3.0 above 1.0: neither pair is one surface


def test_each_hole_is_judged_from_the_cloud_as_carried_not_from_fills():
    """The hole below a filled one sees a hole above it, not the fill."""
    nan = np.nan
    z = _filled([[1.0, 1.0, 1.0, 1.0, 1.0],
                 [1.0, 1.0, nan, 1.0, 1.0],   # filled from left and right
                 [1.0, nan, nan, nan, 1.0],   # the middle: above was a hole, below 1.0
                 [1.0, 1.0, 1.0, 1.0, 1.0],
                 [1.0, 1.0, 1.0, 1.0, 1.0]])
    assert z[1, 2] == np.float32(1.0)
    assert np.isnan(z[2, 2])
    assert z[2, 1] == np.float32(1.0) and z[2, 3] == np.float32(1.0)  # above and below


def _two_points_on_one_pixel(z_top: float, z_bottom: float) -> tuple[np.ndarray, np.ndarray]:
    """A cloud with one point in a top row and one in a bottom row, placed so that after
    the motion both land on one pixel (x 1 mm apart, to tell them apart); returns the
    carried cloud and the two points as carried."""
    from franklin_bt.core.camera_model import CameraModel
    from franklin_bt.core.config import load_config
    from franklin_bt.core.geometry import Pose2D
    from franklin_bt.skills.cloud_alignment import _optical_motion, carried_to

    camera = CameraModel.from_config(load_config(), None)
    motion = Pose2D(0.05, 0.01, 0.1)
    rotation, translation = (m.astype(np.float64) for m in _optical_motion(camera, motion))
    after = np.array([[0.200, 0.100, z_top], [0.2005, 0.100, z_bottom]])
    after[1, :2] *= z_bottom / z_top  # the same ray, so the same pixel
    before = (after - translation) @ rotation  # R^T (p - t), row by row
    cloud = np.full((camera.height, camera.width, 3), np.nan, dtype=np.float32)
    cloud[10, 20], cloud[camera.height - 10, 30] = before
    return carried_to(cloud, camera, motion, 0.05), after


def test_two_points_on_one_pixel_from_both_halves_keep_the_nearer_the_upper_when_level():
    """The rows are carried in two halves at once; the result is one pass's in row order:
    the nearest point wins a pixel, the first carried where two are equally near."""
    for z_top, z_bottom, winner in ((2.0, 2.0, 0), (2.0, 1.5, 1), (1.5, 2.0, 0)):
        carried, after = _two_points_on_one_pixel(z_top, z_bottom)
        kept = carried[np.isfinite(carried[..., 2])]
        assert len(kept) == 1, (z_top, z_bottom)
        np.testing.assert_allclose(kept[0], after[winner], atol=1e-5)
