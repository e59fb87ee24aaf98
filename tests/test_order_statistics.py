"""The fast median and percentiles give numpy's numbers to the last bit: perception's
placements, and so every suite's runs, rest on them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.order_statistics import column_medians, median, percentiles


def _same(a: float, b: float) -> bool:
    return a == b or (math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize("seed", range(3))
def test_median_and_percentiles_equal_numpys_on_any_length_with_ties_and_nans(seed):
    rng = np.random.default_rng(seed)
    for trial in range(1500):
        n = int(rng.integers(1, 12)) if trial % 2 else int(rng.integers(12, 1200))
        values = rng.normal(0.0, 2.0, n)
        if trial % 3 == 0:
            values = np.round(values, 1)  # ties
        if trial % 50 == 0:
            values[rng.integers(0, n)] = np.nan
        assert _same(median(values), float(np.median(values))), (n, trial)
        for ours, numpys in zip(percentiles(values, (5.0, 50.0, 95.0, 100.0)),
                                np.percentile(values, (5.0, 50.0, 95.0, 100.0)), strict=True):
            assert _same(ours, float(numpys)), (n, trial)
        points = values.reshape(-1, 1) * [1.0, -0.5]
        np.testing.assert_array_equal(column_medians(points), np.median(points, axis=0))


def test_the_values_are_left_as_they_were():
    values = np.array([3.0, 1.0, 2.0, 5.0])
    median(values)
    percentiles(values, (5.0, 95.0))
    assert values.tolist() == [3.0, 1.0, 2.0, 5.0]
