"""World files, format version 1 (docs/world-format.md): load, validate, write.

Validation is strict: an unknown key, a wrong type or unphysical geometry is refused with
one line that names the file, the key and its line, before anything runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from franklin_bt.core.config import Config, check_value, load_config, world_defaults
from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D, Rectangle
from franklin_bt.core.yamlfile import (
    KeyPath,
    ReadLimits,
    YamlDocument,
    load_yaml_file,
    load_yaml_text,
)
from franklin_bt.robot.sim.clutter import ClutterItem, bodies, clutter_to_dict, parse_clutter
from franklin_bt.robot.sim.faults import Fault, fault_to_dict, parse_faults
from franklin_bt.robot.sim.people import Walker, check_paths, parse_people, walker_to_dict
from franklin_bt.robot.sim.world_reader import COLOURS, Reader

FORMAT_VERSION = 1


@dataclass(frozen=True)
class Obstacle:
    x: float
    y: float
    colour: str
    radius: float
    height: float


@dataclass(frozen=True)
class Room:
    size_x: float
    size_y: float
    centre_x: float
    centre_y: float

    def contains_disc(self, x: float, y: float, radius: float) -> bool:
        return (abs(x - self.centre_x) + radius <= self.size_x / 2
                and abs(y - self.centre_y) + radius <= self.size_y / 2)


@dataclass(frozen=True)
class Sensors:
    depth_noise: float  # the ideal depth model's
    depth_dropout: float  # the ideal depth model's
    depth_max: float
    registration_shift: tuple[int, int]
    brightness: float
    colour_jitter: float
    depth_model: str  # d435 or ideal
    depth_camera: tuple[tuple[str, Any], ...] = ()  # d435: overrides of config depth_camera


@dataclass(frozen=True)
class OdometryNoise:
    scale_error: float
    yaw_drift: float  # degrees per metre


@dataclass(frozen=True)
class Light:
    """The room's light on the day: its colour temperature, and the floor's gradient."""

    colour_temperature: float = 6500.0  # K
    gradient: float = 0.0  # share darker per metre
    gradient_direction: float = 0.0  # rad, world frame


@dataclass(frozen=True)
class World:
    robot_pose: Pose2D
    garage_pose: Pose2D
    garage: GarageShape
    obstacles: tuple[Obstacle, ...]
    room: Room | None
    sensors: Sensors
    odometry: OdometryNoise
    seed: int | None = None
    name: str = ""
    source: str = "<world>"
    faults: tuple[Fault, ...] = ()
    clutter: tuple[ClutterItem, ...] = ()
    light: Light = Light()
    people: tuple[Walker, ...] = ()

    def garage_parts(self) -> dict[str, Rectangle]:
        return self.garage.parts(self.garage_pose)


# --- reading -------------------------------------------------------------------------

def _defaults_of(section: Config) -> dict[str, Any]:
    return {name: p.value for name, p in section.items()}


DEPTH_MODELS = ("d435", "ideal")
_IDEAL_ONLY = ("depth_noise", "depth_dropout")


def _parse_sensors(r: Reader, given: Any, defaults: Config, config: Config) -> Sensors:
    """The camera's settings; `depth_noise` and `depth_dropout` belong to the ideal depth
    model, `depth_camera` (overrides of the config's section) to the d435 one."""
    s_defaults = _defaults_of(defaults.sensors)
    given = r.mapping(given, ("sensors",), {*s_defaults, "depth_camera"})
    s = {**s_defaults, **given}
    model = s["depth_model"]
    if model not in DEPTH_MODELS:
        raise r.doc.error(("sensors", "depth_model"),
                          f"expected one of {', '.join(DEPTH_MODELS)}, got {model!r}")
    for key in (_IDEAL_ONLY if model == "d435" else ("depth_camera",)):
        if key in given:
            other = "ideal" if model == "d435" else "d435"
            raise r.doc.error(("sensors", key), f"belongs to depth_model {other}; this world's "
                              f"depth model is {model}")
    shift = s["registration_shift"]
    if (not isinstance(shift, list) or len(shift) != 2
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in shift)):
        raise r.doc.error(("sensors", "registration_shift"),
                          f"expected a list of 2 whole numbers (px), got {shift!r}")
    return Sensors(
        depth_noise=r.number(s["depth_noise"], ("sensors", "depth_noise"), "m", 0.0),
        depth_dropout=r.number(s["depth_dropout"], ("sensors", "depth_dropout"), "ratio", 0.0,
                               maximum=0.99),
        depth_max=r.number(s["depth_max"], ("sensors", "depth_max"), "m", 0.0, exclusive=True),
        registration_shift=(int(shift[0]), int(shift[1])),
        brightness=r.number(s["brightness"], ("sensors", "brightness"), "ratio", 0.0,
                            exclusive=True, maximum=5.0),
        colour_jitter=r.number(s["colour_jitter"], ("sensors", "colour_jitter"), "hsv", 0.0),
        depth_model=model,
        depth_camera=_depth_overrides(r, given.get("depth_camera", {}), config),
    )


