"""World files: the spec's example loads, every bad file is refused naming file and key."""

from __future__ import annotations

import math
import textwrap

import pytest

from franklin_bt.core.errors import InputError
from franklin_bt.robot.sim.world import load_world, parse_world_text, write_world

SPEC_EXAMPLE = """
version: 1
name: oblique-entrance-two-obstacles
robot:
  pose: [0.0, 0.0, 90.0]
garage:
  pose: [0.4, 2.2, -60.0]
  outer_width: 0.585
  outer_depth: 0.50
  wall_thickness: 0.05
  height: 0.35
  pillar_depth: 0.05
obstacles:
  - {position: [0.2, 1.1], colour: red}
  - {position: [-0.3, 1.6], colour: green, radius: 0.0265, height: 0.35}
room:
  size: [6.0, 6.0]
  centre: [0.0, 1.0]
sensors:
  depth_model: ideal
  depth_noise: 0.005
  depth_dropout: 0.01
  depth_max: 6.0
  registration_shift: [2, 1]
  brightness: 1.0
  colour_jitter: 4
odometry:
  scale_error: 0.01
  yaw_drift: 0.5
seed: 7
"""

MINIMAL = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [2, 0, 180]}
"""


def test_spec_example_loads_with_its_values():
    w = parse_world_text(SPEC_EXAMPLE, "spec.yaml")
    assert w.robot_pose.yaw == pytest.approx(math.pi / 2)
    assert (w.garage_pose.x, w.garage_pose.y) == (0.4, 2.2)
    assert w.garage_pose.yaw == pytest.approx(math.radians(-60))
    assert [o.colour for o in w.obstacles] == ["red", "green"]
    assert w.obstacles[0].radius == 0.0265
    assert w.room.size_x == 6.0 and w.room.centre_y == 1.0
    assert w.sensors.registration_shift == (2, 1)
    assert w.seed == 7


def test_minimal_world_gets_the_format_defaults():
    w = parse_world_text(MINIMAL, "min.yaml")
    assert w.garage.outer_width == 0.585 and w.garage.pillar_depth == 0.05
    assert w.sensors.depth_noise == 0.005 and w.sensors.depth_max == 6.0
    assert w.odometry.yaw_drift == 0.5
    assert w.obstacles == () and w.room is None and w.seed is None


def test_color_is_an_alias_of_colour():
    w = parse_world_text(MINIMAL + "obstacles:\n  - {position: [1, 1], color: blue}\n")
    assert w.obstacles[0].colour == "blue"


def test_write_then_load_gives_the_same_world(tmp_path):
    w = parse_world_text(SPEC_EXAMPLE, "spec.yaml")
    write_world(w, tmp_path / "w.yaml")
    again = load_world(tmp_path / "w.yaml")
    assert again.obstacles == w.obstacles and again.room == w.room
    assert again.garage_pose.yaw == pytest.approx(w.garage_pose.yaw)
    assert again.sensors == w.sensors and again.seed == w.seed


BAD = [
    ("version: 1\nrobot: {pose: [0, 0, 0]}\n", "garage", "required"),
    (MINIMAL.replace("version: 1", "version: 2"), "version", "expected 1"),
    (MINIMAL + "colour: red\n", "colour", "unknown key"),
    (MINIMAL + "moving_obstacles: []\n", "moving_obstacles", "unknown key"),
    (MINIMAL + "faults: [{kind: earthquake, at: 3}]\n", "faults[0].kind", "unknown fault kind"),
    (MINIMAL + "faults: [{kind: push, at: 3, near: [0, 0, 1]}]\n", "faults[0].at",
     "exactly one trigger"),
    (MINIMAL + "faults: [{kind: camera_drop, at: 3, fraction: 0.5}]\n", "faults[0].fraction",
     "unknown key"),
    (MINIMAL + "faults: [{kind: lighting, at: 3, brightness: -1}]\n", "faults[0].brightness",
     "more than 0"),
    (MINIMAL + "faults: [{kind: camera_freeze, at: -1}]\n", "faults[0].at", "at least 0"),
    (MINIMAL + "faults: [{kind: push, at: 1, offset: [2, 0, 0]}]\n", "faults[0].offset[0]",
     "at most 0.5"),
    (MINIMAL + "faults: {kind: push}\n", "faults", "expected a list"),
    (MINIMAL.replace("[0, 0, 0]", "[0, 0]"), "robot.pose", "list of 3"),
    (MINIMAL.replace("[0, 0, 0]", "[0, zero, 0]"), "robot.pose[1]", "expected a number"),
    (MINIMAL.replace("robot: {pose: [0, 0, 0]}", "robot: {pose: [0, 0, 0], speed: 1}"),
     "robot.speed", "unknown key"),
    (MINIMAL + "obstacles:\n  - {position: [1, 1], colour: purple}\n", "obstacles[0].colour",
     "red, green, blue"),
    (MINIMAL + "obstacles:\n  - {position: [1, 1], colour: red, color: red}\n",
     "obstacles[0].color", "not both"),
    (MINIMAL + "obstacles:\n  - {position: [1, 1]}\n", "obstacles[0].colour", "missing"),
    (MINIMAL + "obstacles:\n  - {position: [1, 1], colour: red, radius: -0.1}\n",
     "obstacles[0].radius", "more than 0"),
    (MINIMAL + "obstacles:\n  - {position: [1, 1], colour: red}\n"
     "  - {position: [1.02, 1], colour: red}\n", "obstacles[1].position", "overlaps obstacle 0"),
    (MINIMAL + "obstacles:\n  - {position: [2, 0], colour: red}\n", "obstacles[0].position",
     "overlaps the garage"),
    (MINIMAL + "obstacles:\n  - {position: [0.1, 0], colour: red}\n", "obstacles[0].position",
     "overlaps the robot"),
    (MINIMAL.replace("[2, 0, 180]", "[0.3, 0, 0]"), "robot.pose", "overlaps the garage"),
    (MINIMAL.replace("garage: {pose: [2, 0, 180]}",
                     "garage: {pose: [2, 0, 180], outer_width: 0.4}"), "garage.outer_width",
     "robot diameter"),
    (MINIMAL + "sensors: {depth_model: ideal, depth_noise: -0.01}\n", "sensors.depth_noise",
     "at least 0"),
    (MINIMAL + "sensors: {depth_noise: 0.01}\n", "sensors.depth_noise",
     "belongs to depth_model ideal"),
    (MINIMAL + "sensors: {depth_model: sonar}\n", "sensors.depth_model", "d435, ideal"),
    (MINIMAL + "sensors: {depth_camera: {ghost_rate: 2.0}}\n", "sensors.depth_camera.ghost_rate",
     "at most 1"),
    (MINIMAL + "sensors: {depth_camera: {glare: 1}}\n", "sensors.depth_camera.glare",
     "unknown key"),
    (MINIMAL + "sensors: {depth_camera: {reflectance: {floor: -1}}}\n",
     "sensors.depth_camera.reflectance.floor", "at least"),
    (MINIMAL + "sensors: {depth_model: ideal, depth_camera: {ghost_rate: 0}}\n",
     "sensors.depth_camera", "belongs to depth_model d435"),
    (MINIMAL + "sensors: {registration_shift: [1.5, 0]}\n", "sensors.registration_shift",
     "whole numbers"),
    (MINIMAL + "sensors: {exposure: 2}\n", "sensors.exposure", "unknown key"),
    (MINIMAL + "odometry: {scale_error: true}\n", "odometry.scale_error", "expected a number"),
    (MINIMAL + "room: {size: [1.0, 1.0], centre: [2.0, 0.0]}\n", "robot.pose",
     "not inside the room"),
    (MINIMAL + "room: {size: [3.0, 3.0]}\n", "garage.pose", "not inside the room"),
    (MINIMAL + "room: {size: [-3, 3]}\n", "room.size[0]", "more than 0"),
    (MINIMAL + "seed: -1\n", "seed", "0 or more"),
    (MINIMAL + "seed: 1\nseed: 2\n", "seed", "duplicate key"),
]


@pytest.mark.parametrize(("text", "key", "problem"), BAD)
def test_bad_world_is_refused_naming_file_and_key(text, key, problem):
    with pytest.raises(InputError) as info:
        parse_world_text(textwrap.dedent(text), "arena.yaml")
    message = str(info.value)
    assert message.startswith("arena.yaml:"), message
    assert f": {key}:" in message, message
    assert problem in message, message
    assert "\n" not in message


def test_error_names_the_line_of_the_bad_key():
    text = MINIMAL + "obstacles:\n  - {position: [1, 1], colour: red}\n" \
                     "  - {position: [1, 1.5], colour: pink}\n"
    with pytest.raises(InputError) as info:
        parse_world_text(text, "arena.yaml")
    assert info.value.line == text.splitlines().index("  - {position: [1, 1.5], colour: pink}") + 1


def test_yaml_syntax_error_and_code_tags_are_refused(tmp_path):
    with pytest.raises(InputError, match=r"arena.yaml:\d+: not valid YAML"):
        parse_world_text("version: 1\nrobot: {pose: [0, 0, 0\n", "arena.yaml")
    with pytest.raises(InputError, match="unsupported YAML tag"):
        parse_world_text(MINIMAL + "name: !!python/object/apply:os.system [ls]\n", "arena.yaml")
    with pytest.raises(InputError, match="no such file"):
        load_world(tmp_path / "missing.yaml")
