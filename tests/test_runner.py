"""The runner: every way a mission ends leaves the robot stopped; the tick log is written."""

from __future__ import annotations

import gc
import json
import weakref

import pytest
from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour
from franklin_bt.bt.runner import MissionRunner
from franklin_bt.bt.tree_file import Tree
from franklin_bt.missions.mission import run_simulated
from franklin_bt.testing import world_from

WORLD = "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [3, 0, 180]}\n"


class Drive(FranklinBehaviour):
    """Drives forward forever, or raises after some ticks."""

    WRITES = ("cmd_vel",)

    def __init__(self, name="Drive", raise_after=None, error=RuntimeError):
        super().__init__(name)
        self.raise_after, self.error, self.count = raise_after, error, 0

    def update(self):
        self.count += 1
        if self.raise_after is not None and self.count > self.raise_after:
            raise self.error("boom")
        self.drive(0.2, 0.0)
        return Status.RUNNING


def run(config, leaf, **kwargs):
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot
    sim = SimulatedTurtlebot(world_from(WORLD), config)
    runner = MissionRunner(Tree(leaf, "test", ""), sim, config, out=None, **kwargs)
    return runner, sim


def test_time_limit_ends_the_run_stopped(config):
    runner, sim = run(config, Drive(), time_limit=2.0)
    outcome = runner.run()
    assert outcome.reason == "time limit" and outcome.status == "failure"
    assert sim.commands[-1][1:] == (0.0, 0.0)
    assert sim.commands[-2][1] == 0.2  # it was driving until then
    assert outcome.ticks == 21  # t = 0.0, 0.1, ... 2.0


def test_an_exception_stops_the_robot_then_propagates(config):
    runner, sim = run(config, Drive(raise_after=5))
    with pytest.raises(RuntimeError, match="boom"):
        runner.run()
    assert sim.commands[-1][1:] == (0.0, 0.0)


def test_ticks_run_with_the_heap_frozen_and_every_ending_unfreezes_it(config):
    """A full pass of the collector never scans what existed before the first tick (the
    lab's missions saw them take up to 90 ms inside a tick); a run, ended any way, gives
    it back."""
    frozen = []
    runner, _ = run(config, Drive(), time_limit=0.5,
                    after_tick=lambda *_: frozen.append(gc.get_freeze_count()))
    runner.run()
    assert frozen and min(frozen) > 1000 and gc.get_freeze_count() == 0
    runner, _ = run(config, Drive(raise_after=2))
    with pytest.raises(RuntimeError, match="boom"):
        runner.run()
    assert gc.get_freeze_count() == 0


def test_an_earlier_runs_garbage_is_freed_before_the_next_run_freezes_the_heap(config):
    """A bench worker runs mission after mission in one process: each run's tree, map and
    robot, held in reference cycles, are freed before the next run's first tick, not
    frozen with it for good (96 MB a run: the fault suite's 270 would fill the machine)."""
    first, _ = run(config, Drive(), time_limit=0.3)
    first.run()
    earlier = weakref.ref(first.tree.root)
    del first
    freed = []
    gc.disable()  # only the runner's own collection may free the cycles
    try:
        second, _ = run(config, Drive(), time_limit=0.3,
                        after_tick=lambda *_: freed.append(earlier() is None))
        second.run()
    finally:
        gc.enable()
    assert freed and all(freed)


def test_ctrl_c_stops_the_robot(config):
    runner, sim = run(config, Drive(raise_after=5, error=KeyboardInterrupt))
    outcome = runner.run()
    assert outcome.reason == "interrupted"
    assert sim.commands[-1][1:] == (0.0, 0.0)
    sim.advance(1.0)
    assert sim.speed == 0.0


def test_bumper_stops_the_mission_with_reason_bumper(config):
    import py_trees

    from franklin_bt.behaviours.bumper_guard import BumperGuard
    from franklin_bt.behaviours.sensing import Localise
    from franklin_bt.robot.sim.simulated import SimulatedTurtlebot

    sim = SimulatedTurtlebot(world_from(
        "version: 1\nrobot: {pose: [0, 0, 0]}\ngarage: {pose: [0, 3, 90]}\n"
        "obstacles:\n  - {position: [0.5, 0.0], colour: red}\n"), config)
    guard = BumperGuard("Guard", Drive(), {"recovery": "none", "retries": 0,
                                           "back_off_distance": 0.1, "back_off_speed": 0.1})
    root = py_trees.composites.Sequence("Root", memory=False,
                                        children=[Localise("Localise"), guard])
    outcome = MissionRunner(Tree(root, "test", ""), sim, config, out=None, time_limit=20).run()
    assert outcome.reason == "bumper"
    contact_t = sim.contacts[0].t
    after = [c for c in sim.commands if c[0] >= contact_t]
    assert after and all(c[1:] == (0.0, 0.0) for c in after)  # not one more push
    assert sim.commands[-1][1:] == (0.0, 0.0)


def test_the_tick_log_records_statuses_and_blackboard_writes(config, tmp_path):
    result = run_simulated("trees/park_visible.yaml", "worlds/visible_entrance.yaml", config,
                           out_dir=tmp_path,
                           time_limit=3.0)
    lines = [json.loads(x) for x in (tmp_path / "ticks.jsonl").read_text().splitlines()]
    assert len(lines) == result.data["ticks"]
    assert lines[0]["status"]["Franklin"] == "RUNNING"
    assert any("pose" in line["blackboard"] for line in lines)
    assert any("Franklin/Mission/WaitForButton" in line["status"] for line in lines)
    assert all(set(line) == {"tick", "t", "cmd", "status", "blackboard"} for line in lines)


def test_bad_tree_or_world_fails_before_the_robot_starts(config, tmp_path):
    from franklin_bt.core.errors import InputError
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nroot:\n  Stopp: {}\n")
    with pytest.raises(InputError, match="closest: Stop"):
        run_simulated(bad, "worlds/visible_entrance.yaml", config)
    with pytest.raises(InputError, match="no such file"):
        run_simulated("trees/park_visible.yaml", tmp_path / "none.yaml", config)


def test_behaviours_never_use_the_wall_clock():
    import pathlib
    import re
    for path in pathlib.Path("behaviours").glob("*.py"):
        text = path.read_text()
        assert not re.search(r"time\.(time|monotonic|perf_counter|sleep)\(", text), path

