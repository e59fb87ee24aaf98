"""Runs a mission tree on a robot: ticks at a fixed rate on the robot's clock, sends the
velocity the tree asked for after each tick, and always leaves the robot stopped."""

from __future__ import annotations

import gc
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import numpy as np
import py_trees
from py_trees.common import Status

from franklin_bt.bt import blackboard
from franklin_bt.bt.groot_mirror import GrootMirror
from franklin_bt.bt.mission_view import make_view
from franklin_bt.bt.tick_log import TickLog, node_paths
from franklin_bt.bt.tree_file import Tree
from franklin_bt.core import warm_up
from franklin_bt.core.config import Config
from franklin_bt.robot.interface import Turtlebot


@dataclass
class RunOutcome:
    status: str  # "success", "failure"
    reason: str
    ticks: int
    sim_time_s: float
    wall_time_s: float
    paths: list[np.ndarray] = field(default_factory=list)
    board: dict[str, Any] = field(default_factory=dict)  # every key's value at the end


class MissionRunner:
    runs_started = 0  # in this process: the first has no earlier run's garbage to free

    def __init__(self, tree: Tree, robot: Turtlebot, config: Config, *,
                 time_limit: float | None = None, realtime: bool = False,
                 log_paths: tuple[Path, ...] = (), log_sinks: tuple[IO[str], ...] = (),
                 show_tree: bool = False,
                 out: IO[str] | None = sys.stdout,
                 before_tick: Callable[[float], None] | None = None,
                 after_tick: Callable[[int, float, str, dict[str, Any]], None] | None = None,
                 mirror: GrootMirror | None = None, warm_up_first: bool = False,
                 limit_reason: str = "time limit", live: Any = None) -> None:
        """`before_tick(now)` and `after_tick(tick, now, active_path, board)` are hooks for
        the simulator's button and for drawing a replay (`board`: every key's value).
        `mirror` is ticked after the tree: Groot2 and BT.CPP's log (groot_mirror).
        `warm_up_first`: the first tick waits for the warm-up (core.warm_up), as on the lab
        robot, whose clock runs on while a tick computes. `limit_reason`: what the end at
        `time_limit` is called (a replay's limit is the recording's end). `live`: a live
        view (`viz.live_view.LiveView`), given each tick's tree and board, closed at the
        end."""
        self.tree = tree
        self.robot = robot
        self.config = config
        self.clock = robot.clock
        self.time_limit = config.runner.time_limit if time_limit is None else time_limit
        self.realtime = realtime
        self.log_paths = tuple(log_paths)
        self.log_sinks = tuple(log_sinks)
        self.show_tree = show_tree
        self.out = out
        self.before_tick = before_tick
        self.after_tick = after_tick
        limits = config.robot
        self.max_linear, self.max_angular = limits.max_linear_speed, limits.max_angular_speed
        self.mirror = mirror
        self.warm_up_first = warm_up_first
        self.limit_reason = limit_reason
        self.live = live
        self._start = 0.0
        self._view = None

    def say(self, text: str) -> None:
        """A line for the user, stamped with the mission's time (hooks use it too)."""
        if self._view is not None:
            self._view.say(self.clock.now() - self._start, text)

    def _wait_for_the_warm_up(self) -> None:
        limit = self.config.runner.warm_up_timeout
        if warm_up.wait(0.0):
            return
        self.say("warming up (the odometry filter, the compiled kernels) before the first tick")
        if not warm_up.wait(limit):
            self.say(f"the warm-up is not done after {limit:g} s (runner.warm_up_timeout): "
                     "the first ticks may be late")

    def run(self) -> RunOutcome:
        board = blackboard.reset()
        self._start = self.clock.now()  # a lab robot's clock is ROS time, not 0 at launch
        self.robot.register_bumper_event_cb(lambda m: board.bumper.event(m.bumper, m.state))
        self.robot.register_button_event_cb(lambda m: board.button.event(m.button, m.state))
        bt = py_trees.trees.BehaviourTree(self.tree.root)
        if self.mirror is not None:
            bt.visitors.append(self.mirror.visitor)
        log = TickLog(self.log_paths, self.tree.root, self.log_sinks)
        names = node_paths(self.tree.root)
        period = 1.0 / self.config.runner.tick_rate
        ticks, reason, status = 0, "", "failure"
        paths: list[np.ndarray] = []
        wall_start = time.perf_counter()
        self._view = make_view(self.out, self.show_tree)
        try:
            warm_up.start()
            bt.setup(robot=self.robot, clock=self.clock, config=self.config)
            if self.warm_up_first:
                self._wait_for_the_warm_up()
            # What exists now (modules, the tree, numba's compiler) lives as long as the run:
            # out of the collector's full passes, which otherwise scan it all inside a
            # tick (up to 90 ms on the lab's missions). Collectable again at the end. An
            # earlier run's garbage in this process (a bench worker's) is collected first,
            # before any tick: frozen, it would never be freed.
            if MissionRunner.runs_started:
                gc.collect()
            MissionRunner.runs_started += 1
            gc.freeze()
            while True:
                now = self.clock.now()
                if self.before_tick:
                    self.before_tick(now)
                board.cmd_vel = (0.0, 0.0)
                bt.tick()
                ticks += 1
                command = self._send(board.cmd_vel)
                if self.mirror is not None:
                    self.mirror.after_tick()
                board.cmd_sent = command
                log.record(ticks, now, command)
                path = blackboard.read_or(board, "path")
                if path is not None and (not paths or paths[-1] is not path):
                    paths.append(path)
                tip = bt.root.tip()
                if self.after_tick:
                    self.after_tick(ticks, now, names[tip.id] if tip is not None else "",
                                    blackboard.values())
                if self._view is not None or self.live is not None:
                    values = blackboard.values()
                    if self._view is not None:
                        self._view.tick(now - self._start, bt.root, values)
                    if self.live is not None:
                        self.live.tick(now - self._start, bt.root, values)
                if bt.root.status == Status.SUCCESS:
                    status, reason = "success", "parked"
                    break
                if bt.root.status == Status.FAILURE:
                    reason = board.failure_reason or _failed_leaf(bt.root) or "tree failed"
                    break
                if now - self._start + period > self.time_limit + 1e-9:
                    reason = self.limit_reason
                    break
                if self.robot.is_shutting_down():
                    reason = "shutdown"
                    break
                self._wait(now + period, wall_start)
        except KeyboardInterrupt:
            reason = "interrupted"
        except Exception as exc:
            reason = f"internal error: {exc.__class__.__name__}: {exc}"
            raise
        finally:
            gc.unfreeze()
            if self._view is not None:
                self._view.finish(bt.root)
            self._stop(bt)
            log.close()
            if self.mirror is not None:
                self.mirror.close()
            self.say(f"mission {'succeeded' if status == 'success' else 'failed'}: {reason}")
            if self._view is not None:
                self._view.close()
            if self.live is not None:
                self.live.close()
        return RunOutcome(status, reason, ticks, self.clock.now() - self._start,
                          time.perf_counter() - wall_start, paths, blackboard.values())

    def _send(self, command: tuple[float, float]) -> tuple[float, float]:
        linear, angular = command
        if not (math.isfinite(linear) and math.isfinite(angular)):
            linear, angular = 0.0, 0.0
        linear = max(-self.max_linear, min(self.max_linear, linear))
        angular = max(-self.max_angular, min(self.max_angular, angular))
        self.robot.cmd_velocity(linear, angular)
        return linear, angular

    def _wait(self, next_tick: float, wall_start: float) -> None:
        """Until the next tick is due on the robot's clock (a simulated clock has not moved
        while the tree ticked; a real one has); with --realtime also on the wall clock. A
        late tick is not made up by a burst: the next one is due a period after it."""
        remaining = next_tick - self.clock.now()
        if remaining > 0:
            self.clock.sleep(remaining)
        if self.realtime:
            ahead = (self.clock.now() - self._start) - (time.perf_counter() - wall_start)
            if ahead > 0:
                time.sleep(ahead)

    def _stop(self, bt: py_trees.trees.BehaviourTree) -> None:
        """Halt every running node (their terminate() zero cmd_vel), then stop the base."""
        try:
            if bt.root.status == Status.RUNNING:
                bt.root.stop(Status.INVALID)
        finally:
            self.robot.cmd_velocity(0.0, 0.0)


def _failed_leaf(root: py_trees.behaviour.Behaviour) -> str:
    for node in root.iterate():
        if node.status == Status.FAILURE and not node.children and node.feedback_message:
            return node.feedback_message
    return ""
