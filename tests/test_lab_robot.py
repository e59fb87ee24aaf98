"""The lab adapter against a fake `robolab_turtlebot` with the real one's API and units."""

from __future__ import annotations

import importlib
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from franklin_bt.robot.interface import BumperEvent, ButtonEvent

FAKE = Path(__file__).parent / "fake_robolab"


@pytest.fixture
def ros(monkeypatch):
    """The fake module, importable as robolab_turtlebot, fresh for each test."""
    monkeypatch.syspath_prepend(str(FAKE))
    sys.modules.pop("robolab_turtlebot", None)
    module = importlib.import_module("robolab_turtlebot")
    yield module
    sys.modules.pop("robolab_turtlebot", None)


@pytest.fixture
def lab(ros, config):
    from franklin_bt.robot.lab import LabTurtlebot

    robot = LabTurtlebot(config)
    yield robot
    robot.close()


def fake(ros):
    return ros.instances[-1]


def test_missing_module_is_one_clear_line_and_exit_code_2(tmp_path):
    result = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "run", "park_visible",
                             "--robot", "turtlebot"], capture_output=True, text=True)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "robolab_turtlebot" in lines[0] and "Singularity" in lines[0]


def test_adapter_subscribes_to_colour_and_cloud_and_reads_the_messages_itself(lab, ros):
    bot = fake(ros)
    assert bot.flags == {"rgb": True, "depth": False, "pc": True}
    ros.sleep(0.3)  # the first cloud has arrived
    odometry = lab.get_odometry()
    assert odometry.dtype == float and odometry.shape == (3,)
    cloud = lab.get_point_cloud()
    assert cloud.dtype == np.float32 and cloud.shape == (480, 640, 3)
    assert np.isnan(cloud[0, 0, 2]) and cloud[300, 10, 2] == pytest.approx(1.5)
    assert lab.get_rgb_image().shape == (480, 640, 3)
    assert bot.conversions == {"rgb": 0, "pc": 0}  # the library's slow ones never ran
    assert lab.get_rgb_K()[0, 0] == 610.0


def test_one_message_is_one_array_with_its_stamp_and_a_new_one_is_new(lab, ros, config):
    bot = fake(ros)
    ros.sleep(0.3)
    image, cloud = lab.get_rgb_image(), lab.get_point_cloud()
    image_stamp, cloud_stamp = lab.get_rgb_stamp(), lab.get_point_cloud_stamp()
    assert lab.get_rgb_image() is image and lab.get_point_cloud() is cloud
    assert lab.get_rgb_stamp() == image_stamp
    # The stamp is the capture time: older than now by at least the topic's latency.
    now = ros.get_time()
    assert now - image_stamp.time >= config.simulator.colour_latency - 1e-6
    assert now - cloud_stamp.time >= config.simulator.cloud_latency - 1e-6
    ros.sleep(1.0 / config.camera.cloud_rate)
    assert lab.get_rgb_image() is not image and lab.get_point_cloud() is not cloud
    assert lab.get_rgb_stamp().seq > image_stamp.seq
    assert lab.get_point_cloud_stamp().seq == cloud_stamp.seq + 1
    assert bot.get_rgb_image() is not bot.get_rgb_image()  # the library: new arrays each call


def test_camera_intrinsics_from_the_robot_override_the_config(lab, config):
    from franklin_bt.core.camera_model import CameraModel

    camera = CameraModel.from_config(config, lab.get_rgb_K())
    assert (camera.fx, camera.fy, camera.cx, camera.cy) == (610.0, 611.0, 318.0, 243.0)


def test_speed_is_clamped_and_acceleration_limited_but_a_stop_is_immediate(lab, ros, config):
    bot = fake(ros)
    period = 1.0 / config.runner.tick_rate
    accel = config.robot.max_linear_accel
    ros.sleep(period)
    lab.cmd_velocity(5.0, 0.0)  # far above the Kobuki's 0.7 m/s
    ros.sleep(period)
    lab.cmd_velocity(5.0, 0.0)
    speeds = [c[1] for c in bot.commands]
    assert speeds[-1] <= config.robot.max_linear_speed
    assert speeds[-1] - speeds[-2] == pytest.approx(accel * period)
    lab.cmd_velocity(0.0, 0.0)
    assert bot.commands[-1][1:] == (0.0, 0.0)
    lab.cmd_velocity(float("nan"), 1.0)
    assert bot.commands[-1][1:] == (0.0, 0.0)


