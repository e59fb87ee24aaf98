"""The lab around the arena: chairs, tables, people, tape, boxes and parked robots.

A world file's `clutter:` section lists items, each a `kind` with a `pose` and the kind's
own shape and colours (defaults in world_defaults.yaml `clutter`). Every item is built
from solids the renderer draws and the contact model can touch: upright boxes and
cylinders between two heights. A solid the robot's body reaches (below `robot.height`,
taller than `simulator.contact_min_height`) is a body for contacts: a chair's legs are,
its seat is not; a tape on the floor is driven over.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D, Rectangle
from franklin_bt.core.schema import LIST, NUMBER, Field, check
from franklin_bt.core.yamlfile import KeyPath
from franklin_bt.robot.sim.world_reader import Reader

KINDS = ("chair", "table", "person", "tape", "box", "robot")
Colour = str | tuple[float, float, float]  # a palette name, or HSV (OpenCV scale)

# Proportions of each kind's parts, fixed by what the thing is (not settings of a world).
_SEAT_THICKNESS = 0.04  # m: a chair's seat slab
_BACK_THICKNESS = 0.03  # m: a chair's backrest
_CHAIR_LEG_RADIUS = 0.012  # m: a steel tube
_CHAIR_LEG_INSET = 0.03  # m: legs stand this far in from the seat's corners
_TOP_THICKNESS = 0.03  # m: a table top
_TABLE_LEG_HALF = 0.02  # m: a square table leg, half its side
_TABLE_LEG_INSET = 0.06  # m: from the top's corners
_LEG_GAP = 0.04  # m: between a person's legs
_BODY_DEPTH = 0.22  # m: a person's torso, front to back
_HEAD_RADIUS = 0.09  # m
_HEAD_HEIGHT = 0.25  # m: chin to crown
_TAPE_THICKNESS = 0.002  # m: a tape's blade lies this high
_BASE_HEIGHT = 0.12  # m: a Kobuki base's top above the floor
_COLUMN_RADIUS = 0.05  # m: a TurtleBot's stack, seen as one column


@dataclass(frozen=True)
class Solid:
    """An upright box (half extents in its frame) or cylinder (radius) from z0 up to z1."""

    shape: str  # "box" or "cylinder"
    frame: Pose2D  # centre and yaw
    half_x: float  # a cylinder's radius
    half_y: float
    z0: float
    z1: float
    side: Colour  # the colour of its sides
    cap: Colour  # of its top and bottom faces

    def rectangle(self) -> Rectangle:
        """A box's footprint (a cylinder's bounding square)."""
        return Rectangle(self.frame.x, self.frame.y, self.frame.yaw, self.half_x, self.half_y)

    def distance(self, x: float, y: float) -> float:
        """From a point on the floor to the footprint (0 inside)."""
        if self.shape == "cylinder":
            return max(math.hypot(x - self.frame.x, y - self.frame.y) - self.half_x, 0.0)
        return self.rectangle().distance(x, y)

    def closest_point(self, x: float, y: float) -> tuple[float, float]:
        if self.shape == "box":
            return self.rectangle().closest_point(x, y)
        d = math.hypot(x - self.frame.x, y - self.frame.y)
        k = min(self.half_x / d, 1.0) if d > 0 else 0.0
        return self.frame.x + (x - self.frame.x) * k, self.frame.y + (y - self.frame.y) * k

    def overlaps(self, rect: Rectangle) -> bool:
        if self.shape == "cylinder":
            return rect.distance(self.frame.x, self.frame.y) < self.half_x
        return self.rectangle().overlaps(rect)


@dataclass(frozen=True)
class ClutterItem:
    kind: str
    pose: Pose2D
    settings: dict[str, Any] = field(default_factory=dict)

    def solids(self) -> list[Solid]:
        return _BUILDERS[self.kind](self.pose, self.settings)

    def describe(self) -> str:
        return f"{self.kind} at ({self.pose.x:.2f}, {self.pose.y:.2f})"


def bodies(items: tuple[ClutterItem, ...], config: Config) -> list[tuple[Solid, int]]:
    """The solids the robot's body can touch, each with its item's index."""
    return [(solid, i) for i, item in enumerate(items)
            for solid in reachable(item.solids(), config)]


def reachable(solids: list[Solid], config: Config) -> list[Solid]:
    """Those of `solids` the robot's body can touch: below its top, above what it drives
    over."""
    top, low = config.robot.height, config.simulator.contact_min_height
    return [solid for solid in solids if solid.z0 < top and solid.z1 > low]


# -- the kinds ----------------------------------------------------------------------

def _box(frame: Pose2D, x: float, y: float, half_x: float, half_y: float, z0: float,
         z1: float, side: Colour, cap: Colour | None = None) -> Solid:
    cx, cy = frame.transform(x, y)
    return Solid("box", Pose2D(cx, cy, frame.yaw), half_x, half_y, z0, z1, side,
                 side if cap is None else cap)


def _cylinder(frame: Pose2D, x: float, y: float, radius: float, z0: float, z1: float,
              colour: Colour) -> Solid:
    cx, cy = frame.transform(x, y)
    return Solid("cylinder", Pose2D(cx, cy, 0.0), radius, radius, z0, z1, colour, colour)


def _corners(half: float, inset: float, half_y: float | None = None):
    hx, hy = half - inset, (half if half_y is None else half_y) - inset
    return ((sx * hx, sy * hy) for sx in (-1, 1) for sy in (-1, 1))


def _chair(pose: Pose2D, s: dict) -> list[Solid]:
    """Facing +x: the backrest stands on the seat's -x edge."""
    half, seat = s["seat_size"] / 2, s["seat_height"]
    under = seat - _SEAT_THICKNESS
    legs = [_cylinder(pose, x, y, _CHAIR_LEG_RADIUS, 0.0, under, s["legs"])
            for x, y in _corners(half, _CHAIR_LEG_INSET)]
    return [*legs, _box(pose, 0.0, 0.0, half, half, under, seat, s["colour"]),
            _box(pose, -half + _BACK_THICKNESS / 2, 0.0, _BACK_THICKNESS / 2, half, seat,
                 max(s["back_height"], seat + _BACK_THICKNESS), s["colour"])]


