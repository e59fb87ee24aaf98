"""A run's two pictures, for a report: the arena as it was (`trajectory.png`) and the map
as the robot believed it (`map.png`). Both are plotted in metres with axes, a legend and
a title block inside the figure, at any arena size (matplotlib, no screen needed)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

import numpy as np

from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.world import World
from franklin_bt.viz.map_drawing import cell_squares

# Matplotlib colours, one meaning each across both pictures.
COLOURS = {"red": "#d62828", "green": "#2a9d3f", "blue": "#1f5fbf", "yellow": "#e9c227",
           "violet": "#6a2c91", "driven": "#1f77b4", "planned": "#ff7f0e",
           "start": "#8c8c8c", "parked": "#2a9d3f", "failed": "#c0392b", "room": "#555555",
           "contact": "#000000", "goal": "#c0392b", "clutter": "#afbec8",
           "walker": "#e377c2",
           "layer": "#4d4d4d"}


@dataclass
class Title:
    """What a picture says of its run, in two lines that always fit."""

    name: str
    outcome: str
    reason: str = ""
    details: str = ""

    def lines(self) -> str:
        said = self.outcome if self.reason in ("", self.outcome) else \
            f"{self.outcome} ({self.reason})"
        return f"{self.name}: {said}" + (f"\n{self.details}" if self.details else "")


def trajectory_figure(path: Path, world: World, title: Title, *, start: Pose2D,
                      final: Pose2D, parked: bool, robot_radius: float,
                      driven: Sequence[tuple[float, float]],
                      planned: Sequence[Sequence[tuple[float, float]]] = (),
                      contacts: Sequence[tuple[float, float, str]] = ()) -> list[str]:
    """The arena from above with the planned paths (in the world, from the start pose),
    the driven trajectory, the start and final poses and any contact; returns the
    legend's entries."""
    fig, ax = _axes()
    _draw_world(ax, world)
    for k, line in enumerate(planned):
        if len(line) > 1:
            xs, ys = zip(*line, strict=True)
            ax.plot(xs, ys, color=COLOURS["planned"], lw=1, alpha=0.8,
                    label="planned paths" if k == 0 else None)
    if len(driven) > 1:
        xs, ys = zip(*driven, strict=True)
        ax.plot(xs, ys, color=COLOURS["driven"], lw=2, label="driven")
    _robot(ax, start, robot_radius, COLOURS["start"], "start")
    _robot(ax, final, robot_radius, COLOURS["parked" if parked else "failed"], "final pose")
    for k, (x, y, what) in enumerate(contacts):
        ax.plot(x, y, "x", color=COLOURS["contact"], ms=10, mew=2,
                label="contact" if k == 0 else None)
        ax.annotate(what, (x, y), textcoords="offset points", xytext=(6, 6), fontsize=7)
    return _finish(fig, ax, title, path, list(driven))


def arena_figure(path: Path | IO[bytes], world: World, title: Title, *, robot_radius: float,
                 field_of_view: float, view_reach: float = 1.0) -> list[str]:
    """The arena as the world file lays it out, before a run: the room, the clutter whole
    where it stands, the garage, the cylinders, and the robot at its start with the
    camera's field of view (`field_of_view` rad wide, drawn `view_reach` m long); returns
    the legend's entries. `path` may be an open binary file."""
    fig, ax = _axes()
    _draw_world(ax, world)
    start = world.robot_pose
    edges = [(start.x + view_reach * math.cos(start.yaw + side * field_of_view / 2),
              start.y + view_reach * math.sin(start.yaw + side * field_of_view / 2))
             for side in (1, -1)]
    ax.plot([edges[0][0], start.x, edges[1][0]], [edges[0][1], start.y, edges[1][1]],
            color=COLOURS["start"], lw=1, ls="--", label="camera's field of view")
    _robot(ax, start, robot_radius, COLOURS["start"], "robot (start)")
    return _finish(fig, ax, title, path, [])