def test_bumper_press_stops_the_base_before_the_tree_hears_of_it(lab, ros):
    bot = fake(ros)
    heard: list[tuple[BumperEvent, tuple]] = []
    lab.register_bumper_event_cb(lambda e: heard.append((e, bot.commands[-1])))
    ros.sleep(0.1)
    lab.cmd_velocity(0.05, 0.0)
    bot.press_bumper(1)
    event, last_command = heard[0]
    assert event == BumperEvent(1, 1)
    assert last_command[1:] == (0.0, 0.0)


def test_button_events_arrive_as_interface_events(lab, ros):
    events: list[ButtonEvent] = []
    lab.register_button_event_cb(events.append)
    fake(ros).press_button(0)
    assert events == [ButtonEvent(0, 1)]


def test_watchdog_stops_the_base_when_a_tick_is_late(lab, ros, config):
    bot = fake(ros)
    lab.watchdog.close()  # checked here by hand, on the fake clock
    ros.sleep(0.1)
    lab.cmd_velocity(0.1, 0.0)
    late = config.lab.watchdog_late
    ros.sleep(1.0 / config.runner.tick_rate + late - 0.05)
    assert not lab.watchdog.check()
    assert bot.commands[-1][1] > 0
    ros.sleep(0.1)
    assert lab.watchdog.check()
    assert bot.commands[-1][1:] == (0.0, 0.0)
    assert lab.watchdog.trips == 1
    ros.sleep(0.1)
    lab.cmd_velocity(0.1, 0.0)  # the loop is back: driving again is allowed, from rest
    assert bot.commands[-1][1] > 0


def test_no_driver_is_a_clear_error_after_the_startup_timeout(ros, config):
    from franklin_bt.robot.lab import LabTurtlebot, RobotUnavailable

    original = ros.Turtlebot.__init__

    def silent(self, **flags):
        original(self, **flags)
        self.odometry = None

    ros.Turtlebot.__init__ = silent
    try:
        with pytest.raises(RobotUnavailable, match=r"no odometry .* bringup_realsense_D435"):
            LabTurtlebot(config)
    finally:
        ros.Turtlebot.__init__ = original


# -- whole missions on the fake robot: always stopped at the end ---------------------

def run_on_fake(ros, config, tmp_path, script=None, time_limit=5.0, record_dir=None):
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.missions.mission import run_on_lab_robot

    original = ros.Turtlebot.__init__

    def scripted(self, **flags):
        original(self, **flags)
        if script:
            script(self)

    ros.Turtlebot.__init__ = scripted
    try:
        outcome = run_on_lab_robot(resolve_tree("park_visible"), config, time_limit=time_limit,
                                   out_dir=tmp_path, stream=None, record_dir=record_dir)
    finally:
        ros.Turtlebot.__init__ = original
    return outcome, fake(ros)


def test_runner_ticks_on_ros_time_and_resends_the_velocity_every_tick(ros, config, tmp_path):
    outcome, bot = run_on_fake(ros, config, tmp_path, time_limit=2.0)
    assert outcome.reason == "time limit"
    assert outcome.ticks == pytest.approx(2.0 * config.runner.tick_rate, abs=1)
    times = [t for t, _, _ in bot.commands]
    gaps = np.diff(times[:outcome.ticks])
    assert np.all(gaps <= 1.0 / config.runner.tick_rate + 1e-6)
    assert bot.commands[-1][1:] == (0.0, 0.0)
    assert math.isclose(outcome.sim_time_s, 2.0, abs_tol=0.11)  # relative to the start


def test_a_lab_run_records_a_bag_on_ros_time(ros, config, tmp_path):
    import json

    from rosbags.rosbag1 import Reader

    bag = tmp_path / "lab.bag"
    outcome, _ = run_on_fake(ros, config, tmp_path, time_limit=2.0, record_dir=bag)
    with Reader(bag) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        start = reader.start_time * 1e-9
        runs = [json.loads(bytes(raw[4:]).decode()) for c, _, raw in reader.messages()
                if c.topic == "/franklin/run"]
    assert runs[0]["robot"] == "turtlebot" and runs[-1]["ticks"] == outcome.ticks
    assert start == pytest.approx(runs[0]["start_time"], abs=0.5) and start > 1e9  # ROS time
    assert counts["/franklin/ticks"] == outcome.ticks
    assert counts["/mobile_base/commands/velocity"] >= outcome.ticks
    # every colour frame the tree read, each once (this fake sends no cloud); its black
    # picture proves nothing about a frozen camera, so each is perceived in full, and in
    # 2 s of ROS time running at wall speed, numba's first calls included, a few are read
    assert counts["/camera/color/image_raw/compressed"] >= 1