def _depth_overrides(r: Reader, given: Any, config: Config) -> tuple[tuple[str, Any], ...]:
    """`sensors.depth_camera`: values for the config's depth_camera parameters, by the same
    names (`reflectance: {floor: 0.2}` for one paint), each checked as a config file's."""
    out: list[tuple[str, Any]] = []

    def walk(node: Any, section: Config, path: tuple[str, ...]) -> None:
        names = {name.split(".")[0] for name, _ in section.items()}
        for key, value in r.mapping(node, path, names).items():
            dotted = ".".join((*path[2:], key))
            parameter = dict(section.items()).get(key)
            if parameter is None:
                walk(value, getattr(section, key), (*path, key))
            else:
                out.append((dotted, check_value(r.doc, (*path, key), value, parameter)))

    walk(given, config.depth_camera, ("sensors", "depth_camera"))
    return tuple(out)


def parse_world(doc: YamlDocument, config: Config | None = None) -> World:
    config = config or load_config()
    defaults = world_defaults()
    r = Reader(doc)
    top = r.mapping(doc.data, (), {"version", "name", "robot", "garage", "obstacles", "room",
                                   "sensors", "odometry", "seed", "faults", "clutter",
                                   "light", "people"},
                    required=("version", "robot", "garage"))
    if top["version"] != FORMAT_VERSION or isinstance(top["version"], bool):
        raise doc.error(("version",), f"expected {FORMAT_VERSION}, got {top['version']!r}")
    name = top.get("name", "")
    if not isinstance(name, str):
        raise doc.error(("name",), f"expected text, got {name!r}")

    robot = r.mapping(top["robot"], ("robot",), {"pose"}, required=("pose",))
    rx, ry, ryaw = r.vector(robot["pose"], ("robot", "pose"), 3, "m, m, deg")
    robot_pose = Pose2D(rx, ry, math.radians(ryaw))

    g_defaults = _defaults_of(defaults.garage)
    g = r.mapping(top["garage"], ("garage",), {"pose", *g_defaults}, required=("pose",))
    gx, gy, gyaw = r.vector(g["pose"], ("garage", "pose"), 3, "m, m, deg")
    dims = {key: r.number(g.get(key, default), ("garage", key), "m", 0.0, exclusive=True)
            for key, default in g_defaults.items()}
    shape = GarageShape(**dims)
    robot_radius = config.robot.radius
    if shape.outer_width <= 2 * shape.wall_thickness + 2 * robot_radius:
        raise doc.error(("garage", "outer_width"),
                        f"expected more than 2 * wall_thickness + robot diameter "
                        f"({2 * shape.wall_thickness + 2 * robot_radius:.3f} m), "
                        f"got {shape.outer_width}")
    if shape.outer_depth <= shape.wall_thickness + shape.pillar_depth:
        raise doc.error(("garage", "outer_depth"),
                        "expected more than wall_thickness + pillar_depth, got "
                        f"{shape.outer_depth}")

    limits = config.input
    for key, limit in (("obstacles", limits.obstacles), ("faults", limits.faults),
                       ("clutter", limits.clutter), ("people", limits.people)):
        items = top.get(key, [])
        if isinstance(items, list) and len(items) > limit:
            raise doc.error((key,), f"{len(items)} {key}, more than the limit of {int(limit)} "
                            f"(input.{key})")
    obstacles = _parse_obstacles(r, top.get("obstacles", []), defaults)
    room = _parse_room(r, top["room"]) if "room" in top else None

    sensors = _parse_sensors(r, top.get("sensors", {}), defaults, config)
    o_defaults = _defaults_of(defaults.odometry)
    o = {**o_defaults, **r.mapping(top.get("odometry", {}), ("odometry",), set(o_defaults))}
    odometry = OdometryNoise(
        scale_error=r.number(o["scale_error"], ("odometry", "scale_error"), "ratio", 0.0,
                             maximum=0.5),
        yaw_drift=r.number(o["yaw_drift"], ("odometry", "yaw_drift"), "deg/m", 0.0),
    )
    seed = top.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
        raise doc.error(("seed",), f"expected a whole number 0 or more, got {seed!r}")

    world = World(robot_pose=robot_pose, garage_pose=Pose2D(gx, gy, math.radians(gyaw)),
                  garage=shape, obstacles=tuple(obstacles), room=room, sensors=sensors,
                  odometry=odometry, seed=seed, name=name, source=doc.source,
                  faults=parse_faults(r, top.get("faults", []), defaults.faults),
                  clutter=parse_clutter(r, top.get("clutter", []), defaults.clutter, config),
                  light=_parse_light(r, top.get("light", {}), defaults.light),
                  people=parse_people(r, top.get("people", []), defaults.people, config))
    _check_extent(world, doc, limits.world_extent)
    _check_physical(world, doc, robot_radius)
    _check_clutter(world, doc, config)
    check_paths(world.people, doc, world.garage.footprint(world.garage_pose),
                world.robot_pose, robot_radius)
    return world