def map_figure(path: Path, title: Title, *, garage_shape: GarageShape,
               free: np.ndarray, viewed: np.ndarray, origin: tuple[float, float],
               resolution: float, obstacles: Sequence[tuple[float, float, float, str]],
               garage_pose: Pose2D | None, robot: Pose2D, robot_radius: float,
               goal: tuple[float, float] | None = None,
               planned: np.ndarray | None = None,
               layer: np.ndarray | None = None, layer_cell: float = 0.0) -> list[str]:
    """The robot's map (odometry frame): forbidden cells, ground the camera has not seen,
    obstacles as believed, the obstacle layer's cells (`layer`, centres, `layer_cell`
    wide), the garage estimate, the robot, its goal and path; returns the legend's
    entries."""
    import matplotlib.patches as mpatches
    from matplotlib.colors import to_rgb

    fig, ax = _axes()
    rows, cols = free.shape
    x0, y0 = origin
    extent = (x0 - resolution / 2, x0 + (cols - 0.5) * resolution,
              y0 - resolution / 2, y0 + (rows - 0.5) * resolution)
    layers = np.ones((rows, cols, 3))
    layers[~viewed] = (0.85, 0.89, 0.95)
    layers[~free] = (0.78, 0.78, 0.78)
    seen_in_depth = layer is not None and len(layer) > 0
    if seen_in_depth:
        layers[cell_squares(layer, layer_cell, origin, resolution, free.shape)] = \
            to_rgb(COLOURS["layer"])
    ax.imshow(layers, origin="lower", extent=extent, interpolation="nearest", zorder=0)
    handles = [mpatches.Patch(color=(0.78, 0.78, 0.78), label="forbidden (inflated)"),
               mpatches.Patch(color=(0.85, 0.89, 0.95), label="not yet seen")]
    if seen_in_depth:
        handles.append(mpatches.Patch(color=COLOURS["layer"], label="seen in depth"))
    if garage_pose is not None:
        _garage(ax, garage_shape, garage_pose, "garage (estimate)")
    _obstacles(ax, obstacles, "obstacles (believed)")
    if planned is not None and len(planned) > 1:
        ax.plot(planned[:, 0], planned[:, 1], color=COLOURS["planned"], lw=2,
                label="planned path")
    if goal is not None:
        ax.plot(*goal, "+", color=COLOURS["goal"], ms=12, mew=2, label="goal")
    _robot(ax, robot, robot_radius, COLOURS["start"], "robot (believed)")
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    return _finish(fig, ax, title, path, [], extra_handles=handles, limits_set=True)


def _axes():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 6.5), dpi=100)
    return fig, ax


def _draw_world(ax, world: World) -> None:
    if world.room is not None:
        r = world.room
        xs = [r.centre_x + sx * r.size_x / 2 for sx in (-1, 1, 1, -1, -1)]
        ys = [r.centre_y + sy * r.size_y / 2 for sy in (-1, -1, 1, 1, -1)]
        ax.plot(xs, ys, color=COLOURS["room"], lw=1, label="room walls")
    _clutter(ax, world)
    _walkers(ax, world)
    _garage(ax, world.garage, world.garage_pose, "garage")
    _obstacles(ax, [(o.x, o.y, o.radius, o.colour) for o in world.obstacles], "obstacles")


def _walkers(ax, world: World) -> None:
    """Each walker's path, dotted, from a ring where they set off to an arrow where they
    end (both ways for a walker who walks back and forth)."""
    for k, walker in enumerate(world.people):
        xs, ys = zip(*walker.path, strict=True)
        ax.plot(xs, ys, color=COLOURS["walker"], lw=1.5, ls=":",
                label="walkers' paths" if k == 0 else None)
        ax.plot(xs[0], ys[0], "o", color=COLOURS["walker"], ms=6, mfc="none")
        ends = [(-1, -2), (0, 1)] if walker.repeat else [(-1, -2)]
        for end, before in ends:
            (ex, ey), (bx, by) = walker.path[end], walker.path[before]
            back = min(0.2, math.dist((ex, ey), (bx, by))) / math.dist((ex, ey), (bx, by))
            ax.annotate("", (ex, ey), (ex + (bx - ex) * back, ey + (by - ey) * back),
                        arrowprops={"arrowstyle": "->", "color": COLOURS["walker"]})


