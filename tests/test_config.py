"""Parameters: every default has a unit and a reason; overrides are checked by name and kind."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from franklin_bt.core.config import load_config, world_defaults
from franklin_bt.core.errors import InputError


def test_every_parameter_has_a_unit_and_a_reason_not_a_citation():
    citation = re.compile(r"task\.md|write-up|issue \d|session", re.IGNORECASE)
    for config in (load_config(), world_defaults()):
        items = config.items()
        assert len(items) > 10
        for name, p in items:
            assert p.unit, name
            assert len(p.why.split()) >= 4 and not citation.search(p.why), (name, p.why)


def test_the_parameter_files_keep_to_the_line_length():
    for path in (Path(__file__).parent.parent / "franklin_bt" / "params").glob("*.yaml"):
        long = [n for n, line in enumerate(path.read_text().splitlines(), 1) if len(line) > 100]
        assert not long, f"{path.name}: lines {long}"


def test_override_replaces_only_the_named_value(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("robot:\n  radius: 0.18\ncamera: {fx: 600.0}\n")
    c = load_config(f)
    assert c.robot.radius == 0.18 and c.camera.fx == 600.0
    assert c.robot.height == load_config().robot.height


@pytest.mark.parametrize(("text", "message"), [
    ("robot: {radius: fast}\n", "c.yaml:1: robot.radius: expected a number in m"),
    ("robot: {radius: [1, 2]}\n", "robot.radius: expected a number"),
    ("camera: {width: 640.5}\n", "camera.width: expected a whole number"),
    ("robto: {radius: 0.2}\n", "c.yaml:1: robto: unknown parameter"),
    ("robot: 3\n", "robot: expected a section"),
])
def test_bad_override_is_refused(tmp_path, text, message):
    f = tmp_path / "c.yaml"
    f.write_text(text)
    with pytest.raises(InputError, match=message.replace("[", r"\[")):
        load_config(f)


def test_the_lab_robot_runs_on_the_robot_software_parameters_only(tmp_path):
    from franklin_bt.core.config import robot_only

    both = tmp_path / "both.yaml"
    both.write_text("robot: {radius: 0.18}\nsimulator: {physics_rate: 200.0}\n")
    lab = robot_only(load_config(both))  # one user file may serve both robots
    assert lab.robot.radius == 0.18 and lab.lab.watchdog_late > 0
    for section in ("simulator", "colours", "generator", "bench"):
        with pytest.raises(AttributeError, match=section):
            getattr(lab, section)


def test_the_results_configs_turn_on_the_rules_their_suites_measure():
    """The config files that results/README.md's commands name load, and set what their
    columns say they set."""
    results = Path(__file__).parent.parent / "results"
    movers = load_config(results / "forget-movers.yaml").obstacle_layer
    memory = load_config(results / "cell-memory.yaml").obstacle_layer
    default = load_config().obstacle_layer
    assert movers.forget_movers and not default.forget_movers
    assert memory.cell_memory == 10.0 and default.cell_memory == 0.0
    assert not memory.forget_movers
    assert movers.cell_memory == 0.0  # rule 5's column was measured with rule 6 off
