"""Leaves that drive over the map: choosing the approach goal, going there, and driving
around the garage to find its entrance."""

from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, gate_known, read_or
from franklin_bt.behaviours.turn_and_look import SETTLE
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register
from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import wrap_angle
from franklin_bt.skills.goals import approach_goal, way_in
from franklin_bt.skills.navigator import Navigator, NavStatus, garage_clearance
from franklin_bt.skills.step_turner import StepTurner

# Navigator failures that mean the map shows no way to this goal, not that driving failed.
UNREACHED = ("no path", "goal unreachable")

TOLERANCE = Param("tolerance", float, "m", "success this close to the goal",
                  default="config:behaviours.arrival_tolerance")
REPLAN = Param("replan_period", float, "s", "replan at least this often",
               default="config:behaviours.replan_period")
LOOK = Param("look", bool, "", "turn to look at ground beside the path the camera has not "
             "seen before driving over it", default="config:behaviours.look_before_driving")


@register
class SetApproachGoal(FranklinBehaviour):
    """The task's goal rule: in front of the entrance when the gate is known, else short
    of the one pillar seen, else short of the nearest garage point. In front of the
    entrance means on the axis, as far out as the map lets the robot reach the point and
    drive in from it: an obstacle may stand 0.5 m in front of the gate. Where the newest
    frame sees the garage without placing any of it (the occlusion shadow of an obstacle
    in front, a depth hole), the newest frame that placed some does, for `memory` s."""

    PARAMS = (Param("memory", float, "s", "how old a frame that placed the garage may be, "
                    "where the newest placed none of it",
                    default="config:behaviours.placement_memory"),)
    READS = ("pose", "detections", "garage", "map")
    OPTIONAL_READS = ("placement",)
    WRITES = ("goal", "failure_reason")

    def update(self) -> Status:
        pose, garage = self.bb.pose, read_or(self.bb, "garage")
        if garage is not None and garage.gate_known:
            world_map = self.bb.map
            grid = world_map.grid(pose, garage.pose,
                                  garage_margin=garage_clearance(self.config, garage))
            goal = way_in(garage.pose, default_shape(), self.config, grid, world_map,
                          (pose.x, pose.y))
            if goal is None:
                return self.fail("no way into the garage")
        else:
            pillars, points = self.bb.detections.placed_in(pose)
            recent = read_or(self.bb, "placement")
            if not pillars and not len(points) and recent is not None \
                    and self.now() - recent.time <= self.params["memory"]:
                pillars, points = recent.pillars, recent.garage_points
            goal = approach_goal(pose, self.config, pillars, points)
            if goal is None:
                return self.fail("no garage in view to approach")
        self.bb.goal = goal
        self.feedback_message = f"goal ({goal[0]:.2f}, {goal[1]:.2f})"
        return Status.SUCCESS


WAITING = "waiting for something moving to pass"


class _Navigating(FranklinBehaviour):
    """A leaf that drives with the navigator: it shows the path it follows, says when it
    waits for a mover, and hands the poses of finished looks to the map's owner (`looks`)."""

    nav: Navigator

    def report(self, status: NavStatus) -> None:
        self.bb.path = self.nav.path
        if status.waiting:
            self.feedback_message = WAITING
        elif self.feedback_message == WAITING:
            self.feedback_message = ""
        if status.looked_from is not None:
            self.bb.looks = (*read_or(self.bb, "looks", ()), status.looked_from)


@register
class GoToGoal(_Navigating):
    """Plan with A* over the map and follow the path; replan when the map changes."""

    PARAMS = (TOLERANCE, REPLAN, LOOK)
    READS = ("pose", "map", "garage", "goal")
    WRITES = ("cmd_vel", "path", "looks", "failure_reason")

    def initialise(self) -> None:
        self.nav = Navigator(self.config, self.params["tolerance"],
                             self.params["replan_period"], look=self.params["look"])
        goal = read_or(self.bb, "goal")
        if goal is not None:
            self.nav.set_goal(goal)

    def update(self) -> Status:
        status = self.nav.step(self.bb.pose, self.now(), self.bb.map, read_or(self.bb, "garage"))
        self.report(status)
        if status.failure:
            return self.fail(status.failure)
        self.drive(status.command.linear, status.command.angular)
        return Status.SUCCESS if status.arrived else Status.RUNNING


