"""Perception: the labelled real frames, accuracy on simulated frames, and bad clouds."""

from __future__ import annotations

import math
import os
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.perception import Perception
from franklin_bt.testing import FIRST_FRAMES, NOISELESS, world_from
from tests.scene_sensing import THREE_CYLINDERS

# Real lab frames are third-party data, not in the repository: FRANKLIN_REAL_FRAMES names
# their folder (.ci/run sets it); without it their tests are skipped and say so.
REAL = Path(os.environ.get("FRANKLIN_REAL_FRAMES", "")) if \
    os.environ.get("FRANKLIN_REAL_FRAMES") else None
LABELS = yaml.safe_load((REAL / "labels.yaml").read_text()) \
    if REAL is not None and (REAL / "labels.yaml").is_file() else {}
NO_FRAMES = "no real frames: set FRANKLIN_REAL_FRAMES to the folder of the lab's labelled frames"


@pytest.fixture(scope="module")
def perception(config):
    return Perception(config)


@pytest.mark.skipif(not LABELS, reason=NO_FRAMES)
@pytest.mark.parametrize("name", sorted(LABELS))
def test_real_frame_gets_its_label(perception, name):
    label = LABELS[name]
    result = perception.detect(cv2.imread(str(REAL / name)))
    assert result.garage_seen == label["garage"]
    if label["pillars"] is not None:
        assert len(result.pillars) == label["pillars"]


# The cylinders standing in the labelled frames (colour-stats.md measures their paint), by
# colour; everything else red, green or blue in them is the lab: chair seats and backs,
# table edges, clothes.
STANDING = {"garage_10.jpg": ["green", "red"], "garage_12.jpg": ["red"],
            "empty_00.jpg": ["green"]}


@pytest.mark.skipif(not LABELS, reason=NO_FRAMES)
@pytest.mark.parametrize("name", sorted(LABELS))
def test_real_frame_without_depth_reports_only_what_stands_on_the_floor(perception, name):
    """Image alone: the chairs and tables of the lab are rejected (above the horizon), and
    the cylinders on the floor are kept."""
    result = perception.detect(cv2.imread(str(REAL / name)))
    assert sorted(o.colour for o in result.obstacles) == STANDING.get(name, [])
    assert all(r.rule for r in result.rejected)


@pytest.mark.skipif(REAL is None, reason=NO_FRAMES)
def test_all_real_frames_are_present():
    """Where the folder is named, every labelled frame must be there: a partial copy
    would quietly test less."""
    assert len(LABELS) >= 40, f"{REAL}: expected the 40 or more labelled frames"


ARENA = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [1.8, 0.2, 170]}
obstacles:
  - {position: [0.9, -0.3], colour: red}
  - {position: [1.2, 0.45], colour: blue}
  - {position: [2.6, -0.5], colour: green}