def _clutter(ax, world: World) -> None:
    """The lab's clutter from above: what stands on the floor filled, what is raised above
    it (a seat, a table top) outlined, as `franklin worlds show` draws it."""
    import matplotlib.patches as mpatches

    from franklin_bt.viz.arena_drawing import RAISED

    labelled: set[bool] = set()
    solids = [s for item in world.clutter for s in item.solids()]
    for s in sorted(solids, key=lambda s: -s.z0):
        on_floor = s.z0 <= RAISED
        label = None if on_floor in labelled else \
            ("clutter on the floor" if on_floor else "clutter above the floor")
        labelled.add(on_floor)
        style = {"color": COLOURS["clutter"], "fill": on_floor, "lw": 1, "label": label}
        if s.shape == "cylinder":
            ax.add_patch(mpatches.Circle((s.frame.x, s.frame.y), s.half_x, **style))
        else:
            ax.add_patch(mpatches.Polygon(s.rectangle().corners(), closed=True, **style))


def _garage(ax, shape: GarageShape, pose: Pose2D, label: str) -> None:
    import matplotlib.patches as mpatches

    walls = pillars = False
    for name, rect in shape.parts(pose).items():
        pillar = name.startswith("pillar")
        first = not (pillars if pillar else walls)
        ax.add_patch(mpatches.Polygon(
            rect.corners(), closed=True, color=COLOURS["violet" if pillar else "yellow"],
            label=(("pillars" if pillar else label) if first else None)))
        pillars, walls = pillars or pillar, walls or not pillar


def _obstacles(ax, obstacles: Sequence[tuple[float, float, float, str]], label: str) -> None:
    import matplotlib.patches as mpatches

    named: set[str] = set()
    for x, y, radius, colour in obstacles:
        ax.add_patch(mpatches.Circle((x, y), max(radius, 0.02),
                                     color=COLOURS.get(colour, "black"),
                                     label=f"{label}: {colour}" if colour not in named
                                     else None))
        named.add(colour)


def _robot(ax, pose: Pose2D, radius: float, colour: str, label: str) -> None:
    import matplotlib.patches as mpatches

    ax.add_patch(mpatches.Circle((pose.x, pose.y), radius, fill=False, color=colour, lw=2,
                                 label=label))
    ax.plot([pose.x, pose.x + radius * math.cos(pose.yaw)],
            [pose.y, pose.y + radius * math.sin(pose.yaw)], color=colour, lw=2)


def _finish(fig, ax, title: Title, path: Path | IO[bytes],
            points: Sequence[tuple[float, float]], *,
            extra_handles=(), limits_set: bool = False) -> list[str]:
    """Axes in metres with a 0.5 m grid, equal scale, a scale bar, the legend outside the
    plot and the title block above it; written as a PNG and closed."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MultipleLocator

    ax.set_aspect("equal", adjustable="box")
    if not limits_set:
        ax.autoscale_view()
        if points:
            xs, ys = zip(*points, strict=True)
            x_lo, x_hi = ax.get_xlim()
            y_lo, y_hi = ax.get_ylim()
            ax.set_xlim(min(x_lo, min(xs) - 0.2), max(x_hi, max(xs) + 0.2))
            ax.set_ylim(min(y_lo, min(ys) - 0.2), max(y_hi, max(ys) + 0.2))
    span = max(np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()))
    step = 0.5 if span <= 8 else 1.0
    ax.xaxis.set_major_locator(MultipleLocator(step))
    ax.yaxis.set_major_locator(MultipleLocator(step))
    ax.grid(True, color="#e6e6e6", lw=0.6, zorder=-1)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    _scale_bar(ax)
    handles, _ = ax.get_legend_handles_labels()
    legend = ax.legend(handles=[*handles, *extra_handles], loc="upper left",
                       bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    ax.set_title(title.lines(), loc="left", fontsize=10)
    fig.savefig(path, bbox_inches="tight", format="png")
    plt.close(fig)
    return [t.get_text() for t in legend.get_texts()]


def _scale_bar(ax) -> None:
    """A 0.5 m bar in the lower right corner."""
    x_lo, x_hi = ax.get_xlim()
    y_lo, y_hi = ax.get_ylim()
    length = 0.5
    x1 = x_hi - 0.05 * (x_hi - x_lo)
    y = y_lo + 0.05 * (y_hi - y_lo)
    ax.plot([x1 - length, x1], [y, y], color="black", lw=3, solid_capstyle="butt")
    ax.text(x1 - length / 2, y + 0.02 * (y_hi - y_lo), "0.5 m", ha="center", va="bottom",
            fontsize=8)