@register
class DriveAroundGarage(_Navigating):
    """Circle the garage in steps, facing it after each, until both pillars have shown the
    gate; goes the short way round toward where the entrance is believed to be. A leg
    whose goal the map shows no way to (a wall beside the garage), or only one longer than
    `behaviours.circle_detour` times the straight line (the other way round), is skipped
    for the next one round; where no leg can be reached, there is no way round."""

    PARAMS = (Param("radius", float, "m", "distance kept from the garage centre",
                    default="config:behaviours.circle_radius"),
              Param("step", float, "deg", "angle advanced around the garage per look",
                    default="config:behaviours.circle_step"),
              TOLERANCE, REPLAN, LOOK, SETTLE)
    READS = ("pose", "map", "garage", "detections", "detections_time")
    WRITES = ("cmd_vel", "path", "looks", "failure_reason")

    def initialise(self) -> None:
        self.nav = None
        self.turner = None
        self.travelled = 0.0
        self.direction = None
        self.angle = 0.0  # rad, of the last leg's goal about the garage centre
        self.legs_driven = 0

    def update(self) -> Status:
        garage = read_or(self.bb, "garage")
        if garage is None:
            return self.fail("no garage estimate to drive around")
        pose = self.bb.pose
        if self.turner is not None:  # facing the garage after a leg
            cmd, look_due = self.turner.step(pose, self.now(), read_or(self.bb, "detections_time"))
            self.drive(cmd.linear, cmd.angular)
            if not look_due:
                return Status.RUNNING
            if gate_known(self.bb):
                return Status.SUCCESS
            self.turner = None
        if self.nav is None:
            if self.travelled >= 2 * math.pi + 1e-6:
                return self.fail("went all the way round without seeing the entrance"
                                 if self.legs_driven else "no way round the garage")
            self._next_leg(pose, garage)
        status = self.nav.step(pose, self.now(), self.bb.map, garage)
        self.report(status)
        if status.failure in UNREACHED or self._detour(pose):
            self.nav = None  # the next leg round, from here
            self.drive(0.0, 0.0)
            return Status.RUNNING
        if status.failure:
            return self.fail(status.failure)
        self.drive(status.command.linear, status.command.angular)
        if status.arrived:
            self.nav = None
            self.legs_driven += 1
            g = garage.pose
            self.turner = StepTurner(self.config, self.params["settle"])
            self.turner.begin_heading(math.atan2(g.y - pose.y, g.x - pose.x))
        return Status.RUNNING

    def _detour(self, pose) -> bool:
        """The leg's path, as first planned, goes the long way round."""
        path = self.nav.path
        if path is None or self._leg_checked:
            return False
        self._leg_checked = True
        length = float(np.sum(np.hypot(*np.diff(path, axis=0).T)))
        straight = max(math.dist((pose.x, pose.y), self.nav.reachable), self.params["tolerance"])
        return length > self.config.behaviours.circle_detour * straight

    def _next_leg(self, pose, garage) -> None:
        """The leg one step round from the last leg's goal (from the robot at the start)."""
        g = garage.pose
        here = math.atan2(pose.y - g.y, pose.x - g.x)
        if self.direction is None:
            self.direction = 1.0 if wrap_angle(g.yaw - here) >= 0 else -1.0
            self.angle = here
        step = math.radians(self.params["step"])
        self.angle += self.direction * step
        self.travelled += step
        r = self.params["radius"]
        self.nav = Navigator(self.config, self.params["tolerance"], self.params["replan_period"],
                             look=self.params["look"])
        self._leg_checked = False
        self.nav.set_goal((g.x + r * math.cos(self.angle), g.y + r * math.sin(self.angle)))
