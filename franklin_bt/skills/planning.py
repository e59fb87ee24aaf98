"""A* on the 8-connected occupancy grid: straight steps cost 1, diagonals sqrt(2), each
times one plus the cell's proximity penalty (Nav2's inflation cost): near obstacles a step
costs more, so where there is room the path keeps away from them instead of grazing the
keep-out margin, and where there is not it still squeezes through.

One readable implementation, compiled by numba; `astar_cells.py_func` is the same code run
as plain Python with heapq, which the benchmark uses as the reference. With the
euclidean, chebyshev, octile or no heuristic the path is optimal; manhattan overestimates
diagonal moves and trades optimality for speed.
"""

from __future__ import annotations

import heapq
import itertools
import math
from dataclasses import dataclass

import cv2
import numpy as np

from franklin_bt.core.lazy_jit import array, compiled

HEURISTICS = {"none": 0, "euclidean": 1, "manhattan": 2, "chebyshev": 3, "octile": 4}
ADMISSIBLE = ("none", "euclidean", "chebyshev", "octile")
_SQRT2 = math.sqrt(2.0)


@compiled(cache=True)
def _heuristic(kind: int, di: int, dj: int) -> float:
    di, dj = abs(di), abs(dj)
    if kind == 1:
        return math.sqrt(di * di + dj * dj)
    if kind == 2:
        return float(di + dj)
    if kind == 3:
        return float(max(di, dj))
    if kind == 4:
        return (_SQRT2 - 1.0) * min(di, dj) + max(di, dj)
    return 0.0


@compiled(cache=True, warm=[(array("bool", 2), array("float64", 2), *["int64"] * 5)])
def astar_cells(free: np.ndarray, penalty: np.ndarray, start_i: int, start_j: int,
                goal_i: int, goal_j: int, heuristic: int) -> np.ndarray:
    """Cells (k, 2) from start to goal through free cells; an empty array when none.
    Entering a cell costs the step's length times 1 + its `penalty` (>= 0), so the
    heuristics keep their admissibility."""
    h, w = free.shape
    cost = np.full(h * w, np.inf)
    parent = np.full(h * w, -1, dtype=np.int64)
    closed = np.zeros(h * w, dtype=np.bool_)
    start, goal = start_i * w + start_j, goal_i * w + goal_j
    cost[start] = 0.0
    frontier = [(_heuristic(heuristic, goal_i - start_i, goal_j - start_j), start)]
    steps_i = (-1, -1, -1, 0, 0, 1, 1, 1)
    steps_j = (-1, 0, 1, -1, 1, -1, 0, 1)
    while frontier:
        _, cell = heapq.heappop(frontier)
        if closed[cell]:
            continue
        if cell == goal:
            break
        closed[cell] = True
        ci, cj = cell // w, cell % w
        for k in range(8):
            ni, nj = ci + steps_i[k], cj + steps_j[k]
            if ni < 0 or nj < 0 or ni >= h or nj >= w or not free[ni, nj]:
                continue
            nxt = ni * w + nj
            if closed[nxt]:
                continue
            step = _SQRT2 if steps_i[k] != 0 and steps_j[k] != 0 else 1.0
            new_cost = cost[cell] + step * (1.0 + penalty[ni, nj])
            if new_cost < cost[nxt]:
                cost[nxt] = new_cost
                parent[nxt] = cell
                priority = new_cost + _heuristic(heuristic, goal_i - ni, goal_j - nj)
                heapq.heappush(frontier, (priority, nxt))
    if parent[goal] < 0 and goal != start:
        return np.empty((0, 2), dtype=np.int64)
    count = 1
    cell = goal
    while cell != start:
        cell = parent[cell]
        count += 1
    path = np.empty((count, 2), dtype=np.int64)
    cell = goal
    for k in range(count - 1, -1, -1):
        path[k, 0], path[k, 1] = cell // w, cell % w
        if k > 0:
            cell = parent[cell]
    return path


def path_cost(cells: np.ndarray) -> float:
    """Length of a cell path in cells (the planner's step costs without penalties)."""
    if len(cells) < 2:
        return 0.0
    steps = np.abs(np.diff(cells, axis=0)).sum(axis=1)
    return float(np.sum(np.where(steps == 2, _SQRT2, 1.0)))


@dataclass(frozen=True)
class PlanResult:
    """A path in world coordinates, or why there is none."""

    path: np.ndarray | None  # (k, 2) metres, start first
    reason: str = ""  # "" when found, else "start blocked", "goal blocked", "no path"

    @property
    def found(self) -> bool:
        return self.path is not None


def proximity_penalty(free: np.ndarray, resolution: float, comfort: float,
                      weight: float) -> np.ndarray:
    """Per cell, `weight` at the edge of blocked space falling linearly to 0 at `comfort`
    metres from it; all zeros when either is 0."""
    if comfort <= 0.0 or weight <= 0.0:
        return np.zeros(free.shape)
    clearance = cv2.distanceTransform(free.astype(np.uint8), cv2.DIST_L2, 5) * resolution
    return weight * np.clip(1.0 - clearance / comfort, 0.0, 1.0)


