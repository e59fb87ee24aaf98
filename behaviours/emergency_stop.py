"""The emergency stop from the cloud: nothing drives into what the camera sees ahead, and
nothing drives blind."""

from __future__ import annotations

import py_trees

from franklin_bt.behaviours.base import read_or
from franklin_bt.bt.blackboard import declare
from franklin_bt.bt.registry import register
from franklin_bt.core.camera_model import CameraModel
from franklin_bt.skills.danger_zone import DangerZone


@register
class EmergencyStop(py_trees.decorators.Decorator):
    """After its child's tick, checks the newest cloud for anything inside the corridor the
    robot would sweep before it can stop at the commanded speed (`DangerZone`), the walls
    of the believed garage aside once the gate has placed it (parking drives toward them;
    a walls-only estimate may be off by more than the clearance kept). If
    `safety.confirm_clouds` clouds in a row show something there (a ghost cluster of false
    depth lasts one; the corridor is longer by the wait), the forward command is cancelled
    (turning in place stays allowed: a disc sweeps nothing new turning), and the spot goes
    on the `hazards` key, which Perceive puts in the map before the child's next plan, so
    that it goes round it. The cloud's points are carried from where the robot stood at its
    capture to where it stands now (the pose history). With no fresh frame or cloud for
    `safety.camera_timeout` the robot holds still. The child's status passes through: the
    guard only vetoes motion."""

    KIND = "decorator"
    PARAMS = ()
    READS = ("pose", "velocity", "detections_time", "map", "garage", "pose_history")
    WRITES = ("cmd_vel", "hazards")

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour,
                 params: dict | None = None, remap: dict[str, str] | None = None) -> None:
        super().__init__(name=name, child=child)
        self.bb = self.attach_blackboard_client(name=name)
        declare(self.bb, type(self).__name__, self.READS, self.WRITES, remap)
        self.stops = 0
        self.blind_ticks = 0
        self.unconfirmed = 0  # clouds whose danger the next cloud did not show
        self._clouds: list[tuple[float | None, bool]] = []  # (stamp, danger) newest last

    def setup(self, **kwargs) -> None:
        self.robot = kwargs["robot"]
        self.clock = kwargs["clock"]
        config = kwargs["config"]
        self.timeout = config.safety.camera_timeout
        self.compensate = bool(config.perception.latency_compensation)
        camera = CameraModel.from_config(config, self.robot.get_rgb_K())
        self.zone = DangerZone(config, camera)
        self.confirm = int(config.safety.confirm_clouds)
        self.bb.hazards = ()

    def update(self):
        linear, angular = read_or(self.bb, "cmd_vel", (0.0, 0.0))
        if linear <= 0.0:
            self._clouds = []  # clouds in a row are clouds checked in a row
        if (linear, angular) == (0.0, 0.0):
            return self.decorated.status
        now = self.clock.now()
        frame_time = read_or(self.bb, "detections_time")
        cloud = self.robot.get_point_cloud()
        cloud_stamp = self.robot.get_point_cloud_stamp()
        if frame_time is None or now - frame_time > self.timeout or \
                (cloud_stamp is not None and now - cloud_stamp.time > self.timeout):
            self.bb.cmd_vel = (0.0, 0.0)
            self.blind_ticks += 1
            self.feedback_message = "no fresh camera frame: holding still"
            return self.decorated.status
        if linear <= 0.0:
            return self.decorated.status
        measured = read_or(self.bb, "velocity", (0.0, 0.0))[0]
        pose, world_map = read_or(self.bb, "pose"), read_or(self.bb, "map")
        garage = read_or(self.bb, "garage")
        known_garage = None
        if garage is not None and garage.gate_known and pose is not None and \
                world_map is not None:
            known_garage = (garage.pose.relative_to(pose), world_map.garage_shape)
        history = read_or(self.bb, "pose_history")
        moved = None
        if self.compensate and cloud_stamp is not None and history is not None:
            moved = history.motion(cloud_stamp.time, now)  # None while it is empty
        danger = self.zone.check(cloud, max(linear, measured), known_garage, moved,
                                 curvature=angular / linear)
        if not self._confirmed(danger is not None, cloud_stamp):
            return self.decorated.status
        if danger is not None:
            self.bb.cmd_vel = (0.0, angular)
            self.stops += 1
            self.feedback_message = f"something {danger.gap:.2f} m ahead: stopped"
            if pose is not None:
                self.bb.hazards = (*self.bb.hazards, pose.transform(danger.x, danger.y))
        return self.decorated.status

    def _confirmed(self, danger: bool, stamp) -> bool:
        """Whether the last `safety.confirm_clouds` distinct clouds all showed danger; a
        cloud checked again keeps its newest verdict. Without stamps each check is a
        cloud of its own."""
        key = None if stamp is None else stamp.time
        if self._clouds and key is not None and self._clouds[-1][0] == key:
            self._clouds[-1] = (key, danger)
        else:
            if self._clouds and self._clouds[-1][1] and not danger:
                self.unconfirmed += 1
            self._clouds = [*self._clouds[-(self.confirm - 1):], (key, danger)] \
                if self.confirm > 1 else [(key, danger)]
        return danger and len(self._clouds) >= self.confirm and all(
            d for _, d in self._clouds[-self.confirm:])
