"""`robolab_turtlebot` for the tests: the package's fake (franklin_bt.robot.sim.robolab_fake),
scripted, on fake ROS time that `sleep` advances at once. Importable under the real
module's name, a fresh one for each test."""

from franklin_bt.robot.sim.robolab_fake import FakeRobolab

_fake = FakeRobolab()
Turtlebot = _fake.Turtlebot
get_time = _fake.get_time
sleep = _fake.sleep
Rate = _fake.Rate
instances = _fake.instances
