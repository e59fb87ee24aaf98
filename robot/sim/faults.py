"""Faults a world file can inject into the simulator (docs/world-faults.md).

A fault starts at a time (`at`, simulated seconds) or when the robot's centre first comes
within `radius` of a place (`near: [x, y, radius]`). Lasting faults hold for `duration`;
one-shot faults (a jump, a push, an obstacle appearing) happen once when triggered. An
obstacle at a `position` with `in_view: true` waits, once triggered, until its place is
also inside the camera's horizontal view: put in the robot's way, not in its blind spot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D
from franklin_bt.core.yamlfile import KeyPath
from franklin_bt.robot.sim.world_reader import COLOURS, Reader

# kind -> settings it takes beyond the trigger (all optional, defaults in world_defaults).
LASTING = {
    "camera_freeze": (),       # frames keep coming, all with the picture of the first
    "camera_drop": (),         # no new frames at all
    "depth_holes": ("fraction",),
    "lighting": ("brightness",),
    "odometry_slip": ("factor",),
    "bumper_glitch": ("bumper",),
}
ONE_SHOT = {
    "odometry_jump": ("offset",),
    "push": ("offset",),
    "obstacle": ("ahead", "position", "colour", "radius", "height", "in_view"),
}
KINDS = (*LASTING, *ONE_SHOT)


@dataclass(frozen=True)
class Fault:
    kind: str
    at: float | None = None
    near: tuple[float, float, float] | None = None  # x, y, radius
    duration: float = 0.0
    settings: dict[str, Any] = field(default_factory=dict)

    @property
    def lasting(self) -> bool:
        return self.kind in LASTING

    def describe(self) -> str:
        when = f"at {self.at:g} s" if self.at is not None else \
            f"near ({self.near[0]:g}, {self.near[1]:g})"
        return f"{self.kind} {when}"


def parse_faults(r: Reader, items: Any, defaults: Config) -> tuple[Fault, ...]:
    if not isinstance(items, list):
        raise r.doc.error(("faults",), "expected a list of faults")
    return tuple(_parse_fault(r, item, ("faults", i), defaults) for i, item in enumerate(items))


def _parse_fault(r: Reader, item: Any, path: KeyPath, d: Config) -> Fault:
    if not isinstance(item, dict) or "kind" not in item:
        raise r.doc.error((*path, "kind") if isinstance(item, dict) else path,
                          "expected a mapping with a kind" if not isinstance(item, dict)
                          else "required key is missing")
    kind = item["kind"]
    if kind not in KINDS:
        raise r.doc.error((*path, "kind"), f"unknown fault kind {kind!r} (expected one of: "
                          f"{', '.join(KINDS)})")
    own = LASTING[kind] if kind in LASTING else ONE_SHOT[kind]
    allowed = {"kind", "at", "near", *own} | ({"duration"} if kind in LASTING else set())
    f = r.mapping(item, path, allowed)
    if ("at" in f) == ("near" in f):
        raise r.doc.error((*path, "at"), "expected exactly one trigger: at (s) or near "
                          "([x, y, radius] m)")
    at = r.number(f["at"], (*path, "at"), "s", 0.0) if "at" in f else None
    near = None
    if "near" in f:
        x, y, radius = r.vector(f["near"], (*path, "near"), 3, "m, m, m")
        r.number(radius, (*path, "near", 2), "m", 0.0, exclusive=True)
        near = (x, y, radius)
    duration = r.number(f.get("duration", d.duration), (*path, "duration"), "s", 0.0,
                        exclusive=True, maximum=600.0) if kind in LASTING else 0.0
    settings: dict[str, Any] = {}
    if kind == "depth_holes":
        settings["fraction"] = r.number(f.get("fraction", d.depth_holes_fraction),
                                        (*path, "fraction"), "ratio", 0.0, maximum=1.0)
    elif kind == "lighting":
        settings["brightness"] = r.number(f.get("brightness", d.lighting_brightness),
                                          (*path, "brightness"), "ratio", 0.0, exclusive=True,
                                          maximum=5.0)
    elif kind == "odometry_slip":
        settings["factor"] = r.number(f.get("factor", d.odometry_slip_factor),
                                      (*path, "factor"), "ratio", 0.0, maximum=3.0)
    elif kind == "bumper_glitch":
        bumper = f.get("bumper", d.bumper)
        if bumper not in (0, 1, 2) or isinstance(bumper, bool):
            raise r.doc.error((*path, "bumper"), f"expected 0, 1 or 2, got {bumper!r}")
        settings["bumper"] = int(bumper)
        if "duration" not in f:
            duration = d.bumper_duration
    elif kind in ("odometry_jump", "push"):
        default = d.odometry_jump if kind == "odometry_jump" else d.push
        dx, dy, dyaw = r.vector(f.get("offset", default), (*path, "offset"), 3, "m, m, deg")
        for i, v in enumerate((dx, dy)):
            if abs(v) > 0.5:
                raise r.doc.error((*path, "offset", i), f"expected at most 0.5 m, got {v!r}")
        settings["offset"] = (dx, dy, math.radians(dyaw))
    elif kind == "obstacle":
        if "ahead" in f and "position" in f:
            raise r.doc.error((*path, "position"), "give ahead or position, not both")
        if "position" in f:
            settings["position"] = tuple(r.vector(f["position"], (*path, "position"), 2, "m"))
        else:
            settings["ahead"] = r.number(f.get("ahead", d.obstacle_ahead), (*path, "ahead"),
                                         "m", 0.3, maximum=5.0)
        in_view = f.get("in_view", False)
        if not isinstance(in_view, bool):
            raise r.doc.error((*path, "in_view"), f"expected true or false, got {in_view!r}")
        if in_view:
            if "position" not in f:
                raise r.doc.error((*path, "in_view"), "in_view needs a position (an obstacle "
                                  "ahead is always in view)")
            settings["in_view"] = True
        colour = f.get("colour", "red")
        if colour not in COLOURS:
            raise r.doc.error((*path, "colour"),
                              f"expected one of {', '.join(COLOURS)}, got {colour!r}")
        settings["colour"] = colour
        for key in ("radius", "height"):
            if key in f:
                settings[key] = r.number(f[key], (*path, key), "m", 0.0, exclusive=True,
                                         maximum=1.0)
    return Fault(kind, at, near, duration, settings)


def fault_to_dict(fault: Fault) -> dict[str, Any]:
    out: dict[str, Any] = {"kind": fault.kind}
    if fault.at is not None:
        out["at"] = fault.at
    else:
        out["near"] = list(fault.near)
    if fault.lasting:
        out["duration"] = fault.duration
    for key, value in fault.settings.items():
        if key == "offset":
            value = [value[0], value[1], round(math.degrees(value[2]), 6)]
        out[key] = list(value) if isinstance(value, tuple) else value
    return out


class FaultSchedule:
    """Which faults have started, and which lasting ones hold now."""

    def __init__(self, faults: tuple[Fault, ...], half_fov: float) -> None:
        self.pending = list(faults)
        self.half_fov = half_fov  # rad, for obstacles that appear only in view
        self.active: list[tuple[Fault, float]] = []  # lasting faults with their end time
        self.log: list[tuple[float, str]] = []

    def trigger(self, now: float, pose: Pose2D) -> list[Fault]:
        """Faults that start at this step; lasting ones become active."""
        if not self.pending and not self.active:  # most worlds: nothing to do, every step
            return []
        started = [f for f in self.pending if _due(f, now, pose.x, pose.y)
                   and (not f.settings.get("in_view") or self._in_view(f, pose))]
        for fault in started:
            self.pending.remove(fault)
            self.log.append((now, fault.describe()))
            if fault.lasting:
                self.active.append((fault, now + fault.duration))
        self.active = [(f, end) for f, end in self.active if end > now]
        return started

    def _in_view(self, fault: Fault, pose: Pose2D) -> bool:
        lx, ly = pose.inverse_transform(*fault.settings["position"])
        return lx > 0.0 and abs(math.atan2(ly, lx)) <= self.half_fov

    def holding(self, kind: str, now: float) -> Fault | None:
        for fault, end in self.active:
            if fault.kind == kind and now < end:
                return fault
        return None


def _due(fault: Fault, now: float, x: float, y: float) -> bool:
    if fault.at is not None:
        return now >= fault.at - 1e-9
    fx, fy, radius = fault.near
    return math.hypot(x - fx, y - fy) <= radius
