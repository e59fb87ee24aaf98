"""The median and percentiles of numpy's own definitions, to the last bit, without its
per-call machinery.

Perception takes a few dozen medians of a frame, each of a few hundred points, and
`np.median` spends 40 us a call on dispatch, checks and a general `mean`; the order
statistics themselves cost a few. These take the same ranks with one `np.partition` and
do numpy's arithmetic on them: the mean of the two middle values, and the linear
interpolation of `np.percentile`'s default method (Hyndman and Fan's 7th). A NaN among
the values gives NaN, as in numpy. For 1-D float64 arrays, as perception's are. `ranked`
is the cheaper statistic by nearest rank, for where no interpolation is wanted.
"""

from __future__ import annotations

import math

import numpy as np


def median(values: np.ndarray) -> float:
    """`np.median(values)` of a 1-D float64 array."""
    n = len(values)
    if n == 0:
        return float(np.median(values))  # numpy's own warning and NaN
    half = n // 2
    part = np.partition(values, [half - 1, half, -1] if n % 2 == 0 else [half, -1])
    if math.isnan(part[-1]):
        return math.nan
    return float(part[half] if n % 2 else (part[half - 1] + part[half]) / 2)


def column_medians(points: np.ndarray) -> np.ndarray:
    """`np.median(points, axis=0)` of a 2-D float64 array."""
    return np.array([median(points[:, k]) for k in range(points.shape[1])])


def percentiles(values: np.ndarray, q: tuple[float, ...]) -> tuple[float, ...]:
    """`np.percentile(values, q)` of a 1-D float64 array, linear interpolation, each q in
    [0, 100]."""
    n = len(values)
    if n == 0:
        return tuple(float(v) for v in np.percentile(values, q))
    spots = []
    for percent in q:
        virtual = (n - 1) * (percent / 100)
        top = virtual >= n - 1  # numpy takes the last value from both sides there
        below = -1 if top else int(math.floor(virtual))
        spots.append((virtual, below, -1 if top else below + 1))
    ranks = sorted({r % n for _, below, above in spots for r in (0, -1, below, above)})
    part = np.partition(values, ranks)
    if math.isnan(part[-1]):
        return tuple(math.nan for _ in q)
    out = []
    for virtual, below, above in spots:
        a, b = part[below], part[above]
        gamma = virtual - below  # numpy's, from the bounded index (-1 above the top)
        step = b - a
        out.append(float(b - step * (1 - gamma) if gamma >= 0.5 else a + step * gamma))
    return tuple(out)


def ranked(values: np.ndarray, q: tuple[float, ...]) -> np.ndarray:
    """The values at these percentiles by rank (the nearest, no interpolation): one partial
    sort, far cheaper than `np.percentile` on a blob's thousand points."""
    ranks = np.rint(np.asarray(q) / 100.0 * (len(values) - 1)).astype(np.intp)
    return np.partition(values, ranks)[ranks]
