"""A turn the odometry did not see, told from the camera: caught when the view turned
beyond what the wheels say, not when they agree, and not when nothing coloured is seen;
a cloud captured on the other side of a push places nothing."""

from __future__ import annotations

import math

import pytest

from franklin_bt.core.camera_model import CameraModel
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.perception import Perception
from franklin_bt.skills.pose_history import PoseHistory
from franklin_bt.skills.unseen_motion import UnseenMotion
from franklin_bt.testing import NOISELESS, world_from
from tests.scene_sensing import THREE_CYLINDERS as SCENE

EMPTY = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [-2.0, 0.0, 0]}\n"


def _checker(config) -> UnseenMotion:
    camera = CameraModel.from_config(config)
    return UnseenMotion(config, camera)


def _history(*poses: tuple[float, Pose2D]) -> PoseHistory:
    history = PoseHistory(1.0)
    for t, pose in poses:
        history.add(t, pose)
    return history


def _check_pair(config, text: str, before: Pose2D, after: Pose2D, odometry_after: Pose2D):
    """The second of two views, from `before` then `after`, checked against odometry
    that says the robot went from `before` to `odometry_after`."""
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(text + NOISELESS), config)
    perception = Perception(config, sim.renderer.camera)
    first, second = (perception.colour_bands(sim.renderer.render(before, 30, 1.0).bgr),
                     perception.colour_bands(sim.renderer.render(after, 33, 1.1).bgr))
    checker = _checker(config)
    history = _history((1.0, before), (1.1, odometry_after))
    assert checker.check(first, 1.0, history) is None  # nothing to compare with yet
    return checker.check(second, 1.1, history)


@pytest.mark.parametrize("turn_deg", [-5.0, 3.0])
def test_a_turn_the_wheels_did_not_see_is_caught(config, turn_deg):
    before, after = Pose2D(0.0, 0.0, 0.0), Pose2D(0.0, 0.0, math.radians(turn_deg))
    assert _check_pair(config, SCENE, before, after, before) == (1.0, 1.1)  # odometry: none


@pytest.mark.parametrize("turn_deg", [0.0, 6.0, -15.0])
def test_a_turn_the_odometry_saw_is_not_caught(config, turn_deg):
    """The earlier view is turned by the odometry's turn before the two are compared:
    columns near the edge move more than those in the middle, and 15 deg is 160 px."""
    before, after = Pose2D(0.0, 0.0, 0.3), Pose2D(0.0, 0.0, 0.3 + math.radians(turn_deg))
    assert _check_pair(config, SCENE, before, after, after) is None


def test_a_view_turned_right_round_tells_nothing(config):
    """Odometry says the robot turned 170 deg between two frames: no column of the first
    is in the second, and there is nothing to compare."""
    before, after = Pose2D(0.0, 0.0, 0.0), Pose2D(0.0, 0.0, math.radians(170.0))
    assert _check_pair(config, SCENE, before, before, after) is None


def test_nothing_coloured_in_view_tells_nothing(config):
    before, after = Pose2D(0.0, 0.0, 0.0), Pose2D(0.0, 0.0, math.radians(5.0))
    assert _check_pair(config, EMPTY, before, after, before) is None


def test_a_cloud_captured_before_a_push_places_nothing(config):
    """Perceive with the simulator's latency: pushed 5 deg round while standing still, the
    robot's next colour frames come with clouds captured before the push, and are seen
    but not placed; once a cloud from after it arrives, the cylinders are placed again."""
    import py_trees

    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    from franklin_bt.testing import sensing_tree

    sim = SimulatedTurtlebot(world_from(SCENE + NOISELESS), config)
    tree, _, reader = sensing_tree(config, sim)
    storage = py_trees.blackboard.Blackboard.storage
    for _ in range(6):
        sim.clock.sleep(0.1)
        tree.tick()
    assert any(o.placed for o in reader.detections.obstacles)
    sim._push(0.0, 0.0, math.radians(5.0))
    pushed_at = sim.time
    unplaced = placed_again = 0
    for _ in range(6):
        sim.clock.sleep(0.1)
        tree.tick()
        seen = reader.detections.obstacles
        cloud_time = sim.get_point_cloud_stamp().time
        if storage["/detections_time"] > pushed_at and cloud_time < pushed_at:
            assert seen and not any(o.placed for o in seen)
            unplaced += 1
        elif cloud_time > pushed_at and any(o.placed for o in seen):
            placed_again += 1
    assert unplaced >= 1 and placed_again >= 1
