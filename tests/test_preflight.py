"""`franklin check --robot turtlebot` against the fake robolab fed by the simulator: a
healthy robot passes every line, a camera that stops and a cloud that arrives late fail
on their own lines, and the hands-on lines follow what the person at the robot does."""

from __future__ import annotations

import subprocess
import sys

import pytest

from franklin_bt.core.config import load_config
from franklin_bt.missions.preflight import preflight
from franklin_bt.robot.sim.robolab_fake import FakeRobolab
from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
from franklin_bt.testing import world_from

STANDING = """version: 1
robot: {pose: [0, 0, 0]}
garage: {pose: [1.6, 0, 180]}
"""


def robolab(config, extra: str = "") -> FakeRobolab:
    return FakeRobolab(config, SimulatedTurtlebot(world_from(STANDING + extra, config=config),
                                                  config, seed=1))


def verdicts(lines) -> dict[str, str]:
    return {line.item: line.verdict for line in lines}


def test_a_healthy_robot_passes_and_the_hands_on_lines_wait_for_interactive(config):
    fake = robolab(config)
    lines = preflight(fake, config)
    assert [line for line in lines if line.verdict not in ("ok", "skipped")] == []
    topics = [line for line in lines if "rate, latency" in line.item]
    assert [t.item.split(":")[0] for t in topics] == [
        config.bag.colour, config.bag.cloud, config.bag.odometry]
    assert "30.0 Hz" in topics[0].measured and "15.0 Hz" in topics[1].measured
    assert {line.item for line in lines if line.verdict == "skipped"} == {
        "odometry follows a push", "bumper callback", "button callback", "sound"}
    assert fake.instances[0].commands[-1][1:] == (0.0, 0.0)  # left stopped


def test_a_camera_that_stops_fails_naming_its_topics(config):
    lines = verdicts(preflight(robolab(config, "faults:\n  - {kind: camera_drop, at: 1.0, "
                                                "duration: 30.0}\n"), config))
    assert lines[f"{config.bag.colour}: rate, latency"] == "FAIL"
    assert lines[f"{config.bag.cloud}: rate, latency"] == "FAIL"
    assert lines[f"{config.bag.odometry}: rate, latency"] == "ok"


def test_a_cloud_half_a_second_late_fails_on_its_latency(config, tmp_path):
    late = tmp_path / "late.yaml"
    late.write_text("simulator:\n  cloud_latency: 0.5\n")
    slow = load_config(late)
    lines = {line.item: line for line in preflight(robolab(slow), slow)}
    cloud = lines[f"{config.bag.cloud}: rate, latency"]
    assert cloud.verdict == "FAIL" and "too late" in cloud.measured
    p95_ms = float(cloud.measured.split("latency p95 ")[1].split(" ms")[0])
    assert 500 <= p95_ms <= 500 + 3 * 20 + 10  # 0.5 s and its jitter, to within a poll
    assert lines[f"{config.bag.colour}: rate, latency"].verdict == "ok"


@pytest.mark.parametrize("does, fails", [("everything", set()),
                                        ("nothing", {"odometry follows a push",
                                                     "bumper callback", "button callback",
                                                     "sound"})])
def test_the_hands_on_lines_follow_what_the_person_does(config, does, fails):
    fake = robolab(config)

    def person(prompt: str) -> str:
        bot = fake.instances[0]
        if does == "nothing":
            return "n"
        if prompt.startswith("push"):
            fake.sim.cmd_velocity(0.2, 0.0)  # a shove the base's odometry sees
        elif "bumper" in prompt:
            bot.press_bumper(1, 1)
            bot.press_bumper(1, 0)
        elif "button" in prompt:
            bot.press_button(0, 1)
            bot.press_button(0, 0)
        return "y"

    lines = preflight(fake, config, ask=person)
    assert {line.item for line in lines if line.failed} == fails


def test_check_without_robolab_is_one_line_and_exit_2():
    done = subprocess.run([sys.executable, "-m", "franklin_bt.cli", "check", "--robot",
                           "turtlebot"], capture_output=True, text=True)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "robolab_turtlebot" in done.stderr
