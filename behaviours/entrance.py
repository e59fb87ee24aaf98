"""At the entrance: check the gate is where the map says, then drive in slowly."""

from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, read_or
from franklin_bt.behaviours.turn_and_look import SETTLE, TurnAndLook
from franklin_bt.bt.node_spec import Param
from franklin_bt.bt.registry import register
from franklin_bt.core.garage_model import default_shape
from franklin_bt.core.geometry import Pose2D, half_view_angle, wrap_angle
from franklin_bt.skills.control import PathFollower
from franklin_bt.skills.garage_estimation import GarageEstimate
from franklin_bt.skills.goals import park_path


@register
class VerifyEntrance(TurnAndLook):
    """Face the gate and see both pillars again (write-up: up to ten 30 deg turns), where
    the garage estimate puts them: an estimate gone wrong (a push, an alignment to the
    wrong walls) brought the robot here, so the attempt fails and the recovery plans again
    from the estimate the new views correct. Close in front of the gate (an obstacle kept
    the staging point near it) the two pillars do not fit in one view: each is then looked
    at in turn, and each must show within `tolerance` of where the estimate puts it."""

    PARAMS = (Param("step", float, "deg", "turn when no pillar is in view",
                    default="config:behaviours.verify_turn_angle"),
              Param("max_turns", int, "count", "turns before giving up",
                    default="config:behaviours.verify_turn_limit"),
              Param("tolerance", float, "m", "a pillar seen farther than this from where "
                    "the garage estimate puts it fails the check",
                    default="config:behaviours.verify_tolerance"),
              SETTLE)
    READS = ("pose", "garage", "detections", "detections_time", "map")

    def initialise(self) -> None:
        super().initialise()
        self.confirmed: set[int] = set()  # which expected pillars a view has shown
        self.confirmed_against: tuple[tuple[float, float], ...] = ()  # where they were then
        garage = read_or(self.bb, "garage")
        if garage is not None:  # first look: toward the gate the map believes in
            pose = self.bb.pose
            cx, cy = default_shape().entrance_centre(garage.pose)
            self.turner.begin_heading(math.atan2(cy - pose.y, cx - pose.x))

    def after_look(self) -> Status:
        if len(self.bb.detections.pillars) >= 2:
            off = self._misplaced()
            if off > self.params["tolerance"]:
                return self.fail(f"the gate is {off * 100:.0f} cm from where the map put it")
            return self._way_in_clear()
        self._confirm_one()
        if len(self.confirmed) == 2:
            return self._way_in_clear()
        if self.looks > self.params["max_turns"]:
            return self.fail("entrance not confirmed")
        heading = self._unseen_pillar_heading()
        if heading is not None:
            self.turner.begin_heading(heading)
            return Status.RUNNING
        return self.turn(self.params["step"])

    def _way_in_clear(self) -> Status:
        """The gate is confirmed; the way Park will drive from here must pass no mapped
        obstacle either. The staging point was chosen before an obstacle near the entrance
        was in the map, and the robot stopped at the free cell nearest it: failing here,
        the recovery chooses it again from the map as it now is."""
        world_map, garage = read_or(self.bb, "map"), read_or(self.bb, "garage")
        if world_map is not None and garage is not None and world_map.obstacle_on(
                park_path(self.bb.pose, garage.pose, default_shape(), self.config),
                self.config.goals.park_clearance) is not None:
            return self.fail("an obstacle stands on the way into the garage")
        return Status.SUCCESS

    def _expected(self) -> tuple[tuple[float, float], ...]:
        garage = read_or(self.bb, "garage")
        return default_shape().pillar_centres(garage.pose) if garage is not None else ()

    def _misplaced(self) -> float:
        """How far the farther of the first two placed pillars is from the nearer expected
        one (m); 0 when none has a depth."""
        expected = self._expected()
        placed, _ = self.bb.detections.placed_in(self.bb.pose)
        if not expected or not placed:
            return 0.0
        return max(min(math.dist(p, e) for e in expected) for p in placed[:2])

    def _confirm_one(self) -> None:
        """One pillar in view: it confirms the expected pillar it stands at, if it is
        within the tolerance of it. Both must be confirmed against one estimate: when the
        estimate has moved since (the inner walls realigned it), the count starts again."""
        expected = self._expected()
        if self.confirmed and any(math.dist(a, b) > self.params["tolerance"] / 2
                                  for a, b in zip(expected, self.confirmed_against,
                                                  strict=True)):
            self.confirmed.clear()
        placed, _ = self.bb.detections.placed_in(self.bb.pose)
        for p in placed[:1]:
            for k, e in enumerate(expected):
                if math.dist(p, e) <= self.params["tolerance"]:
                    if not self.confirmed:
                        self.confirmed_against = expected
                    self.confirmed.add(k)

    def _unseen_pillar_heading(self) -> float | None:
        """The heading that faces an expected pillar not yet confirmed and out of the
        current view, nearest in turn first; None when every such pillar is in view (and
        so was missed: the write-up's blind step follows)."""
        pose = self.bb.pose
        half_view = half_view_angle(self.config.camera)
        turns = []
        for k, (x, y) in enumerate(self._expected()):
            if k in self.confirmed:
                continue
            bearing = math.atan2(y - pose.y, x - pose.x)
            if abs(wrap_angle(bearing - pose.yaw)) > half_view:
                turns.append((abs(wrap_angle(bearing - pose.yaw)), bearing))
        return min(turns)[1] if turns else None


