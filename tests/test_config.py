"""Parameters: every default has a unit and a reason; overrides are checked by name and kind."""

from __future__ import annotations

import pytest

from franklin_bt.config import load_config, world_defaults
from franklin_bt.errors import InputError


def test_every_parameter_has_a_unit_and_a_reason():
    for config in (load_config(), world_defaults()):
        items = config.items()
        assert len(items) > 10
        for name, p in items:
            assert p.unit and len(p.why) > 5, name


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
