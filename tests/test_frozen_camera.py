"""A frozen camera is the same picture of a view with structure for longer than the window;
a uniform, dark or saturated view, or a still robot in a still scene, is not one."""

from __future__ import annotations

import numpy as np
import pytest

from franklin_bt.skills.frozen_camera import FRESH, FROZEN, REPEATED, FrozenCamera
from franklin_bt.testing import world_from

PERIOD = 1.0 / 30.0  # s between colour frames


def verdicts(config, pictures) -> list[str]:
    camera = FrozenCamera(config)
    return [camera.judge(p, k * PERIOD) for k, p in enumerate(pictures)]


def test_the_same_structured_picture_is_repeated_then_frozen_after_the_window(config):
    picture = np.random.default_rng(1).integers(0, 256, (480, 640, 3), np.uint8)
    out = verdicts(config, [picture] * 20)
    window_frames = int(config.safety.freeze_window / PERIOD)
    assert out[0] == FRESH
    assert set(out[1:window_frames + 1]) == {REPEATED}
    assert set(out[window_frames + 2:]) == {FROZEN}


@pytest.mark.parametrize("level", [0, 3, 128, 255])
def test_a_uniform_dark_or_saturated_view_is_never_frozen(config, level):
    flat = np.full((480, 640, 3), level, np.uint8)
    assert set(verdicts(config, [flat] * 30)) == {FRESH}


def test_a_picture_that_changes_is_fresh_and_ends_a_run(config):
    rng = np.random.default_rng(2)
    a, b = (rng.integers(0, 256, (480, 640, 3), np.uint8) for _ in range(2))
    out = verdicts(config, [a] * 15 + [b] + [b])
    assert out[14] == FROZEN and out[15] == FRESH and out[16] == REPEATED


def test_a_still_robot_in_a_still_scene_sees_no_frozen_frame(config):
    """The simulated sensor's grain, like a real sensor's noise, tells two pictures of an
    unchanging view apart."""
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(
        "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.2, 0, 180]}\n"
        "obstacles: [{position: [0.7, 0.3], colour: red}]\n"), config)
    camera = FrozenCamera(config)
    sim.advance(0.5)  # the first frames have arrived
    stamps = set()
    for _ in range(60):  # two seconds at rest, every frame
        sim.advance(PERIOD)
        image, stamp = sim.get_rgb_image(), sim.get_rgb_stamp()
        if stamp not in stamps:
            stamps.add(stamp)
            camera.judge(image, stamp.time)
    assert camera.counts.frozen == 0 and camera.counts.repeated == 0
    assert camera.counts.fresh == len(stamps) >= 50