def _check_extent(world: World, doc: YamlDocument, extent: float) -> None:
    """Everything within `extent` of the origin and no larger than it: the pictures and
    the solvability check grid the whole world, and a far-off point would make that huge."""
    def check(path: KeyPath, *values: float) -> None:
        for value in values:
            if abs(value) > extent:
                raise doc.error(path, f"{value:g} m is farther than the limit of {extent:g} m "
                                "(input.world_extent)")

    check(("robot", "pose"), world.robot_pose.x, world.robot_pose.y)
    check(("garage", "pose"), world.garage_pose.x, world.garage_pose.y)
    check(("garage", "outer_width"), world.garage.outer_width, world.garage.outer_depth,
          world.garage.height)
    for i, ob in enumerate(world.obstacles):
        check(("obstacles", i), ob.x, ob.y, ob.radius, ob.height)
    if world.room is not None:
        check(("room",), world.room.size_x, world.room.size_y, world.room.centre_x,
              world.room.centre_y)
    for i, fault in enumerate(world.faults):
        check(("faults", i), *(fault.near or ()), *fault.settings.get("position", ()))
    for i, item in enumerate(world.clutter):
        check(("clutter", i, "pose"), item.pose.x, item.pose.y)
    for i, walker in enumerate(world.people):
        for k, point in enumerate(walker.path):
            check(("people", i, "path", k), *point)


