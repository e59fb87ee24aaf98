"""One description of what a value may be, one check, one wording: a config file, a tree
file and a world file say the same of the same mistake."""

from __future__ import annotations

import pytest

from franklin_bt.bt.tree_file import load_tree
from franklin_bt.core.config import load_config
from franklin_bt.core.errors import InputError
from franklin_bt.robot.sim.world import parse_world_text


def refusal(action) -> str:
    with pytest.raises(InputError) as caught:
        action()
    return str(caught.value)


def test_a_number_out_of_bounds_reads_alike_in_every_file(tmp_path, config):
    config_file = tmp_path / "c.yaml"
    config_file.write_text("robot: {radius: 0.01}\n")
    tree_file = tmp_path / "t.yaml"
    tree_file.write_text("version: 1\nroot:\n  TurnBy: {angle: 400}\n")
    world = ("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [2, 0, 180]}\n"
             "obstacles:\n  - {position: [1, 0], colour: red, radius: -0.1}\n")
    messages = [refusal(lambda: load_config(config_file)),
                refusal(lambda: load_tree(tree_file, config)),
                refusal(lambda: parse_world_text(world, "w.yaml"))]
    assert messages[0].endswith("robot.radius: expected at least 0.05 m, got 0.01")
    assert messages[1].endswith("root.TurnBy.angle: expected at most 360 deg, got 400")
    assert messages[2].endswith("obstacles[0].radius: expected more than 0 m, got -0.1")


def test_a_tree_parameter_backed_by_the_config_has_the_configs_bounds(tmp_path, config):
    bounds = config.parameter("behaviours.verify_turn_angle")
    assert bounds.maximum is not None
    tree_file = tmp_path / "t.yaml"
    tree_file.write_text("version: 1\nroot:\n  VerifyEntrance: {step: "
                         f"{bounds.maximum + 1}}}\n")
    assert f"expected at most {bounds.maximum:g} deg" in refusal(
        lambda: load_tree(tree_file, config))


def test_the_wrong_kind_is_named_with_its_unit(tmp_path, config):
    config_file = tmp_path / "c.yaml"
    config_file.write_text("camera: {width: 640.5}\nrobot: {radius: fast}\n")
    assert "camera.width: expected a whole number in px, got 640.5" in refusal(
        lambda: load_config(config_file))
    tree_file = tmp_path / "t.yaml"
    tree_file.write_text("version: 1\nroot:\n  GoToGoal: {look: 3}\n")
    assert "root.GoToGoal.look: expected true or false, got 3" in refusal(
        lambda: load_tree(tree_file, config))
