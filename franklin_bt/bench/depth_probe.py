"""`franklin perf depth`: the simulated D435's depth measured as a sensor test would.

A standing robot before a flat grey board at 1, 2 and 3 m, and before a thin cylinder 1 m
ahead of a board at 3 m. The figures beside each are what the published D435 figures
give (docs/depth-camera.md): spatial noise about a fitted plane against the subpixel
RMS's z^2 s / (f B); the frame-to-frame move of a 60x100 px patch's mean; the distinct
depths in it; the points between the cylinder and the board per image row; the
occlusion shadow's width beside the cylinder against f B (1/z_near - 1/z_far). Each board
region is where the renderer's truth shows the board, never what the model made.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.rendering import MATERIALS, Renderer
from franklin_bt.robot.sim.world import World

_BOARD = """version: 1
robot: {{pose: [0, 0, 0]}}
garage: {{pose: [9, 9, 0]}}
seed: {seed}
clutter:
  - {{kind: box, pose: [{x}, 0, 90], size: [6.0, 0.02, 2.0], colour: room_wall}}
"""
_CYLINDER = "obstacles:\n  - {{position: [{x}, 0], colour: blue, radius: {r}}}\n"


@dataclass
class WallFigures:
    distance_m: float
    spatial_rms_mm: float
    published_rms_mm: float  # z^2 * subpixel RMS / (f B)
    ratio: float


@dataclass
class DepthFigures:
    walls: list[WallFigures]
    patch_mean_jitter_mm: float  # std over frames of a 60x100 px patch's mean, board at 2 m
    patch_distinct_depths: int
    points_between_per_row: float
    shadow_px: float  # colour pixels, median over the rows beside the cylinder
    published_shadow_px: float  # f B (1/z_near - 1/z_far), in colour pixels
    frames: int

    def to_json(self) -> dict:
        return asdict(self)


def _world(config: Config, seed: int, board_x: float, extra: str = "") -> World:
    from franklin_bt.testing import world_from

    return world_from(_BOARD.format(seed=seed, x=board_x) + extra, config)


def _frames(world: World, config: Config, seed: int, count: int, rate: float):
    """`count` frames of a robot standing at the origin: (true depth, material, depth)."""
    renderer = Renderer(world, config, seed)
    out = []
    for i in range(count):
        frame = renderer.render(Pose2D(0.0, 0.0, 0.0), i, i / rate)
        material = frame.ground_truth_materials()
        truth = frame._shot.distance.copy()
        out.append((truth, material, np.array(frame.depth)))
    return out


def _board_window(material: np.ndarray, wall: int, rows: int, cols: int
                  ) -> tuple[slice, slice]:
    """A rows x cols window of the board nearest the image's centre, where only the board
    shows."""
    h, w = material.shape
    on_board = (material == wall).all(axis=1)
    candidates = [v for v in range(h - rows) if on_board[v:v + rows].all()]
    if not candidates:
        raise RuntimeError("the board does not fill a window of the image")
    v0 = min(candidates, key=lambda v: abs(v + rows / 2 - h / 2))
    u0 = (w - cols) // 2
    return slice(v0, v0 + rows), slice(u0, u0 + cols)


def _plane_rms(depth: np.ndarray, rows: slice, cols: slice) -> float:
    """RMS of the depth about its least-squares plane in pixel coordinates (m)."""
    patch = depth[rows, cols]
    v, u = np.mgrid[rows, cols]
    ok = np.isfinite(patch)
    a = np.column_stack((u[ok], v[ok], np.ones(ok.sum())))
    coef, *_ = np.linalg.lstsq(a, patch[ok].astype(float), rcond=None)
    return float(np.sqrt(np.mean((patch[ok] - a @ coef) ** 2)))


def measure(config: Config, seed: int = 1, frames: int = 30) -> DepthFigures:
    p = config.depth_camera
    fb = float(p.focal) * float(p.baseline)
    subpixel_rms = float(config.bench.published_subpixel_rms)
    wall = MATERIALS.index("room_wall")
    rate = float(config.camera.frame_rate)
    walls, jitter, distinct = [], 0.0, 0
    for distance in (1.0, 2.0, 3.0):
        shots = _frames(_world(config, seed, distance + 0.01), config, seed, frames, rate)
        _, material, _ = shots[0]
        rows, cols = _board_window(material, wall, 100, 200)
        rms = float(np.median([_plane_rms(depth, rows, cols) for _, _, depth in shots]))
        published = distance ** 2 * subpixel_rms / fb
        walls.append(WallFigures(distance, round(rms * 1e3, 2), round(published * 1e3, 2),
                                 round(rms / published, 2)))
        if distance == 2.0:
            rows, cols = _board_window(material, wall, 60, 100)
            means = [np.nanmean(depth[rows, cols]) for _, _, depth in shots]
            jitter = float(np.std(means)) * 1e3
            distinct = int(len(np.unique(shots[0][2][rows, cols][
                np.isfinite(shots[0][2][rows, cols])])))
    near, far, diameter = 1.0, 3.0, 0.053
    world = _world(config, seed, far + 0.01,
                   _CYLINDER.format(x=near + diameter / 2, r=diameter / 2))
    shots = _frames(world, config, seed, frames, rate)
    cylinder = MATERIALS.index("blue")
    between, shadows, rows_seen = 0, [], 0
    for truth, material, depth in shots:
        for v in range(material.shape[0]):
            row = np.flatnonzero(material[v] == cylinder)
            if not len(row) or not np.isin(material[v], (wall, cylinder)).all():
                continue  # only the rows where the board is all that stands behind it
            rows_seen += 1
            z = depth[v]
            gap = float(config.bench.depth_probe_gap)
            nearest = float(truth[v][row].min())
            between += int(np.count_nonzero((z > nearest + gap) & (z < truth[v] - gap)))
            left = row[0]
            run = 0
            while left - run - 1 >= 0 and not np.isfinite(z[left - run - 1]):
                run += 1
            shadows.append(run)
    published_shadow = float(config.camera.fx) * float(p.baseline) * (1 / (near + 0.0)
                                                                      - 1 / far)
    return DepthFigures(walls, round(jitter, 2), distinct,
                        round(between / max(rows_seen, 1), 2),
                        float(np.median(shadows)) if shadows else 0.0,
                        round(published_shadow, 1), frames)
