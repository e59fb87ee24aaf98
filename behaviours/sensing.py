"""Sensing leaves, ticked first on every tick: the filtered pose, and the newest frame
folded into the map and the garage estimate, from where the robot stood at its capture."""

from __future__ import annotations

import math

import numpy as np
from py_trees.common import Status

from franklin_bt.behaviours.base import FranklinBehaviour, garage_pose, read_or
from franklin_bt.bt.registry import register
from franklin_bt.core.camera_model import CameraModel
from franklin_bt.robot.interface import Stamp
from franklin_bt.skills.cloud_alignment import carried_to
from franklin_bt.skills.estimation import OdometryFilter
from franklin_bt.skills.frozen_camera import FRESH, FROZEN, FrozenCamera
from franklin_bt.skills.garage_estimation import GarageEstimator
from franklin_bt.skills.mapping import WorldMap
from franklin_bt.skills.perception import Detections, Perception, Placement
from franklin_bt.skills.pose_history import PoseHistory
from franklin_bt.skills.unseen_motion import UnseenMotion


@register
class Localise(FranklinBehaviour):
    """Odometry through the Kalman filter onto the blackboard, at the odometry's stamp; the
    readings themselves (in the filter's frame) into the pose history, which places what the
    camera saw: over the tenth of a second between two captures the wheels are exact, while
    the filter, predicting from the command, runs up to a degree ahead of a turn's start.
    Succeeds every tick."""

    READS = ("cmd_sent",)
    WRITES = ("pose", "velocity", "pose_history")

    def setup(self, **kwargs) -> None:
        super().setup(**kwargs)
        self.filter = OdometryFilter(self.config)
        self.history = PoseHistory(self.config.estimation.pose_history)
        self.bb.pose_history = self.history

    def update(self) -> Status:
        self.filter.command(*read_or(self.bb, "cmd_sent", (0.0, 0.0)))
        odometry, stamp = self.robot.get_odometry(), self.robot.get_odometry_stamp()
        measured_at = self.now() if stamp is None else stamp.time
        pose = self.filter.update(odometry, measured_at)
        if not self.filter.ready:
            self.feedback_message = "waiting for odometry"
            return Status.RUNNING
        self.history.add(measured_at, self.filter.measured)
        self.bb.pose = pose
        self.bb.velocity = self.filter.velocity
        return Status.SUCCESS


