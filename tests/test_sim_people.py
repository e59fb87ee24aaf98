"""Walkers in the simulator: the world file's `people:`, their walk, their way of giving
way, their picture in colour and depth, and contacts with them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.errors import InputError
from franklin_bt.robot.sim.people import Stance
from franklin_bt.robot.sim.world import parse_world_text, world_to_dict
from franklin_bt.testing import NOISELESS
from tests.scene_blind_drive import BlindDrive

HEAD = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [4.0, 3.0, 180]}\n"


def walking(people: str, sensors: str = NOISELESS) -> str:
    return HEAD + "people:\n" + people + sensors


def walker_at(sim, index: int = 0) -> tuple[float, float]:
    motion = sim.crowd.motions[index]
    return motion.x, motion.y


def test_a_walker_keeps_to_the_world_files_timing(make_sim):
    sim = make_sim(walking("  - {path: [[1, 2], [3, 2], [3, 4]], speed: 1.0, start: 1.0, "
                           "waits: [0, 0.5, 0]}\n"))
    sim.advance(2.0)
    assert walker_at(sim) == (1.0, 2.0)  # the start button starts their clock
    sim.press_button(0)
    sim.advance(1.5)  # 1 s waiting to set off, then 0.5 m
    assert np.allclose(walker_at(sim), (1.5, 2.0), atol=1e-6)
    sim.advance(1.5)  # 1.5 m more: 2 s walked, 0.5 s stood at the corner
    assert np.allclose(walker_at(sim), (3.0, 2.0), atol=1e-6)
    sim.advance(1.0)
    assert np.allclose(walker_at(sim), (3.0, 2.5), atol=1e-6)
    sim.advance(5.0)
    assert np.allclose(walker_at(sim), (3.0, 4.0), atol=1e-6)  # stays at the end


def test_a_repeating_walker_walks_back_and_forth(make_sim):
    sim = make_sim(walking("  - {path: [[1, 2], [3, 2]], speed: 0.5, repeat: true}\n"))
    sim.press_button(0)
    sim.advance(6.0)  # 4 s out, 2 s back
    assert np.allclose(walker_at(sim), (2.0, 2.0), atol=1e-6)
    assert sim.crowd.motions[0].direction == -1


def test_legs_swing_apart_while_walking_and_stand_together(config):
    world = parse_world_text(walking("  - {path: [[1, 2], [3, 2]]}\n"), config=config)
    walker = world.people[0]
    step = config.simulator.step_length

    def feet(stance):
        shins = [s for s in stance.solids(walker, step) if s.shape == "cylinder"
                 and s.z0 == 0.0]
        return sorted(s.frame.x for s in shins)

    standing = feet(Stance(2.0, 2.0, 0.0, 0.1, walking=False))
    assert standing[0] == standing[1] == 2.0
    setting_off = feet(Stance(2.0, 2.0, 0.0, 0.0, walking=True))
    assert setting_off[1] - setting_off[0] == pytest.approx(0.0, abs=1e-9)
    mid_stride = feet(Stance(2.0, 2.0, 0.0, step / 2, walking=True))
    assert mid_stride[1] - mid_stride[0] == pytest.approx(0.75 * step)  # shins at 3/4


def test_a_walker_sets_off_and_turns_with_no_foot_behind_where_they_stood(make_sim):
    """Stood with their back to the robot, 0.42 m off: setting off they put no foot down
    behind them, so they walk away without touching it; after the turn at the corner no
    foot lies back across the corner either."""
    sim = make_sim(walking("  - {path: [[-0.42, 0.0], [-2.0, 0.0], [-2.0, 2.0]], start: 0.5, "
                           "speed: 1.1}\n"))
    sim.press_button(0)
    before_corner, after_corner = [], []
    for _ in range(60):
        sim.advance(0.05)
        stance = sim.crowd.stances()[0]
        shins = [s.frame for s, _ in sim.crowd.solids((stance,))
                 if s.shape == "cylinder" and s.z0 == 0.0]
        (before_corner if stance.y == 0.0 else after_corner).append(shins)
    assert len(after_corner) > 10
    assert max(f.x for shins in before_corner for f in shins) <= -0.42 + 1e-9
    assert min(f.y for shins in after_corner for f in shins) >= -1e-9
    assert sim.contacts == []


def test_a_walker_stands_while_the_robot_is_where_their_next_step_lands(make_sim, config):
    """Across the robot's front, 0.4 m ahead: they stop short of it and wait; once the
    robot has backed away they walk on."""
    sim = make_sim(walking("  - {path: [[0.4, -2.0], [0.4, 2.0]], speed: 1.0}\n"))
    sim.press_button(0)
    sim.advance(3.0)
    x, y = walker_at(sim)
    landing = y + config.simulator.step_length / 2
    assert -1.0 < y < 0.0
    assert math.hypot(0.4, landing) - config.robot.radius < config.simulator.give_way
    sim.advance(2.0)
    assert walker_at(sim) == (x, y)  # still waiting
    for _ in range(30):
        sim.cmd_velocity(-0.2, 0.0)
        sim.advance(0.1)
    sim.advance(2.0)
    assert walker_at(sim)[1] > 0.5
    assert sim.contacts == []


def test_a_walker_shows_in_colour_and_depth_where_they_are(make_sim, config):
    sim = make_sim(walking("  - {path: [[1.5, -1.0], [1.5, 1.0]], speed: 0.5, "
                           "legs: [105, 150, 120]}\n"))
    sim.press_button(0)
    sim.advance(2.05)  # at (1.5, 0.0), straight ahead
    camera = CameraModel.from_config(config)

    def standing_ahead() -> np.ndarray:
        """Points 0.1-0.8 m above the floor within 0.2 m of the robot's line."""
        cloud = np.asarray(sim.get_point_cloud()).reshape(-1, 3)
        points = camera.optical_to_robot(cloud[np.isfinite(cloud[:, 2])].astype(float))
        return points[(points[:, 2] > 0.1) & (points[:, 2] < 0.8) & (abs(points[:, 1]) < 0.2)]

    legs = standing_ahead()
    assert len(legs) > 500 and 1.3 < np.median(legs[:, 0]) < 1.6  # the legs, 1.42 and 1.58 m
    sim.advance(1.0)  # 0.5 m to the left, the trailing leg at 0.3 m: the way ahead is clear
    assert len(standing_ahead()) < 20


