"""A*: optimal against a Dijkstra reference, a clear result when there is no path."""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
import pytest

from franklin_bt.skills.planning import (
    ADMISSIBLE,
    HEURISTICS,
    astar_cells,
    path_cost,
    plan_on_grid,
    proximity_penalty,
    shortcut,
)


def dijkstra_cost(free: np.ndarray, start, goal) -> float:
    """Textbook Dijkstra on the same 8-connected grid, written independently."""
    h, w = free.shape
    dist = {start: 0.0}
    queue = [(0.0, start)]
    while queue:
        d, (i, j) = heapq.heappop(queue)
        if (i, j) == goal:
            return d
        if d > dist[(i, j)]:
            continue
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                a, b = i + di, j + dj
                if (di or dj) and 0 <= a < h and 0 <= b < w and free[a, b]:
                    nd = d + (math.sqrt(2) if di and dj else 1.0)
                    if nd < dist.get((a, b), math.inf):
                        dist[(a, b)] = nd
                        heapq.heappush(queue, (nd, (a, b)))
    return math.inf


def valid_path(free, cells, start, goal) -> bool:
    steps = np.abs(np.diff(cells, axis=0))
    return (tuple(cells[0]) == start and tuple(cells[-1]) == goal
            and bool(np.all(free[cells[:, 0], cells[:, 1]])) and bool(np.all(steps.max(1) == 1)))


@pytest.mark.parametrize("heuristic", ADMISSIBLE)
def test_costs_equal_dijkstra_on_random_grids(heuristic):
    rng = np.random.default_rng(42)
    for _ in range(60):
        free = rng.random((25, 35)) > 0.3
        start, goal = (0, 0), (24, 34)
        free[start] = free[goal] = True
        cells, reason = plan_on_grid(free, start, goal, heuristic)
        reference = dijkstra_cost(free, start, goal)
        if math.isinf(reference):
            assert cells is None and reason == "no path"
        else:
            assert valid_path(free, cells, start, goal)
            assert path_cost(cells) == pytest.approx(reference, abs=1e-9)


def test_manhattan_finds_a_valid_if_longer_path():
    rng = np.random.default_rng(3)
    free = rng.random((30, 30)) > 0.25
    free[0, 0] = free[29, 29] = True
    cells, _ = plan_on_grid(free, (0, 0), (29, 29), "manhattan")
    if cells is not None:
        assert valid_path(free, cells, (0, 0), (29, 29))
        assert path_cost(cells) >= dijkstra_cost(free, (0, 0), (29, 29)) - 1e-9


def test_diagonals_cost_sqrt_two():
    free = np.ones((11, 11), bool)
    cells, _ = plan_on_grid(free, (0, 0), (10, 10))
    assert path_cost(cells) == pytest.approx(10 * math.sqrt(2))
    assert len(cells) == 11


def test_no_path_is_a_result_not_an_exception():
    free = np.ones((20, 20), bool)
    free[:, 10] = False
    assert plan_on_grid(free, (5, 2), (5, 15)) == (None, "no path")
    assert plan_on_grid(free, (5, 10), (5, 15)) == (None, "start blocked")
    assert plan_on_grid(free, (5, 2), (5, 10)) == (None, "goal blocked")
    assert plan_on_grid(free, (5, 2), (50, 10)) == (None, "goal outside the map")
    with pytest.raises(ValueError, match="heuristic"):
        plan_on_grid(free, (5, 2), (5, 3), "straight-line")


def test_start_equals_goal():
    cells, _ = plan_on_grid(np.ones((5, 5), bool), (2, 2), (2, 2))
    assert cells.tolist() == [[2, 2]]


def test_compiled_and_reference_agree():
    rng = np.random.default_rng(9)
    free = rng.random((40, 40)) > 0.3
    free[0, 0] = free[39, 39] = True
    penalty = rng.random((40, 40))
    a = astar_cells(free, penalty, 0, 0, 39, 39, HEURISTICS["euclidean"])
    b = astar_cells.py_func(free, penalty, 0, 0, 39, 39, HEURISTICS["euclidean"])
    assert np.array_equal(a, b)
    assert path_cost(a) == pytest.approx(path_cost(b))


def line_is_clear(free, penalty, a, b, limit) -> bool:
    """Every cell on the straight segment a-b, sampled at half-cell steps, is free and has
    a penalty of at most `limit`: the string-pulling's rule, in numpy."""
    n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1])) * 2) + 1
    i = np.round(np.linspace(a[0], b[0], n + 1)).astype(np.int64)
    j = np.round(np.linspace(a[1], b[1], n + 1)).astype(np.int64)
    return bool(np.all(free[i, j]) and np.max(penalty[i, j]) <= limit + 1e-9)


def pulled_by_line_checks(cells, free, penalty):
    """String-pulling written out with line_is_clear, the compiled one's definition."""
    kept, anchor = [cells[0]], 0
    limit = max(penalty[tuple(cells[0])], penalty[tuple(cells[1])])
    for k in range(2, len(cells)):
        limit = max(limit, penalty[tuple(cells[k])])
        if not line_is_clear(free, penalty, cells[anchor], cells[k], limit):
            anchor = k - 1
            kept.append(cells[anchor])
            limit = max(penalty[tuple(cells[k - 1])], penalty[tuple(cells[k])])
    kept.append(cells[-1])
    return np.array(kept)


def test_string_pulling_never_comes_nearer_to_obstacles_than_astar():
    """The berth A* chose is kept: every straightened segment's highest penalty is at most
    that of the cells it replaces (the obstacles are random blocks on a 60 x 60 grid); the
    compiled string-pulling keeps exactly the cells its line-by-line definition keeps."""
    rng = np.random.default_rng(5)
    for _ in range(20):
        free = np.ones((60, 60), bool)
        for i, j in rng.integers(5, 55, size=(8, 2)):
            free[i - 3:i + 3, j - 3:j + 3] = False
        free[0, 0] = free[59, 59] = True
        penalty = proximity_penalty(free, 0.01, 0.08, 2.0)
        cells, _ = plan_on_grid(free, (0, 0), (59, 59), "euclidean", penalty)
        if cells is None:
            continue
        kept = shortcut(cells, free, penalty)
        assert np.array_equal(kept, pulled_by_line_checks(cells, free, penalty))
        index = {tuple(c): k for k, c in enumerate(cells)}
        for a, b in itertools.pairwise(kept):
            replaced = cells[index[tuple(a)]:index[tuple(b)] + 1]
            limit = penalty[replaced[:, 0], replaced[:, 1]].max()
            assert line_is_clear(free, penalty, a, b, limit)


def test_proximity_penalty_falls_from_the_edge_to_zero_at_comfort():
    free = np.ones((1, 40), bool)
    free[0, 0] = False
    penalty = proximity_penalty(free, 0.01, 0.1, 2.0)
    assert penalty[0, 1] == pytest.approx(2.0 * (1 - 0.01 / 0.1), abs=0.05)
    assert penalty[0, 6] == pytest.approx(2.0 * (1 - 0.06 / 0.1), abs=0.05)
    assert np.all(penalty[0, 11:] == 0.0)
    assert np.all(proximity_penalty(free, 0.01, 0.0, 2.0) == 0.0)