def test_ros_shutdown_ends_the_mission_stopped(ros, config, tmp_path):
    def shut_down_soon(bot):
        bot.scripted.append((ros.get_time() + 1.0, lambda: setattr(bot, "shutting_down", True)))

    outcome, bot = run_on_fake(ros, config, tmp_path, shut_down_soon)
    assert outcome.reason == "shutdown"
    assert bot.commands[-1][1:] == (0.0, 0.0)


def test_ctrl_c_ends_the_mission_stopped(ros, config, tmp_path):
    def interrupt_soon(bot):
        bot.scripted.append((ros.get_time() + 1.0,
                             lambda: bot.fail_on.update(get_odometry=KeyboardInterrupt())))

    outcome, bot = run_on_fake(ros, config, tmp_path, interrupt_soon)
    assert outcome.reason == "interrupted"
    assert bot.commands[-1][1:] == (0.0, 0.0)


def test_an_exception_inside_a_tick_leaves_the_base_stopped(ros, config, tmp_path):
    def break_camera_soon(bot):
        bot.scripted.append((ros.get_time() + 1.0,
                             lambda: bot.fail_on.update(rgb_msg=RuntimeError("usb"))))

    with pytest.raises(RuntimeError, match="usb"):
        run_on_fake(ros, config, tmp_path, break_camera_soon)
    assert fake(ros).commands[-1][1:] == (0.0, 0.0)


# -- the lab adapter over a simulated robot, with real-shaped messages ----------------

@pytest.mark.slow
def test_a_whole_mission_through_the_adapter_parks_and_processes_each_frame_once(config):
    from franklin_bt.bench.lab import MissionWatch
    from franklin_bt.bt.runner import MissionRunner
    from franklin_bt.bt.tree_file import load_tree
    from franklin_bt.bt.tree_paths import resolve_tree
    from franklin_bt.robot.lab import LabTurtlebot
    from franklin_bt.robot.sim.robolab_fake import FakeRobolab
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    from franklin_bt.robot.sim.world import load_world

    sim = SimulatedTurtlebot(load_world("worlds/visible_entrance.yaml", config), config)
    fake = FakeRobolab(config, sim)
    lab = LabTurtlebot(config, module=fake)
    tree = load_tree(resolve_tree("park_visible"), config)
    watch = MissionWatch(lab, fake, sim, config, tree)  # presses the button, counts frames
    try:
        outcome = MissionRunner(tree, lab, config, out=None, time_limit=60.0,
                                before_tick=watch.before, after_tick=watch.after,
                                warm_up_first=True).run()
    finally:
        lab.close()
    sim.advance(0.5)
    assert outcome.reason == "parked" and sim.is_parked() and not sim.contacts
    assert fake.instances[0].commands[-1][1:] == (0.0, 0.0)
    processed = watch.processed  # colour frames perception processed, by stamp
    assert sum(processed.values()) > 100 and max(processed.values()) == 1  # none twice
    assert fake.instances[0].conversions == {"rgb": 0, "pc": 0}
    assert lab.watchdog.trips == 0


def test_a_frame_seen_again_is_not_new_and_old_pixels_for_long_are_frozen(
        lab, ros, config):
    import py_trees

    from franklin_bt.testing import sensing_tree

    tree, root, _ = sensing_tree(config, lab)
    perceive = root.children[1]
    storage = py_trees.blackboard.Blackboard.storage
    # a picture with structure: the scripted camera's default, all black, proves nothing
    fake(ros).image = np.random.default_rng(0).integers(0, 256, (480, 640, 3), np.uint8)
    ros.sleep(0.3)
    tree.tick()
    first = storage["/detections_time"]
    assert first == pytest.approx(lab.get_rgb_stamp().time)  # the capture time, not now
    assert perceive.feedback_message != "camera frozen"
    tree.tick()  # no new message since: the same frame, neither processed nor frozen
    assert perceive.feedback_message != "camera frozen"
    ros.sleep(1.0 / config.camera.frame_rate)
    tree.tick()  # a new message with the same picture: not used, not yet judged frozen
    assert perceive.feedback_message != "camera frozen"
    assert storage["/detections_time"] == first
    ros.sleep(config.safety.freeze_window)
    tree.tick()  # the same picture for longer than the window: the camera is frozen
    assert perceive.feedback_message == "camera frozen"
    assert storage["/detections_time"] == first
    assert storage["/frames"].to_json() == {"fresh": 1, "repeated": 1, "frozen": 1}