def _table(pose: Pose2D, s: dict) -> list[Solid]:
    hx, hy = s["size"][0] / 2, s["size"][1] / 2
    under = s["height"] - _TOP_THICKNESS
    legs = [_box(pose, x, y, _TABLE_LEG_HALF, _TABLE_LEG_HALF, 0.0, under, s["legs"])
            for x, y in _corners(hx, _TABLE_LEG_INSET, hy)]
    return [*legs, _box(pose, 0.0, 0.0, hx, hy, under, s["height"], s["edge"], s["colour"])]


def person_solids(pose: Pose2D, s: dict, feet: tuple[float, float] | None = None
                  ) -> list[Solid]:
    """A person facing +x of `pose`: legs side by side along y, a body and a head. `feet`:
    each foot's offset along +x from under the hip (a walker's gait); each leg is then a
    shin and a thigh leaning between foot and hip, upright solids at three quarters and a
    quarter of the offset. `s` holds legs, colour, leg_height, leg_width and height."""
    r, hip = s["leg_width"] / 2, s["leg_height"]
    apart = r + _LEG_GAP / 2
    neck = max(s["height"] - _HEAD_HEIGHT, hip + 0.05)
    if feet is None:
        legs = [_cylinder(pose, 0.0, side * apart, r, 0.0, hip, s["legs"]) for side in (-1, 1)]
    else:
        knee = hip / 2
        legs = [part for side, foot in zip((-1, 1), feet, strict=True) for part in (
            _cylinder(pose, 0.75 * foot, side * apart, r, 0.0, knee, s["legs"]),
            _cylinder(pose, 0.25 * foot, side * apart, r, knee, hip, s["legs"]))]
    return [*legs, _box(pose, 0.0, 0.0, _BODY_DEPTH / 2, apart + r, hip, neck, s["colour"]),
            _cylinder(pose, 0.0, 0.0, _HEAD_RADIUS, neck, max(s["height"], neck + 0.05),
                      "skin")]


