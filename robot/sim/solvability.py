"""Is an arena solvable? Plain geometry, by the task's rules alone.

The robot is a disc that turns in place, so it can drive from one point to another when
its centre can: the arena is solvable when the centres where the disc (radius plus a
contact margin) touches nothing form a connected region from the start to a parked pose
(the task's parked rule: the whole disc behind the pillar line, inside the garage). A
flood fill of that free space decides it. Nothing here knows the mission's strategy or
its config: no staging point, no approach line, no keep-out margins of the planner.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config, load_config
from franklin_bt.robot.sim.clutter import Solid, bodies
from franklin_bt.robot.sim.people import Stance
from franklin_bt.robot.sim.scoring import inside_garage
from franklin_bt.robot.sim.world import World
from franklin_bt.skills.mapping import connected


@dataclass(frozen=True)
class FreeSpace:
    """Cells (row i = y, column j = x) where the disc's centre touches nothing."""

    free: np.ndarray
    x0: float
    y0: float
    resolution: float

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """World coordinates of every cell centre, as two grids (x, y)."""
        return _centres(self.x0, self.y0, self.free.shape, self.resolution)

    def cell(self, x: float, y: float) -> tuple[int, int] | None:
        i, j = int((y - self.y0) // self.resolution), int((x - self.x0) // self.resolution)
        if 0 <= i < self.free.shape[0] and 0 <= j < self.free.shape[1]:
            return i, j
        return None


def _centres(x0: float, y0: float, shape: tuple[int, int],
             resolution: float) -> tuple[np.ndarray, np.ndarray]:
    ny, nx = shape
    return np.meshgrid(x0 + (np.arange(nx) + 0.5) * resolution,
                       y0 + (np.arange(ny) + 0.5) * resolution)


def _extent(world: World, reach: float) -> tuple[float, float, float, float]:
    """The area to grid: the room, or everything in the world plus room to go round."""
    if world.room is not None:
        r = world.room
        return r.centre_x - r.size_x / 2, r.centre_y - r.size_y / 2, r.size_x, r.size_y
    corners = world.garage.footprint(world.garage_pose).corners()
    xs = [world.robot_pose.x, *corners[:, 0], *(o.x for o in world.obstacles)]
    ys = [world.robot_pose.y, *corners[:, 1], *(o.y for o in world.obstacles)]
    pad = 2 * reach + 0.5  # beyond the outermost object a disc always fits round it
    return min(xs) - pad, min(ys) - pad, max(xs) - min(xs) + 2 * pad, max(ys) - min(ys) + 2 * pad


def free_space(world: World, disc_radius: float, resolution: float,
               config: Config | None = None) -> FreeSpace:
    """Where a disc of `disc_radius` may stand: clear of obstacles, garage walls, the
    clutter's bodies, the walkers who end their walk standing, and room walls. A walker
    who walks on (repeat) stands nowhere for good: the way they cross is free."""
    x0, y0, w, h = _extent(world, disc_radius)
    gx, gy = _centres(x0, y0, (math.ceil(h / resolution), math.ceil(w / resolution)),
                      resolution)
    blocked = np.zeros(gx.shape, dtype=bool)
    for ob in world.obstacles:
        blocked |= np.hypot(gx - ob.x, gy - ob.y) < ob.radius + disc_radius
    for rect in world.garage_parts().values():
        blocked |= rect.distances(gx, gy) < disc_radius
    config = config or load_config()
    for solid in [s for s, _ in bodies(world.clutter, config)] + _standing_walkers(world, config):
        if solid.shape == "cylinder":
            reach = np.hypot(gx - solid.frame.x, gy - solid.frame.y) - solid.half_x
        else:
            reach = solid.rectangle().distances(gx, gy)
        blocked |= reach < disc_radius
    if world.room is not None:
        blocked |= (gx - x0 < disc_radius) | (x0 + w - gx < disc_radius)
        blocked |= (gy - y0 < disc_radius) | (y0 + h - gy < disc_radius)
    return FreeSpace(~blocked, x0, y0, resolution)


def _standing_walkers(world: World, config: Config) -> list[Solid]:
    """The solids of every walker who stays at their path's end, standing there."""
    step = float(config.simulator.step_length)
    solids: list[Solid] = []
    for walker in world.people:
        if not walker.repeat:
            (ax, ay), (bx, by) = walker.path[-2:]
            stance = Stance(bx, by, math.atan2(by - ay, bx - ax), 0.0, False)
            solids += stance.solids(walker, step)
    return solids


def parked_cells(world: World, space: FreeSpace, disc_radius: float) -> np.ndarray:
    """Free cells where the disc lies wholly inside the garage, behind the pillar line."""
    gx, gy = space.centres()
    local = world.garage_pose.inverse_transform_points(np.column_stack((gx.ravel(),
                                                                       gy.ravel())))
    inside = inside_garage(world.garage, local[:, 0], local[:, 1], disc_radius, 0.0)
    return space.free & inside.reshape(gx.shape)


def reachable(space: FreeSpace, x: float, y: float) -> np.ndarray:
    """Cells the disc's centre can reach from (x, y)."""
    start = space.cell(x, y)
    if start is None or not space.free[start]:
        return np.zeros(space.free.shape, dtype=bool)
    return connected(space.free, *start)


def is_solvable(world: World, config: Config | None = None, clearance: float = 0.0) -> bool:
    """The robot's disc can drive from its start to a parked pose without touching. With
    a `clearance`, it reaches the entrance's centre keeping that much more from
    everything it passes (room walls, obstacles, clutter, the garage's outside), and from
    there a parked pose: the garage is only 6 cm a side wider than the disc, so inside it
    no clearance is asked."""
    config = config or load_config()
    gen = config.generator
    disc = config.robot.radius + gen.clearance_margin
    space = free_space(world, disc, gen.grid_resolution, config)
    start = world.robot_pose
    parked = parked_cells(world, space, disc)
    if clearance <= 0.0:
        return bool(np.any(reachable(space, start.x, start.y) & parked))
    wide = free_space(world, disc + clearance, gen.grid_resolution, config)
    gate = world.garage.entrance_centre(world.garage_pose)
    cell = wide.cell(*gate)
    return cell is not None and bool(reachable(wide, start.x, start.y)[cell]) and \
        bool(np.any(reachable(space, *gate) & parked))
