"""Keep the garage estimate true while driving in: align it to the inner walls in view.

Inside the last 0.6 m the pillars leave the camera's view, and a slipping wheel or a push
then moves the robot without the odometry knowing. The garage does not move, so its
inner walls, still in view, tell where the robot really is relative to it: here the
garage pose is corrected so that the yellow points lie on its three inner faces.

The method is point-to-line alignment (Gauss-Newton, as in point-to-line ICP) solved as
a maximum a posteriori update: the estimate's own uncertainty is the prior, so a view
showing only the back wall corrects depth and yaw and leaves the lateral position as it
was. Each point is matched to the nearest inner face within a gate; all of a face's
points together weigh as one measurement of `face_sigma`, because the points of one wall
share their errors (calibration, depth bias) and do not average them away.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from franklin_bt.core.garage_model import GarageShape
from franklin_bt.core.geometry import Pose2D, wrap_angle


@dataclass(frozen=True)
class Face:
    """A wall face in the garage frame: points p on it have normal . p = offset and
    tangent . p within [low, high]."""

    normal: np.ndarray
    offset: float
    tangent: np.ndarray
    low: float
    high: float


@dataclass(frozen=True)
class Alignment:
    pose: Pose2D
    sigma_xy: float  # metres, the mean of the two axes' spreads
    sigma_yaw: float  # radians
    faces: int  # how many faces had enough points


def inner_faces(shape: GarageShape) -> tuple[Face, ...]:
    """The faces seen through the entrance: the back wall's and the two side walls'."""
    back = -shape.outer_depth / 2 + shape.wall_thickness
    side = shape.interior_width / 2
    front = shape.outer_depth / 2 - shape.pillar_depth
    x_axis, y_axis = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    return (Face(x_axis, back, y_axis, -side, side),
            Face(y_axis, side, x_axis, back, front),
            Face(y_axis, -side, x_axis, back, front))


def sees_inner_faces(garage: Pose2D, robot: Pose2D, shape: GarageShape,
                     max_range: float) -> bool:
    """From within the entrance's width the yellow in view is inner faces only; from
    beside or behind, outer faces would be matched to inner ones."""
    gx, gy = garage.inverse_transform(robot.x, robot.y)
    return gx >= 0.0 and abs(gy) <= shape.interior_width / 2 and \
        math.hypot(gx, gy) <= max_range


def align_to_walls(garage: Pose2D, sigma_xy: float, sigma_yaw: float, points: np.ndarray,
                   shape: GarageShape, gate: float, face_sigma: float, min_points: int,
                   iterations: int) -> Alignment | None:
    """The garage pose that puts the points (N, 2, same frame as `garage`) on its inner
    faces, weighed against the prior; None when no face has `min_points` points within
    `gate` of it."""
    prior = np.diag([sigma_xy ** -2, sigma_xy ** -2, sigma_yaw ** -2])
    faces = inner_faces(shape)
    pose = garage
    for _ in range(iterations):
        matched = _matched(pose.inverse_transform_points(points), faces, gate, min_points)
        if not matched:
            return None
        jacobian = np.vstack([rows for rows, _ in matched])
        residual = np.concatenate([r for _, r in matched])
        weight = np.concatenate([np.full(len(r), 1.0 / (len(r) * face_sigma ** 2))
                                 for _, r in matched])
        # The prior holds the start pose, not this iterate: `moved` is the way gone so far.
        moved = np.array([*garage.inverse_transform(pose.x, pose.y),
                          wrap_angle(pose.yaw - garage.yaw)])
        information = jacobian.T @ (jacobian * weight[:, None]) + prior
        step = np.linalg.solve(information, jacobian.T @ (weight * residual) - prior @ moved)
        pose = pose.compose(Pose2D(float(step[0]), float(step[1]), float(step[2])))
    covariance = np.linalg.inv(information)
    return Alignment(pose, math.sqrt((covariance[0, 0] + covariance[1, 1]) / 2),
                     math.sqrt(covariance[2, 2]), len(matched))


def _matched(local: np.ndarray, faces: tuple[Face, ...], gate: float,
             min_points: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per face with enough points: the Jacobian rows and residuals of its points.

    A point's signed distance to a face is r = n.p - c. Moving the garage by
    (dx, dy, dtheta) in its own frame changes it by -(n.(dx, dy) + dtheta n.perp(p)),
    so the step that puts the point on the face solves [n, n.perp(p)] . step = r."""
    distance = np.stack([local @ f.normal - f.offset for f in faces])  # (faces, points)
    along = np.stack([local @ f.tangent for f in faces])
    low = np.array([f.low for f in faces])[:, None]
    high = np.array([f.high for f in faces])[:, None]
    candidate = (np.abs(distance) <= gate) & (along >= low) & (along <= high)
    nearest = np.argmin(np.where(candidate, np.abs(distance), np.inf), axis=0)
    matched = []
    for i, face in enumerate(faces):
        picked = candidate[i] & (nearest == i)
        if np.count_nonzero(picked) < min_points:
            continue
        p = local[picked]
        turn = p[:, 0] * face.normal[1] - p[:, 1] * face.normal[0]  # n . perp(p)
        rows = np.column_stack((np.full(len(p), face.normal[0]),
                                np.full(len(p), face.normal[1]), turn))
        matched.append((rows, distance[i, picked]))
    return matched
