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