def test_driving_into_a_standing_walker_is_a_contact_with_a_person(make_sim):
    sim = make_sim(walking("  - {path: [[0.8, -0.2], [0.8, 1.0]], start: 0, "
                           "waits: [60, 0]}\n"))
    sim.press_button(0)
    for _ in range(40):
        sim.cmd_velocity(0.3, 0.0)
        sim.advance(0.1)
    assert [(c.object, c.name) for c in sim.contacts] == [("person", "walker 0")]
    assert sim.pose.x < 0.65  # held by the leg nearer the robot, at x = 0.72


@pytest.mark.parametrize("people, key, words", [
    ("  - {path: [[1, 2], [3, 2]], speed: 2.0}\n", "people[0].speed", "at most 1.6"),
    ("  - {path: [[1, 2]]}\n", "people[0].path", "at least 2 waypoints"),
    ("  - {path: [[1, 2], [3, 2]], waits: [1]}\n", "people[0].waits", "a list of 2"),
    ("  - {path: [[1, 2], [3, 2]], legs: plaid}\n", "people[0].legs", "a colour name"),
    ("  - {path: [[1, 2], [3, 2]], pace: 1}\n", "people[0].pace", "unknown key"),
    ("  - {path: [[2, 3], [6, 3]]}\n", "people[0].path[1]", "through the garage"),
    ("  - {path: [[-1, 0], [1, 0]]}\n", "people[0].path[1]", "through the robot"),
])
def test_a_bad_walker_is_refused_naming_the_key(config, people, key, words):
    with pytest.raises(InputError) as error:
        parse_world_text(walking(people), source="lab.yaml", config=config)
    message = str(error.value)
    assert "lab.yaml" in message and key in message and words in message, message


def test_walkers_are_written_back_with_every_setting(config):
    world = parse_world_text(walking("  - {path: [[1, 2], [3, 2]], speed: 0.8}\n"),
                             config=config)
    data = world_to_dict(world)
    assert data["people"][0]["speed"] == 0.8 and data["people"][0]["legs"] == "denim"
    import yaml
    again = parse_world_text(yaml.safe_dump(data), config=config)
    assert again.people == world.people


def test_the_emergency_stop_catches_a_person_stepping_into_the_corridor(make_sim, config):
    """A walker at 1.2 m/s steps into the robot's way 0.5 m ahead of a robot driving blind
    at 0.3 m/s, on the default D435 camera, and stands there: the stop holds the robot
    off."""
    sim = make_sim(HEAD + "people:\n  - {path: [[1.5, -1.5], [1.5, 0.0], [1.5, 1.5]], "
                   "speed: 1.2, start: 2.25, waits: [0, 5.0, 0]}\n")
    drive = BlindDrive(sim, config)
    sim.press_button(0)
    crossed_at = None
    for _ in range(50):  # 5 s: the walker stands in the way from 3.5 s on
        drive.step()
        if crossed_at is None and abs(walker_at(sim)[1]) < 0.01:
            crossed_at = sim.pose.x
    assert crossed_at is not None and 0.9 < crossed_at < 1.1  # stepped in 0.4-0.6 m ahead
    assert drive.guard.stops > 0
    assert sim.contacts == []
    assert abs(sim.speed) < 0.01