def _parse_obstacles(r: Reader, items: Any, defaults: Config) -> list[Obstacle]:
    if not isinstance(items, list):
        raise r.doc.error(("obstacles",), "expected a list of obstacles")
    out = []
    for i, item in enumerate(items):
        path: KeyPath = ("obstacles", i)
        ob = r.mapping(item, path, {"position", "colour", "color", "radius", "height"},
                       required=("position",))
        if "colour" in ob and "color" in ob:
            raise r.doc.error((*path, "color"), "give colour or its alias color, not both")
        key = "colour" if "colour" in ob else "color"
        if key not in ob:
            raise r.doc.error((*path, "colour"), "required key is missing")
        if ob[key] not in COLOURS:
            raise r.doc.error((*path, key),
                              f"expected one of {', '.join(COLOURS)}, got {ob[key]!r}")
        x, y = r.vector(ob["position"], (*path, "position"), 2, "m")
        radius = r.number(ob.get("radius", defaults.obstacle.radius), (*path, "radius"), "m",
                          0.0, exclusive=True)
        height = r.number(ob.get("height", defaults.obstacle.height), (*path, "height"), "m",
                          0.0, exclusive=True)
        out.append(Obstacle(x, y, ob[key], radius, height))
    return out


def _parse_light(r: Reader, value: Any, defaults: Config) -> Light:
    given = r.mapping(value, ("light",), {name for name, _ in defaults.items()})
    values = {name: r.number(given.get(name, p.value), ("light", name), p.unit, p.minimum,
                             maximum=p.maximum)
              for name, p in defaults.items()}
    values["gradient_direction"] = math.radians(values["gradient_direction"])
    return Light(**values)


def _parse_room(r: Reader, value: Any) -> Room:
    room = r.mapping(value, ("room",), {"size", "centre"}, required=("size",))
    sx, sy = r.vector(room["size"], ("room", "size"), 2, "m")
    for i, v in enumerate((sx, sy)):
        r.number(v, ("room", "size", i), "m", 0.0, exclusive=True)
    cx, cy = r.vector(room.get("centre", [0.0, 0.0]), ("room", "centre"), 2, "m")
    return Room(sx, sy, cx, cy)


def _check_physical(world: World, doc: YamlDocument, robot_radius: float) -> None:
    parts = world.garage_parts()
    footprint = world.garage.footprint(world.garage_pose)
    rp = world.robot_pose
    for name, rect in parts.items():
        if rect.distance(rp.x, rp.y) < robot_radius:
            raise doc.error(("robot", "pose"), f"the robot overlaps the garage ({name})")
    for i, ob in enumerate(world.obstacles):
        path: KeyPath = ("obstacles", i, "position")
        if footprint.distance(ob.x, ob.y) < ob.radius:
            raise doc.error(path, "the obstacle overlaps the garage")
        if math.hypot(ob.x - rp.x, ob.y - rp.y) < ob.radius + robot_radius:
            raise doc.error(path, "the obstacle overlaps the robot at its start")
        for j, other in enumerate(world.obstacles[:i]):
            if math.hypot(ob.x - other.x, ob.y - other.y) < ob.radius + other.radius:
                raise doc.error(path, f"the obstacle overlaps obstacle {j}")
    room = world.room
    if room is None:
        return
    if not room.contains_disc(rp.x, rp.y, robot_radius):
        raise doc.error(("robot", "pose"), "the robot is not inside the room")
    corners = footprint.corners()
    if not all(room.contains_disc(float(cx), float(cy), 0.0) for cx, cy in corners):
        raise doc.error(("garage", "pose"), "the garage is not inside the room")
    for i, ob in enumerate(world.obstacles):
        if not room.contains_disc(ob.x, ob.y, ob.radius):
            raise doc.error(("obstacles", i, "position"), "the obstacle is not inside the room")