"""


def frame_of(config, text, seed=1):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(text), config, seed=seed)
    sim.advance(FIRST_FRAMES)
    return sim, sim.get_rgb_image(), sim.get_point_cloud()


def test_objects_are_placed_where_the_world_put_them(config, perception):
    sim, image, cloud = frame_of(config, ARENA)
    result = perception.detect(image, cloud)
    world = sim.world
    assert result.garage_seen and len(result.pillars) == 2
    truth = {o.colour: (o.x, o.y) for o in world.obstacles}
    by_colour = {o.colour: o for o in result.obstacles}
    assert set(by_colour) == {"red", "green", "blue"}
    for colour, (tx, ty) in truth.items():
        ob = by_colour[colour]
        limit = 0.03 if math.hypot(tx, ty) <= 2 else 0.06
        assert math.hypot(ob.x - tx, ob.y - ty) < limit, colour
    pillars = sorted(world.garage.pillar_centres(world.garage_pose), key=lambda p: p[1])
    found = sorted(((p.x, p.y) for p in result.pillars), key=lambda p: p[1])
    for (tx, ty), (x, y) in zip(pillars, found, strict=True):
        assert math.hypot(x - tx, y - ty) < 0.03
    points = result.garage_points
    assert len(points) > 50
    parts = world.garage_parts().values()
    gaps = [min(r.distance(x, y) for r in parts) for x, y in points[::5]]
    assert np.median(gaps) < 0.02


def test_garage_points_keep_the_garage_when_many_of_its_pixels_carry_a_nearer_depth(
        perception):
    """Beside a near obstacle the yellow's edge pixels carry the obstacle's depth: 40 % of
    the yellow at 1.0 m, the garage's wall at 2.2 m. The points kept are the wall's whole
    width, not those about a centre between the two."""
    yellow = np.zeros((480, 640), np.uint8)
    yellow[200:260, 100:300] = 255
    cloud = np.full((480, 640, 3), np.nan, np.float32)
    columns = np.arange(100, 300)
    near = columns < 180
    forward = np.where(near, 1.0, 2.2)
    lateral = np.where(near, np.interp(columns, (100, 180), (0.2, -0.2)),
                       np.interp(columns, (180, 300), (0.3, -0.3)))
    robot = np.stack((forward, lateral, np.full(len(columns), 0.15)), axis=1)
    cloud[200:260, 100:300] = perception.camera.robot_to_optical(robot)[None, :, :]
    points = perception._garage_points(yellow, cloud)
    assert np.allclose(points[:, 0], 2.2, atol=0.01)
    assert points[:, 1].min() < -0.27 and points[:, 1].max() > 0.27


def test_red_is_found_at_both_ends_of_the_hue_circle(perception):
    image = np.full((480, 640, 3), 120, np.uint8)
    hsv = np.zeros((60, 40, 3), np.uint8)
    for hue, u in ((2, 100), (176, 400)):
        hsv[:] = (hue, 220, 160)
        image[200:260, u:u + 40] = cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR)
    result = perception.detect(image)
    assert sorted(round(o.blob.u) for o in result.obstacles if o.colour == "red") == [120, 420]


@pytest.mark.parametrize("cloud_kind", ["none", "all_nan", "empty", "wrong_shape", "shifted"])
def test_bad_clouds_degrade_to_seen_but_not_placed(config, perception, cloud_kind):
    _, image, cloud = frame_of(config, ARENA + NOISELESS)
    cloud = {"none": None, "all_nan": np.full_like(cloud, np.nan), "empty": np.empty((0, 3)),
             "wrong_shape": cloud[::2, ::2],
             "shifted": np.roll(cloud, (0, 60), axis=(0, 1))}[cloud_kind]
    result = perception.detect(image, cloud)
    assert result.garage_seen and len(result.pillars) == 2
    if cloud_kind != "shifted":
        assert not any(p.placed for p in result.pillars + result.obstacles)
        assert len(result.garage_points) == 0
    else:  # grossly misregistered: whatever is placed must still be on the floor, in range
        for p in result.pillars + result.obstacles:
            if p.placed:
                assert 0 < p.x < 4.5


def test_json_has_the_cli_fields(config, perception):
    _, image, cloud = frame_of(config, ARENA)
    data = perception.detect(image, cloud).to_json()
    assert set(data) == {"garage", "pillars", "obstacles", "rejected", "garage_points"}
    assert {"u", "v", "area", "x", "y"} <= set(data["pillars"][0])
    assert {"colour", "u", "v", "area", "x", "y"} <= set(data["obstacles"][0])
    assert set(perception.detect(image).to_json()["pillars"][0]) == {"u", "v", "area"}


def test_far_garage_is_seen_and_its_pillars_placed(config, perception):
    _, image, cloud = frame_of(config, "version: 1\nrobot: {pose: [0, 0, 0]}\n"
                                         "garage: {pose: [3.5, 0, 180]}\n")
    result = perception.detect(image, cloud)
    assert result.garage_seen and len(result.pillars) == 2
    # A D435's depth error at 3.3 m: its bias and correlated waves, up to 3 % of range
    # (2 % at 2 m, growing with range), which no averaging over the pillar removes.
    assert all(p.placed and abs(p.x - 3.275) < 0.10 for p in result.pillars)


def test_objects_cut_by_the_image_edge_start_no_landmark_and_update_a_known_one(config,
                                                                                perception):
    """A pillar cut by the edge is seen, not placed. An obstacle cut by it starts no
    landmark (the edge hides its width and often its top) but updates the one it matches:
    turned 10 deg toward it, the obstacle is whole and starts one, and the cut view then
    counts as another sight of it."""
    from franklin_bt.skills.mapping import WorldMap

    text = ("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.6, 0.45, 180]}\n"
            "obstacles:\n  - {position: [0.8, -0.43], colour: green}\n")
    sim, image, cloud = frame_of(config, text)
    cut_view = perception.detect(image, cloud)
    cut = [p for p in cut_view.pillars if p.blob.box[0] <= 2]
    assert cut and not any(p.placed for p in cut)
    green = [o for o in cut_view.obstacles if o.colour == "green"]
    assert green and green[0].blob.box[2] >= 638 and not green[0].whole
    world_map, start = WorldMap(config), Pose2D(0.0, 0.0, 0.0)
    world_map.add_view(cut_view, start)
    assert world_map.obstacles == []
    turned_pose = Pose2D(0.0, 0.0, math.radians(-10.0))
    turned = sim.renderer.render(turned_pose, 1, 0.0)
    whole_view = perception.detect(turned.bgr, turned.cloud())
    whole = [o for o in whole_view.obstacles if o.colour == "green"]
    assert whole and whole[0].blob.box[2] < 638 and whole[0].placed and whole[0].whole
    world_map.add_view(whole_view, turned_pose)
    world_map.add_view(cut_view, start)
    [landmark] = world_map.obstacles
    assert landmark.seen == 2 and math.hypot(landmark.x - 0.8, landmark.y + 0.43) < 0.05


def test_an_obstacle_with_the_garage_walls_depth_is_seen_not_placed(config, perception):
    """A red cylinder seen just past the end of the garage's side wall, with the wall's
    depth carried over its pixels (a cloud a few pixels off the colour frame at a turn's
    start): placed, it would stand on the wall, where the task puts no cylinder (0.5 m
    clear of the garage). It is seen, not placed; with its own depth, it is placed."""
    text = ("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [1.3, 0.0, 180]}\n"
            "obstacles:\n  - {position: [1.75, -0.5], colour: red}\n")
    _, image, cloud = frame_of(config, text + NOISELESS)
    red = perception.detect(image, cloud).obstacles
    assert len(red) == 1 and red[0].placed and math.hypot(red[0].x - 1.75, red[0].y + 0.5) < 0.03
    u0, v0, u1, v1 = red[0].blob.box
    bled, upper = np.array(cloud), slice(v0, v0 + 2 * (v1 - v0) // 3)
    bled[upper, u0 - 2:u1 + 2] = bled[upper, u0 - 12:u0 - 11]  # the pillar's, 10 px left
    result = perception.detect(image, bled)
    assert result.garage_seen and [(o.colour, o.placed) for o in result.obstacles] == \
        [("red", False)]




SLIVER_ARENA = """
version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [0.152057, -1.928043, 149.793574]}
obstacles:
  - {position: [-0.108942, -0.48688], colour: green}
  - {position: [-0.586245, -2.727429], colour: red}
  - {position: [-0.750646, -2.719379], colour: red}
  - {position: [0.116324, -0.57107], colour: green}
