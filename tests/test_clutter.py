"""The lab's clutter in world files: validated like every section, drawn in colour and depth
where its solids are, touched where the robot's body reaches, driven over where flat; and
the day's light: a colour temperature that tints, a gradient that darkens the floor."""

from __future__ import annotations

import math

import numpy as np
import pytest

from franklin_bt.core.errors import InputError
from franklin_bt.core.geometry import Pose2D
from franklin_bt.robot.sim.rendering import MATERIALS
from franklin_bt.robot.sim.world import parse_world_text, world_to_dict
from franklin_bt.testing import NOISELESS, world_from

BASE = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [3.0, 2.5, 180]}
"""


def with_clutter(items: str, extra: str = "") -> str:
    return BASE + "clutter:\n" + items + extra + NOISELESS


def error_of(text: str) -> str:
    with pytest.raises(InputError) as err:
        parse_world_text(text, "lab.yaml")
    return str(err.value)


@pytest.mark.parametrize(("item", "key", "expected"), [
    ("{kind: chair, pose: [1, 1, 0], seat_heigt: 0.5}", "clutter[0].seat_heigt",
     "unknown key"),
    ("{kind: sofa, pose: [1, 1, 0]}", "clutter[0].kind", "expected one of chair, table"),
    ("{kind: chair, pose: [1, 1, 0], colour: purple}", "clutter[0].colour",
     "expected a colour name"),
    ("{kind: box, pose: [1, 1, 0], colour: [200, 10, 10]}", "clutter[0].colour[0]",
     "at most 179"),
    ("{kind: box, pose: [1, 1, 0], size: [0.4, 0.3]}", "clutter[0].size",
     "a list of 3 numbers"),
    ("{kind: table, pose: [1, 1, 0], height: 5}", "clutter[0].height", "at most 1.5"),
    ("{kind: person}", "clutter[0].pose", "required key is missing"),
    ("{kind: box, pose: [0.1, 0, 0]}", "clutter[0].pose", "overlaps the robot"),
    ("{kind: box, pose: [3.0, 2.5, 0]}", "clutter[0].pose", "overlaps the garage"),
])
def test_a_bad_item_is_one_line_naming_its_key(item, key, expected):
    message = error_of(with_clutter(f"  - {item}\n"))
    assert "lab.yaml:" in message and key in message and expected in message
    assert "\n" not in message


def test_an_unknown_light_key_is_refused_by_name():
    message = error_of(BASE + "light: {temperature: 5000}\n")
    assert "light.temperature: unknown key" in message


def test_a_tape_under_the_robot_is_no_overlap_it_is_driven_over():
    world = world_from(with_clutter("  - {kind: tape, pose: [0, 0, 90]}\n"))
    assert world.clutter[0].kind == "tape"


def test_clutter_and_light_are_written_back_as_read():
    text = with_clutter("  - {kind: chair, pose: [1.5, -1.0, 30], colour: wood_orange}\n"
                        "  - {kind: box, pose: [-1.0, 1.0, 0], colour: [100, 200, 150]}\n",
                        "light: {colour_temperature: 5200, gradient: 0.05,"
                        " gradient_direction: 45}\n")
    world = world_from(text)
    import yaml
    again = parse_world_text(yaml.safe_dump(world_to_dict(world)), "again.yaml")
    assert again.clutter == world.clutter and again.light == world.light
    assert again.clutter[1].settings["colour"] == (100.0, 200.0, 150.0)


# -- drawn in colour and depth ---------------------------------------------------------

def test_a_chair_ahead_shows_its_seat_at_seat_height_and_its_legs_on_the_floor(make_sim):
    sim = make_sim(with_clutter("  - {kind: chair, pose: [1.6, 0, 180], colour: chair_red}\n"))
    frame = sim.renderer.render(Pose2D(0, 0, 0))
    materials = frame.ground_truth_materials()
    seat = sim.renderer.material("chair_red")
    legs = sim.renderer.material("metal")
    cloud = frame.cloud()
    cam = sim.renderer.camera
    seat_points = cam.optical_to_robot(cloud[materials == seat].astype(float))
    leg_points = cam.optical_to_robot(cloud[materials == legs].astype(float))
    assert len(seat_points) > 500 and len(leg_points) > 50
    # the seat slab, 0.41-0.45 m, and the back above it, out of the top of the view
    assert seat_points[:, 2].min() > 0.40
    assert seat_points[:, 2].max() > 0.5 and (materials[0] == seat).any()
    # the legs reach the floor; the nearest stand the seat's half less their inset nearer
    assert leg_points[:, 2].min() < 0.05
    assert np.percentile(leg_points[:, 0], 2) == pytest.approx(1.6 - 0.21 + 0.03 - 0.012,
                                                              abs=0.02)


def test_a_tape_is_painted_flat_on_the_floor(make_sim):
    sim = make_sim(with_clutter("  - {kind: tape, pose: [1.2, 0, 90], colour: tape_yellow}\n"))
    frame = sim.renderer.render(Pose2D(0, 0, 0))
    tape = frame.ground_truth_materials() == sim.renderer.material("tape_yellow")
    cam = sim.renderer.camera
    points = cam.optical_to_robot(frame.cloud()[tape].astype(float))
    assert len(points) > 100
    assert np.abs(points[:, 2]).max() < 0.01
    assert np.median(points[:, 0]) == pytest.approx(1.2, abs=0.02)


def test_a_table_shows_its_edge_colour_up_at_table_height(make_sim):
    sim = make_sim(with_clutter("  - {kind: table, pose: [3.6, 0, 90], edge: table_yellow}\n"))
    frame = sim.renderer.render(Pose2D(0, 0, 0))
    materials = frame.ground_truth_materials()
    cam = sim.renderer.camera
    edge = cam.optical_to_robot(frame.cloud()[materials == sim.renderer.material(
        "table_yellow")].astype(float))
    wood = cam.optical_to_robot(frame.cloud()[materials == sim.renderer.material(
        "wood_brown")].astype(float))
    assert len(edge) > 100 and len(wood) > 100
    assert edge[:, 2].min() > 0.70 and edge[:, 2].max() < 0.76
    assert wood[:, 2] == pytest.approx(0.72, abs=0.005)  # the top seen from below


def test_without_clutter_or_light_the_frame_is_the_same_as_with_neutral_light(make_sim):
    plain = make_sim(BASE + NOISELESS, seed=4).renderer.render(Pose2D(0, 0, 0.6))
    neutral = make_sim(BASE + "light: {colour_temperature: 6500, gradient: 0}\n" + NOISELESS,
                       seed=4).renderer.render(Pose2D(0, 0, 0.6))
    assert np.array_equal(plain.bgr, neutral.bgr)


def floor_mean_bgr(make_sim, light: str, heading: float = 0.0) -> np.ndarray:
    sim = make_sim(BASE + light + NOISELESS, seed=4)
    frame = sim.renderer.render(Pose2D(0, 0, heading))
    floor = frame.ground_truth_materials() == MATERIALS.index("floor")
    return frame.bgr[floor].astype(float).mean(axis=0)


def test_a_warm_light_tints_the_frame_yellowish_and_a_cold_one_bluish(make_sim):
    warm = floor_mean_bgr(make_sim, "light: {colour_temperature: 4000}\n")
    neutral = floor_mean_bgr(make_sim, "")
    cold = floor_mean_bgr(make_sim, "light: {colour_temperature: 9000}\n")
    red_over_blue = [c[2] / c[0] for c in (warm, neutral, cold)]
    assert red_over_blue[0] > 1.2 * red_over_blue[1] > 1.2 * red_over_blue[2]


def test_the_floor_darkens_along_the_gradient(make_sim):
    light = "light: {gradient: 0.1, gradient_direction: 0}\n"
    toward = floor_mean_bgr(make_sim, light, 0.0).sum()
    away = floor_mean_bgr(make_sim, light, math.pi).sum()
    plain = floor_mean_bgr(make_sim, "", math.pi).sum()
    assert away == pytest.approx(plain, rel=1e-6)  # behind the origin: full light
    assert toward < 0.95 * plain


# -- bodies for contacts ----------------------------------------------------------------

def drive(sim, linear, seconds):
    for _ in range(round(seconds / 0.1)):
        sim.cmd_velocity(linear, 0.0)
        for _ in range(10):
            sim.step()


def test_driving_into_a_persons_leg_is_a_clutter_contact_that_stops_the_robot(make_sim, config):
    sim = make_sim(with_clutter("  - {kind: person, pose: [1.0, 0.08, 0]}\n"))
    drive(sim, 0.3, 5.0)
    assert [c.object for c in sim.contacts][:1] == ["clutter"]
    assert sim.pose.x < 1.0 - 0.06 - config.robot.radius + 0.01


def test_the_robot_drives_under_a_table_between_its_legs_and_over_a_tape(make_sim):
    sim = make_sim(with_clutter("  - {kind: table, pose: [1.2, 0, 0]}\n"
                                "  - {kind: tape, pose: [0.6, 0, 90]}\n"))
    drive(sim, 0.3, 6.0)
    assert sim.contacts == [] and sim.pose.x > 1.7