@register
class Perceive(FranklinBehaviour):
    """The newest camera frame into detections, the obstacle map and the garage estimate;
    each frame is processed once (by its stamp). What it shows is placed from the pose at
    its capture, with the cloud carried to that moment (`cloud_alignment`); a cloud captured
    on the other side of a motion odometry did not see (`unseen_motion`) is not used. Owns
    the map:
    the hazards and looks other leaves report go into it first. Succeeds every tick once
    a frame has arrived."""

    READS = ("pose", "pose_history")
    OPTIONAL_READS = ("hazards", "looks")  # reports of EmergencyStop and the moving leaves
    WRITES = ("detections", "detections_time", "map", "garage", "garage_heading", "frames",
              "placement")

    def setup(self, **kwargs) -> None:
        super().setup(**kwargs)
        camera = CameraModel.from_config(self.config, self.robot.get_rgb_K())
        self.perception = Perception(self.config, camera)
        self.map = WorldMap(self.config, camera=camera)
        self.garage = GarageEstimator(self.config)
        self.bb.map = self.map
        self.bb.garage = None
        self.bb.garage_heading = None
        self.bb.detections = Detections()
        self.bb.detections_time = None
        self.bb.placement = None
        self.compensate = bool(self.config.perception.latency_compensation)
        self.cloud_timeout = float(self.config.safety.camera_timeout)
        self.unseen = UnseenMotion(self.config, camera)
        self._unseen_between: list[tuple[float, float]] = []  # captures a push came between
        self.frozen_camera = FrozenCamera(self.config)
        self.bb.frames = self.frozen_camera.counts
        self._last_image = None
        self._last_stamp: Stamp | None = None

    def update(self) -> Status:
        self.map.take_reports(read_or(self.bb, "hazards", ()), read_or(self.bb, "looks", ()))
        image, stamp = self.robot.get_rgb_image(), self.robot.get_rgb_stamp()
        pose = read_or(self.bb, "pose")
        if image is None or pose is None:
            self.feedback_message = "waiting for the camera"
            return Status.RUNNING
        if not self._is_new(image, stamp):  # the message of last tick again: nothing new
            return Status.SUCCESS
        captured = self.now() if stamp is None else stamp.time
        verdict = self.frozen_camera.judge(image, captured)  # counts it in bb.frames
        if verdict != FRESH:
            # The picture of the frame before again: not a fresh view, detections_time stays
            # old; for longer than freeze_window, a frozen camera (frozen_camera).
            self.feedback_message = "camera frozen" if verdict == FROZEN else ""
            return Status.SUCCESS
        self.feedback_message = ""
        history = read_or(self.bb, "pose_history")
        if history is not None and not len(history):
            history = None
        bands = self.perception.colour_bands(image)
        self._note_unseen_motion(bands, captured, history)
        view_pose, cloud = self._view(pose, captured, history)
        detections = self.perception.detect(image, cloud, bands)
        # the garage believed so far hides what stands behind it
        self.map.add_view(detections, view_pose, garage_pose(self.bb), seen_at=captured,
                          cloud=cloud)
        pillars, points = detections.placed_in(view_pose)
        self.bb.garage = self.garage.add_view(pillars, points, view_pose)
        if pillars or len(points):
            self.bb.placement = Placement(pillars, points, captured)
        if detections.yellow_u is not None:  # remembered for when the view has turned away
            cam = self.perception.camera
            self.bb.garage_heading = view_pose.yaw + math.atan2(cam.cx - detections.yellow_u,
                                                                cam.fx)
        self.bb.detections = detections
        self.bb.detections_time = captured
        return Status.SUCCESS

    def _is_new(self, image: np.ndarray, stamp: Stamp | None) -> bool:
        """By the stamp where the robot gives one; by the array object where it does not."""
        seen = stamp == self._last_stamp if stamp is not None else image is self._last_image
        self._last_image, self._last_stamp = image, stamp
        return not seen

    def _note_unseen_motion(self, bands: np.ndarray, captured: float,
                            history: PoseHistory | None) -> None:
        if history is None:
            return
        between = self.unseen.check(bands, captured, history)
        if between is not None:
            self._unseen_between.append(between)
        self._unseen_between = [b for b in self._unseen_between
                                if b[1] > captured - self.cloud_timeout]

    def _straddles(self, cloud_time: float, captured: float) -> bool:
        """A cloud and a colour frame captured on two sides of an unseen motion disagree."""
        low, high = min(cloud_time, captured), max(cloud_time, captured)
        return any(low < end and high > start for start, end in self._unseen_between)

    def _view(self, pose, captured: float, history: PoseHistory | None):
        """The pose the frame was seen from, and the cloud as at that moment: a cloud older
        than `safety.camera_timeout`, or captured across an unseen motion, is no cloud
        (seen, not placed)."""
        cloud, cloud_stamp = self.robot.get_point_cloud(), self.robot.get_point_cloud_stamp()
        if cloud is not None and cloud_stamp is not None and (
                captured - cloud_stamp.time > self.cloud_timeout
                or self._straddles(cloud_stamp.time, captured)):
            cloud = None
        if not self.compensate or history is None:
            return pose, cloud
        view_pose = history.at(captured)
        if cloud is not None and cloud_stamp is not None and cloud_stamp.time != captured:
            cloud = carried_to(cloud, self.perception.camera,
                               history.motion(cloud_stamp.time, captured),
                               self.config.perception.carry_fill_gap)
        return view_pose, cloud