seed: 3012
"""


@pytest.mark.parametrize(("yaw", "index"), [(-1.8740100616791595, 549),
                                            (-1.8588169596578, 552)])
def test_a_sliver_beside_a_nearer_cylinder_takes_none_of_its_depth(config, perception, yaw,
                                                                   index):
    """Two red cylinders 2.8 m away show as a 5 px sliver beside a green one 0.5 m away.
    The sliver's edge pixels carry the green one's depth (the cloud sits 2 px off the
    image), and a median over the whole shrunk rectangle once placed a red obstacle at
    0.52 m and at 1.63 m, on the robot's way (two frames of a generated arena). Placed,
    it must stand where a red one does; too thin to sample past its edges, it is not."""
    from franklin_bt.core.geometry import Pose2D
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(SLIVER_ARENA), config)
    pose = Pose2D(0.0, 0.0, yaw)
    frame = sim.renderer.render(pose, index, index / config.camera.frame_rate)
    red = [o for o in perception.detect(frame.bgr, frame.cloud()).obstacles
           if o.colour == "red"]
    assert red  # seen
    truth = [pose.inverse_transform(o.x, o.y) for o in sim.world.obstacles if o.colour == "red"]
    for ob in red:
        if ob.placed:
            assert min(math.hypot(ob.x - x, ob.y - y) for x, y in truth) < 0.1, (ob.x, ob.y)


def test_two_cylinders_of_one_colour_one_behind_the_other_are_both_placed(config,
                                                                          perception):
    """In one blob, their points fall into two groups of range: each is placed where it
    stands. The old median put one obstacle between or at the front one, and the robot,
    rounding it, later drove into the one behind, never mapped."""
    text = ("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [4.5, 2.5, 0]}\n"
            "obstacles:\n  - {position: [0.8, 0.0], colour: red}\n"
            "  - {position: [1.25, 0.05], colour: red}\n")
    _, image, cloud = frame_of(config, text + NOISELESS)
    red = [o for o in perception.detect(image, cloud).obstacles if o.colour == "red"]
    assert len({o.blob for o in red}) == 1  # one blob in the image
    placed = sorted((o.x, o.y) for o in red if o.placed)
    assert len(placed) == 2
    for (x, y), (tx, ty) in zip(placed, [(0.8, 0.0), (1.25, 0.05)], strict=True):
        assert math.hypot(x - tx, y - ty) < 0.03


BESIDE = THREE_CYLINDERS + "  - {position: [2.0, -0.8], colour: red}\n"


@pytest.mark.parametrize("turn_deg", [-6.0, -3.0, 3.0])
def test_a_blob_whose_depth_is_what_stands_beside_it_is_not_placed(config, perception,
                                                                   turn_deg):
    """The colour frame from one heading, the cloud from a few degrees round (a push came
    between the captures): a blob's pixels then carry the depth of the wall or the garage
    beside the cylinder. An object stands in front of what is beside it, so such a blob is
    seen, not placed; what is placed stands where a cylinder does, seen from one of the
    two headings."""
    from franklin_bt.core.geometry import Pose2D
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(BESIDE + NOISELESS), config)
    colour_pose, cloud_pose = Pose2D(0.0, 0.0, 0.0), Pose2D(0.0, 0.0, math.radians(turn_deg))
    colour = sim.renderer.render(colour_pose, 10, 1.0)
    cloud = sim.renderer.render(cloud_pose, 11, 1.1).cloud()
    found = perception.detect(colour.bgr, cloud).obstacles
    assert len(found) >= 3  # every cylinder in view is still seen
    for ob in found:
        if ob.placed:
            truth = [p.inverse_transform(o.x, o.y) for o in sim.world.obstacles
                     if o.colour == ob.colour for p in (colour_pose, cloud_pose)]
            assert min(math.hypot(ob.x - x, ob.y - y) for x, y in truth) < 0.1, ob


def test_a_nearer_neighbours_depth_bled_into_a_blob_is_not_a_second_cylinder(config,
                                                                             perception):
    """A red cylinder half hidden by a nearer blue one: where the cloud sits a few pixels
    off the colour frame, the red blob's edge carries the blue one's depth, a sliver of
    points apart in range from the red's own. Split by range, the sliver was placed as a
    red cylinder where the blue one stands; no wider than the misregistration, it is what
    stands beside the blob, and only the red's own points place it."""
    text = ("version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [3.5, 1.5, 180]}\n"
            "obstacles:\n  - {position: [0.6, 0.0], colour: blue}\n"
            "  - {position: [1.3, -0.07], colour: red}\n")
    _, image, cloud = frame_of(config, text + NOISELESS)
    bits = perception.colour_bands(image)
    red_mask = perception.mask(bits, "red") > 0
    bled = np.array(cloud, dtype=np.float32)
    blue_depth = float(np.nanmedian(bled[..., 2][perception.mask(bits, "blue") > 0]))
    for v in np.nonzero(red_mask.any(axis=1))[0]:
        edge = np.nonzero(red_mask[v])[0][:5]  # the red's side toward the blue one
        bled[v, edge] *= blue_depth / bled[v, edge, 2:3]  # along each pixel's ray
    red = [o for o in perception.detect(image, bled).obstacles if o.colour == "red"]
    placed = [(o.x, o.y) for o in red if o.placed]
    assert placed, "the red cylinder is still placed"
    for x, y in placed:
        assert math.hypot(x - 1.3, y + 0.07) < 0.05, (x, y)