def _tape(pose: Pose2D, s: dict) -> list[Solid]:
    """Along its pose's x axis, centred on the pose."""
    return [_box(pose, 0.0, 0.0, s["length"] / 2, s["width"] / 2, 0.0, _TAPE_THICKNESS,
                 s["colour"])]


def _plain_box(pose: Pose2D, s: dict) -> list[Solid]:
    sx, sy, sz = s["size"]
    return [_box(pose, 0.0, 0.0, sx / 2, sy / 2, 0.0, sz, s["colour"])]


def _robot(pose: Pose2D, s: dict) -> list[Solid]:
    base = min(_BASE_HEIGHT, s["height"])
    return [_cylinder(pose, 0.0, 0.0, s["radius"], 0.0, base, s["colour"]),
            _cylinder(pose, 0.0, 0.0, min(_COLUMN_RADIUS, s["radius"]), base,
                      max(s["height"], base + 0.01), s["colour"])]


_BUILDERS = {"chair": _chair, "table": _table, "person": person_solids, "tape": _tape,
             "box": _plain_box, "robot": _robot}


# -- reading and writing --------------------------------------------------------------

def palette(config: Config) -> tuple[str, ...]:
    """The colour names a world file may use: every paint the simulator has a texture for."""
    names = {name for name, _ in config.colours.items()}
    return tuple(n for n in sorted(names) if n + "_std" in names)


def parse_clutter(r: Reader, items: Any, defaults: Config, config: Config
                  ) -> tuple[ClutterItem, ...]:
    if not isinstance(items, list):
        raise r.doc.error(("clutter",), "expected a list of items")
    names = palette(config)
    return tuple(_parse_item(r, item, ("clutter", i), defaults, names)
                 for i, item in enumerate(items))


def _parse_item(r: Reader, item: Any, path: KeyPath, defaults: Config,
                names: tuple[str, ...]) -> ClutterItem:
    if not isinstance(item, dict) or "kind" not in item:
        raise r.doc.error((*path, "kind") if isinstance(item, dict) else path,
                          "required key is missing" if isinstance(item, dict)
                          else "expected a mapping with a kind")
    kind = item["kind"]
    if kind not in KINDS:
        raise r.doc.error((*path, "kind"), f"expected one of {', '.join(KINDS)}, got {kind!r}")
    own = dict(getattr(defaults, kind).items())
    f = r.mapping(item, path, {"kind", "pose", *own}, required=("pose",))
    x, y, yaw = r.vector(f["pose"], (*path, "pose"), 3, "m, m, deg")
    settings: dict[str, Any] = {}
    for key, default in own.items():
        value = f.get(key, default.value)
        if default.unit == "colour":
            settings[key] = colour_setting(r, value, (*path, key), names)
        elif isinstance(default.value, list):
            check(r.doc, (*path, key), value, Field(LIST, default.unit, 0.0,
                                                    exclusive_minimum=True,
                                                    length=len(default.value)))
            settings[key] = [float(v) for v in value]
        else:
            settings[key] = check(r.doc, (*path, key), value,
                                  Field(NUMBER, default.unit, default.minimum, default.maximum))
    return ClutterItem(kind, Pose2D(x, y, math.radians(yaw)), settings)


def colour_setting(r: Reader, value: Any, path: KeyPath, names: tuple[str, ...]) -> Colour:
    if isinstance(value, str):
        if value not in names:
            raise r.doc.error(path, f"expected a colour name ({', '.join(names)}) or "
                              f"[h, s, v], got {value!r}")
        return value
    h, s, v = r.vector(value, path, 3, "hsv")
    for i, (channel, top) in enumerate(((h, 179), (s, 255), (v, 255))):
        r.number(channel, (*path, i), "hsv", 0.0, maximum=top)
    return (h, s, v)


def clutter_to_dict(item: ClutterItem) -> dict[str, Any]:
    """An item as world-file data, every setting written out."""
    def plain(value: Any) -> Any:
        return list(value) if isinstance(value, tuple | list) else value

    return {"kind": item.kind,
            "pose": [round(float(item.pose.x), 6), round(float(item.pose.y), 6),
                     round(math.degrees(item.pose.yaw), 6)],
            **{key: plain(value) for key, value in item.settings.items()}}