def plan_on_grid(free: np.ndarray, start: tuple[int, int], goal: tuple[int, int],
                 heuristic: str = "euclidean", penalty: np.ndarray | None = None
                 ) -> tuple[np.ndarray | None, str]:
    """Cell path or None with the reason; never raises for an unreachable goal."""
    if heuristic not in HEURISTICS:
        raise ValueError(f"heuristic must be one of {', '.join(HEURISTICS)}, got {heuristic!r}")
    h, w = free.shape
    for name, (i, j) in (("start", start), ("goal", goal)):
        if not (0 <= i < h and 0 <= j < w):
            return None, f"{name} outside the map"
        if not free[i, j]:
            return None, f"{name} blocked"
    if penalty is None:
        penalty = np.zeros(free.shape)
    cells = astar_cells(np.ascontiguousarray(free, dtype=np.bool_),
                        np.ascontiguousarray(penalty, dtype=np.float64), start[0], start[1],
                        goal[0], goal[1], HEURISTICS[heuristic])
    if len(cells) == 0:
        return None, "no path"
    return cells, ""


def shortcut(cells: np.ndarray, free: np.ndarray, penalty: np.ndarray) -> np.ndarray:
    """String-pulling: keep a cell only where the straight line from the last kept one to
    the next would leave free space or come nearer to obstacles (a higher penalty) than
    the cells it replaces. Removes the 8-connected grid's zig-zags and keeps the berth
    that A* chose."""
    if len(cells) <= 2:
        return cells
    return cells[_pulled(np.ascontiguousarray(cells, dtype=np.int64),
                         np.ascontiguousarray(free, dtype=np.bool_),
                         np.ascontiguousarray(penalty, dtype=np.float64))]


@compiled(cache=True, warm=[(array("int64", 2), array("bool", 2), array("float64", 2))])
def _pulled(cells, free, penalty):  # pragma: no cover - compiled
    """The indices of the cells `shortcut` keeps, in order."""
    kept = np.empty(len(cells), np.int64)
    kept[0], count, anchor = 0, 1, 0
    limit = max(penalty[cells[0, 0], cells[0, 1]], penalty[cells[1, 0], cells[1, 1]])
    for k in range(2, len(cells)):
        limit = max(limit, penalty[cells[k, 0], cells[k, 1]])
        if not _clear(free, penalty, cells[anchor, 0], cells[anchor, 1], cells[k, 0],
                      cells[k, 1], limit):
            anchor = k - 1
            kept[count] = anchor
            count += 1
            limit = max(penalty[cells[k - 1, 0], cells[k - 1, 1]],
                        penalty[cells[k, 0], cells[k, 1]])
    kept[count] = len(cells) - 1
    return kept[:count + 1]


@compiled(cache=True)
def _clear(free, penalty, a0, a1, b0, b1, limit):  # pragma: no cover - compiled
    """Every cell on the straight segment from cell (a0, a1) to (b0, b1) is free and has a
    penalty of at most `limit`. The segment is sampled at half-cell steps with numpy's own
    arithmetic, as `np.round(np.linspace(a, b, n + 1))` would: i * step + start, the last
    point the end itself, rounded half to even."""
    n = int(max(abs(b0 - a0), abs(b1 - a1)) * 2) + 1
    step0, step1 = (b0 - a0) / n, (b1 - a1) / n
    for s in range(n + 1):
        y0, y1 = (s * step0 + a0, s * step1 + a1) if s < n else (float(b0), float(b1))
        i, j = int(np.rint(y0)), int(np.rint(y1))
        if not free[i, j] or penalty[i, j] > limit + 1e-9:
            return False
    return True


def densify(points: np.ndarray, spacing: float) -> np.ndarray:
    """Points every `spacing` along a polyline (the follower counts path points)."""
    out = [points[:1]]
    for a, b in itertools.pairwise(points):
        n = max(1, int(np.ceil(np.hypot(*(b - a)) / spacing)))
        out.append(a + (b - a) * np.arange(1, n + 1)[:, None] / n)
    return np.concatenate(out)


def plan(grid, start: tuple[float, float], goal: tuple[float, float],
         heuristic: str = "euclidean", smooth: bool = True, comfort: float = 0.0,
         proximity_cost: float = 0.0) -> PlanResult:
    """A path between two world points over a `mapping.Grid`, in world coordinates, one
    point per cell step; `smooth` straightens it where free space allows. Cells nearer
    than `comfort` metres to blocked space cost up to 1 + `proximity_cost` times more."""
    penalty = proximity_penalty(grid.free, grid.resolution, comfort, proximity_cost)
    cells, reason = plan_on_grid(grid.free, grid.cell(*start), grid.cell(*goal), heuristic,
                                 penalty)
    if cells is None:
        return PlanResult(None, reason)
    if smooth:
        return PlanResult(densify(grid.points(shortcut(cells, grid.free, penalty)),
                                  grid.resolution))
    return PlanResult(grid.points(cells))
