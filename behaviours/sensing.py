"""Sensing leaves, ticked first on every tick: the filtered pose, and the newest frame
folded into the map and the garage estimate."""

from __future__ import annotations

import math

import numpy as np
from franklin_bt.behaviours.base import FranklinBehaviour, read_or
from franklin_bt.robot.camera_model import CameraModel
from py_trees.common import Status

from franklin_bt.estimation import OdometryFilter
from franklin_bt.garage_estimation import GarageEstimator
from franklin_bt.mapping import WorldMap
from franklin_bt.perception import Detections, Perception
from franklin_bt.registry import register


@register
class Localise(FranklinBehaviour):
    """Odometry through the Kalman filter onto the blackboard; succeeds every tick."""

    READS = ("cmd_sent",)
    WRITES = ("pose", "velocity")

    def setup(self, **kwargs) -> None:
        super().setup(**kwargs)
        self.filter = OdometryFilter(self.config)

    def update(self) -> Status:
        self.filter.command(*read_or(self.bb, "cmd_sent", (0.0, 0.0)))
        pose = self.filter.update(self.robot.get_odometry(), self.now())
        if not self.filter.ready:
            self.feedback_message = "waiting for odometry"
            return Status.RUNNING
        self.bb.pose = pose
        self.bb.velocity = self.filter.velocity
        return Status.SUCCESS


@register
class Perceive(FranklinBehaviour):
    """The newest camera frame into detections, the obstacle map and the garage estimate;
    each frame is processed once. Succeeds every tick once a frame has arrived."""

    READS = ("pose",)
    WRITES = ("detections", "detections_time", "map", "garage", "garage_heading")

    def setup(self, **kwargs) -> None:
        super().setup(**kwargs)
        camera = CameraModel.from_config(self.config, self.robot.get_rgb_K())
        self.perception = Perception(self.config, camera)
        self.map = WorldMap(self.config)
        self.garage = GarageEstimator(self.config)
        self.bb.map = self.map
        self.bb.garage = None
        self.bb.garage_heading = None
        self.bb.detections = Detections()
        self.bb.detections_time = None
        self._last_image = None
        self._last_sample = None

    def update(self) -> Status:
        image = self.robot.get_rgb_image()
        pose = read_or(self.bb, "pose")
        if image is None or pose is None:
            self.feedback_message = "waiting for the camera"
            return Status.RUNNING
        if image is self._last_image:  # the same frame as last tick: nothing new
            return Status.SUCCESS
        self._last_image = image
        k = int(self.config.safety.freeze_stride)
        sample = np.asarray(image)[::k, ::k]
        if self._last_sample is not None and np.array_equal(sample, self._last_sample):
            # A new message with the very same pixels: a frozen camera (sensor noise makes
            # two real frames differ). It is not a fresh view: detections_time stays old.
            self.feedback_message = "camera frozen"
            return Status.SUCCESS
        self._last_sample = sample.copy()
        detections = self.perception.detect(image, self.robot.get_point_cloud())
        known = read_or(self.bb, "garage")  # the garage hides what stands behind it
        self.map.add_view(detections, pose, known.pose if known is not None else None)
        pillars, points = detections.placed_in(pose)
        self.bb.garage = self.garage.add_view(pillars, points, pose)
        if detections.yellow_u is not None:  # remembered for when the view has turned away
            cam = self.perception.camera
            self.bb.garage_heading = pose.yaw + math.atan2(cam.cx - detections.yellow_u, cam.fx)
        self.bb.detections = detections
        self.bb.detections_time = self.now()
        self.bb.map = self.map
        return Status.SUCCESS
