"""Driving to a point over the mission map: A* plans, the PI follower drives, and the
navigator replans when the map or the garage estimate changes, looks before driving
over ground the camera has not seen, and drives out of a keep-out disc first."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.config import Config
from franklin_bt.core.geometry import Pose2D
from franklin_bt.skills.control import Command, PathFollower, StraightTo, TurnInPlace
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.goals import free_goal
from franklin_bt.skills.mapping import WorldMap, connected
from franklin_bt.skills.planning import plan


def garage_clearance(config: Config, garage: GarageEstimate | None,
                     base: float | None = None) -> float:
    """The margin kept from the garage grows with how uncertain it is: a walls-only
    estimate can be 10 cm off, and beside the robot the camera cannot see a pillar."""
    m = config.mapping
    base = m.garage_margin if base is None else base
    return base + (m.garage_sigma_margin * garage.sigma_xy if garage is not None else 0.0)


REPLAN, WAIT = "replan", "wait"  # what `Navigator._replan_due` finds due


@dataclass
class NavStatus:
    command: Command
    arrived: bool = False
    failure: str = ""
    looked_from: Pose2D | None = None  # a look ended here, at rest: for the viewed area
    waiting: bool = False  # held still for a mover that blocks the path


@dataclass
class Look:
    """A turn toward ground the path crosses but the camera has not seen."""

    turn: TurnInPlace
    turned_at: float | None = None  # when the turn ended
    views_then: int = 0  # views marked by then: the look is done after a new one


class Navigator:
    """Plans with A* on the mission map and follows with the PI controller; replans when
    the map or the garage estimate changes, periodically, or when the obstacle layer
    blocks the path. When only a mover's cells block it (a person crossing), it holds
    still for up to `behaviours.mover_wait` first, and drives on if they clear.
    Before driving over ground the camera has not looked at (beside the robot at a start,
    round a sharp bend) it turns to look, so the map knows what stands there. A robot found
    deep inside a keep-out disc drives straight out of it before following the path."""

    def __init__(self, config: Config, tolerance: float, replan_period: float,
                 garage_margin: float | None = None, look: bool = True) -> None:
        self.config = config
        self.look_first = look
        self.tolerance = tolerance
        self.replan_period = replan_period
        self.garage_margin = garage_margin
        self.goal: tuple[float, float] | None = None
        self.reachable: tuple[float, float] | None = None  # the goal, or the free cell nearest it
        self.path: np.ndarray | None = None
        self._fruitless = 0
        self.follower: PathFollower | None = None
        self._planned_at = -math.inf
        self._map_version = -1
        self._layer_version = -1
        self._garage_pose: Pose2D | None = None
        self.look: Look | None = None
        self.looks = 0
        self.escape: StraightTo | None = None
        # When the path ahead was first found blocked by a mover's cells only (it is waited
        # for up to `behaviours.mover_wait`), or -inf once waited for in vain: then the
        # next block is planned round, until the path is found clear again.
        self._waiting_since: float | None = None

    def set_goal(self, goal: tuple[float, float]) -> None:
        self.goal = (float(goal[0]), float(goal[1]))
        self.reachable = self.goal
        self.path = None
        self._fruitless = 0
        self._waiting_since = None

    def step(self, pose: Pose2D, now: float, world_map: WorldMap,
             garage: GarageEstimate | None) -> NavStatus:
        if self.goal is None:
            return NavStatus(Command(0.0, 0.0, False), failure="no goal")
        if self._distance(pose, self.reachable) <= self.tolerance:
            return NavStatus(Command(0.0, 0.0, True), arrived=True)
        due = self._replan_due(pose, now, world_map, garage)
        if due == WAIT:
            return NavStatus(Command(0.0, 0.0, False), waiting=True)
        if due == REPLAN:
            failure = self._replan(pose, now, world_map, garage)
            if failure:
                return NavStatus(Command(0.0, 0.0, False), failure=failure)
            if self._distance(pose, self.reachable) <= self.tolerance:
                return NavStatus(Command(0.0, 0.0, True), arrived=True)
        if self.escape is not None:
            cmd = self.escape.step(pose, now)
            if not cmd.done:
                return NavStatus(cmd)
            self.escape = None
            self.path = None  # plan again from outside the disc
            return NavStatus(Command(0.0, 0.0, False))
        look = self._look(pose, now, world_map)
        if look is not None:
            return NavStatus(look, looked_from=pose if self.look is None else None)
        cmd = self.follower.step(pose, now)
        if not cmd.done:
            return NavStatus(cmd)
        if self._distance(pose, self.reachable) <= \
                max(self.tolerance, 2 * self.config.control.switch_radius):
            return NavStatus(cmd, arrived=True)
        # The follower ended short of the goal: plan again, but not for ever.
        self._fruitless += 1
        if self._fruitless > self.config.behaviours.max_fruitless_plans:
            return NavStatus(Command(0.0, 0.0, False), failure="no progress toward the goal")
        self.path = None
        return NavStatus(Command(0.0, 0.0, False))

    def _look(self, pose: Pose2D, now: float, world_map: WorldMap) -> Command | None:
        """The command of a look under way or due, or None to drive on. A look ends with a
        view taken at rest after the turn; the caller hands its pose to the map's viewed
        area (`WorldMap.take_reports`)."""
        viewed = world_map.viewed
        if self.look is None:
            if not self.look_first or self.looks >= self.config.behaviours.look_limit:
                return None
            target = viewed.first_unviewed(self.path, pose)
            if target is None:
                return None
            self.looks += 1
            heading = math.atan2(target[1] - pose.y, target[0] - pose.x)
            self.look = Look(TurnInPlace(heading, self.config))
        look = self.look
        if look.turned_at is None:
            cmd = look.turn.step(pose, now)
            if not cmd.done:
                return cmd
            look.turned_at, look.views_then = now, viewed.views
        if viewed.views > look.views_then and \
                now - look.turned_at >= self.config.behaviours.settle_time:
            self.look = None
        return Command(0.0, 0.0, False)

    def _ahead(self, pose: Pose2D) -> np.ndarray:
        """The path from its point nearest the robot on, less what lies within the
        planner's clearance of the robot: a wall it stands beside is no news."""
        path = self.path
        near = np.hypot(path[:, 0] - pose.x, path[:, 1] - pose.y)
        ahead = path[int(np.argmin(near)):]
        keep = self.config.robot.radius + self.config.mapping.obstacle_margin
        return ahead[np.hypot(ahead[:, 0] - pose.x, ahead[:, 1] - pose.y) > keep]

    @staticmethod
    def _distance(pose: Pose2D, point: tuple[float, float]) -> float:
        return math.hypot(point[0] - pose.x, point[1] - pose.y)

    def _replan_due(self, pose: Pose2D, now: float, world_map: WorldMap,
                    garage: GarageEstimate | None) -> str:
        """REPLAN, WAIT (hold still: only a mover blocks the path) or "" (drive on)."""
        if self.path is None:
            return REPLAN
        waiting = self._waiting_since is not None and self._waiting_since > -math.inf
        if waiting and now - self._waiting_since >= self.config.behaviours.mover_wait:
            self._waiting_since = -math.inf  # waited in vain: plan round it
            return REPLAN
        if world_map.layer.version != self._layer_version:
            self._layer_version = world_map.layer.version
            blockers = world_map.path_blockers(self._ahead(pose), self._garage_pose)
            if len(blockers):
                if self._waiting_since is None and blockers.all():
                    self._waiting_since, waiting = now, True
                elif not waiting:
                    return REPLAN
            else:
                self._waiting_since, waiting = None, False
        if waiting:
            return WAIT
        if now - self._planned_at >= self.replan_period or \
                world_map.version != self._map_version:
            return REPLAN
        if garage is None:
            return ""
        moved = self._garage_pose is None or math.hypot(
            garage.pose.x - self._garage_pose.x, garage.pose.y - self._garage_pose.y) > \
            self.config.behaviours.replan_garage_moved
        return REPLAN if moved else ""

    def _replan(self, pose: Pose2D, now: float, world_map: WorldMap,
                garage: GarageEstimate | None) -> str:
        self._planned_at = now
        self._map_version = world_map.version
        self._layer_version = world_map.layer.version
        self._garage_pose = garage.pose if garage is not None else None
        grid = world_map.grid(pose, self._garage_pose, extra_points=(self.goal,),
                              garage_margin=garage_clearance(self.config, garage,
                                                             self.garage_margin))
        start = free_goal((pose.x, pose.y), grid, self.config)
        if start is None:
            return "robot boxed in"
        # Out of a forbidden cell, to the nearest cell the robot can reach: the nearest
        # free one may be a pocket between a wall and the garage.
        goal = free_goal(self.goal, grid, self.config, connected(grid.free, *grid.cell(*start)))
        if goal is None:
            return "goal unreachable"
        self.reachable = goal
        p = self.config.planning
        result = plan(grid, start, goal, p.heuristic, comfort=p.comfort_distance,
                      proximity_cost=p.proximity_cost)
        if not result.found:
            return "no path"
        path = result.path
        if start != (pose.x, pose.y):
            path = np.vstack(([pose.x, pose.y], path))
            b = self.config.behaviours
            if self._distance(pose, start) > b.escape_depth:
                self.escape = StraightTo(pose, start, b.escape_speed, self.config)
        self.path = path
        self.follower = PathFollower(path, self.config)
        return ""