def _check_clutter(world: World, doc: YamlDocument, config: Config) -> None:
    """No item's body stands in the garage, on the robot's start or on a cylinder."""
    footprint = world.garage.footprint(world.garage_pose)
    rp = world.robot_pose
    robot_radius = config.robot.radius
    for solid, index in bodies(world.clutter, config):
        path: KeyPath = ("clutter", index, "pose")
        if solid.overlaps(footprint):
            raise doc.error(path, "the item overlaps the garage")
        if solid.distance(rp.x, rp.y) < robot_radius:
            raise doc.error(path, "the item overlaps the robot at its start")
        for j, ob in enumerate(world.obstacles):
            if solid.distance(ob.x, ob.y) < ob.radius:
                raise doc.error(path, f"the item overlaps obstacle {j}")


def load_world(path: str | Path, config: Config | None = None) -> World:
    config = config or load_config()
    return parse_world(load_yaml_file(path, ReadLimits.from_config(config.input)), config)


def parse_world_text(text: str, source: str = "<world>", config: Config | None = None) -> World:
    config = config or load_config()
    return parse_world(load_yaml_text(text, source, ReadLimits.from_config(config.input)),
                       config)


# --- writing -------------------------------------------------------------------------


def world_to_dict(world: World) -> dict[str, Any]:
    """The world as format-version-1 data; every default is written out explicitly."""

    def r6(v: float) -> float:
        return round(float(v), 6)

    g, s, o = world.garage, world.sensors, world.odometry
    data: dict[str, Any] = {"version": FORMAT_VERSION}
    if world.name:
        data["name"] = world.name
    data["robot"] = {"pose": [r6(world.robot_pose.x), r6(world.robot_pose.y),
                              r6(math.degrees(world.robot_pose.yaw))]}
    data["garage"] = {
        "pose": [r6(world.garage_pose.x), r6(world.garage_pose.y),
                 r6(math.degrees(world.garage_pose.yaw))],
        "outer_width": g.outer_width, "outer_depth": g.outer_depth,
        "wall_thickness": g.wall_thickness, "height": g.height, "pillar_depth": g.pillar_depth,
    }
    if world.obstacles:
        data["obstacles"] = [{"position": [r6(ob.x), r6(ob.y)], "colour": ob.colour,
                              "radius": ob.radius, "height": ob.height}
                             for ob in world.obstacles]
    if world.room is not None:
        data["room"] = {"size": [r6(world.room.size_x), r6(world.room.size_y)],
                        "centre": [r6(world.room.centre_x), r6(world.room.centre_y)]}
    sensors: dict[str, Any] = {"depth_model": s.depth_model}
    if s.depth_model == "ideal":
        sensors.update(depth_noise=s.depth_noise, depth_dropout=s.depth_dropout)
    elif s.depth_camera:
        sensors["depth_camera"] = _nested(s.depth_camera)
    data["sensors"] = {**sensors, "depth_max": s.depth_max,
                       "registration_shift": list(s.registration_shift),
                       "brightness": s.brightness, "colour_jitter": s.colour_jitter}
    data["odometry"] = {"scale_error": o.scale_error, "yaw_drift": o.yaw_drift}
    if world.seed is not None:
        data["seed"] = world.seed
    if world.faults:
        data["faults"] = [fault_to_dict(f) for f in world.faults]
    if world.clutter:
        data["clutter"] = [clutter_to_dict(item) for item in world.clutter]
    if world.people:
        data["people"] = [walker_to_dict(w) for w in world.people]
    if world.light != Light():
        data["light"] = {"colour_temperature": world.light.colour_temperature,
                         "gradient": world.light.gradient,
                         "gradient_direction": r6(math.degrees(world.light.gradient_direction))}
    return data


def _nested(pairs: tuple[tuple[str, Any], ...]) -> dict[str, Any]:
    """Dotted names back to the nested mapping a world file writes."""
    out: dict[str, Any] = {}
    for dotted, value in pairs:
        *head, last = dotted.split(".")
        node = out
        for part in head:
            node = node.setdefault(part, {})
        node[last] = value
    return out


def write_world(world: World, path: str | Path) -> None:
    text = yaml.safe_dump(world_to_dict(world), sort_keys=False, default_flow_style=None)
    Path(path).write_text(text, encoding="utf-8")