@register
class Park(FranklinBehaviour):
    """From in front of the entrance along the garage axis to its centre, slowly; the path
    is rebuilt while the garage estimate still moves, except over the last
    `goals.final_straight`, where a new path would only turn the robot. The line in is
    fixed, so an obstacle on it (one appeared in front of the gate) fails the park rather
    than be driven into: beside the gate the camera cannot see it any more."""

    READS = ("pose", "garage", "map")
    WRITES = ("cmd_vel", "path", "failure_reason")

    def initialise(self) -> None:
        self.follower = None
        self.garage_pose = None

    def update(self) -> Status:
        garage = read_or(self.bb, "garage")
        if garage is None or not garage.gate_known:
            return self.fail("garage entrance unknown")
        pose = self.bb.pose
        if self.follower is None or self._rebuild_due(garage, pose):
            self.garage_pose = garage.pose
            dense = park_path(pose, garage.pose, default_shape(), self.config)
            # The slow zone starts slow_zone in front of the gate, on the axis.
            shape = default_shape()
            gx, gy = garage.pose.transform(shape.outer_depth / 2 + self.config.goals.slow_zone, 0)
            slow_from = int(np.argmin(np.hypot(dense[:, 0] - gx, dense[:, 1] - gy)))
            self.follower = PathFollower(dense, self.config, slow_from=slow_from)
            self.bb.path = dense
        path = self.follower.path
        ahead = path[int(np.argmin(np.hypot(path[:, 0] - pose.x, path[:, 1] - pose.y))):]
        world_map = read_or(self.bb, "map")
        if world_map is not None and \
                world_map.obstacle_on(ahead, self.config.goals.park_clearance) is not None:
            return self.fail("an obstacle stands on the way into the garage")
        cmd = self.follower.step(pose, self.now())
        self.drive(cmd.linear, cmd.angular)
        return Status.SUCCESS if cmd.done else Status.RUNNING

    def _rebuild_due(self, garage: GarageEstimate, pose: Pose2D) -> bool:
        moved = math.hypot(garage.pose.x - self.garage_pose.x, garage.pose.y - self.garage_pose.y)
        goal = self.follower.goal
        return moved > self.config.goals.park_replan_shift and \
            math.hypot(goal[0] - pose.x, goal[1] - pose.y) > self.config.goals.final_straight
