"""Localise against the simulated TurtleBot."""


from __future__ import annotations

from py_trees.common import Status

from franklin_bt.testing import sensing_tree, world_from
from tests.scene_sensing import WORLD


def test_localise_waits_for_odometry_then_publishes_the_filtered_pose(config):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(WORLD), config)
    tree, root, reader = sensing_tree(config, sim)
    tree.tick()
    assert root.children[0].status == Status.RUNNING  # no odometry yet at t = 0
    for _ in range(10):
        sim.cmd_velocity(0.1, 0.0)
        sim.clock.sleep(0.1)
        tree.tick()
    assert root.status == Status.SUCCESS
    assert abs(reader.pose.x - sim.pose.x) < 0.01


def test_the_pose_history_turns_with_the_wheels_at_a_turns_start(config):
    """Between two captures a tenth of a second apart, perception carries the cloud by
    the pose history's motion. The filter, predicting from the command, runs ahead of the
    base as a turn starts; the history holds the readings, and its turn over each tick
    is the robot's own to a tenth of a degree (the filter's is 0.3 deg off here)."""
    import math

    import py_trees

    from franklin_bt.core.geometry import wrap_angle
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    from franklin_bt.testing import NOISELESS

    sim = SimulatedTurtlebot(world_from(WORLD + NOISELESS), config)
    tree, _, _ = sensing_tree(config, sim)
    worst = 0.0
    for tick in range(16):
        if tick >= 5:  # the turn starts, commanded on every tick as the tree does
            sim.cmd_velocity(0.0, 0.9)
            py_trees.blackboard.Blackboard.storage["/cmd_sent"] = (0.0, 0.9)
        sim.clock.sleep(0.1)
        tree.tick()
        history = py_trees.blackboard.Blackboard.storage["/pose_history"]
        if tick >= 6:
            now = sim.get_odometry_stamp().time
            then = now - 0.1
            turned = -history.motion(then, now).yaw
            truth = wrap_angle(sim.pose_at(now).yaw - sim.pose_at(then).yaw)
            worst = max(worst, abs(math.degrees(turned - truth)))
    assert worst < 0.1


def test_a_message_is_gone_once_the_leaf_has_moved_on(config):
    """"waiting for odometry" is said while there is none, and not for the rest of the run."""
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(WORLD), config)
    tree, root, _ = sensing_tree(config, sim)
    tree.tick()
    localise = root.children[0]
    assert localise.feedback_message == "waiting for odometry"
    for _ in range(3):
        sim.clock.sleep(0.1)
        tree.tick()
    assert localise.status == Status.SUCCESS and localise.feedback_message == ""
