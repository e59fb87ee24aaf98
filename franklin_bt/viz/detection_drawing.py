"""Pictures of what perception made of a colour frame: the detections boxed on the frame
(a replay's camera panel), and `franklin detect -o`'s overlay, which adds each colour
band's mask and the blobs perception rejected, each with the rule it broke."""

from __future__ import annotations

import cv2
import numpy as np

from franklin_bt.skills.perception import OBSTACLE_COLOURS, Detections, Perception
from franklin_bt.viz.arena_drawing import BGR

_FONT = cv2.FONT_HERSHEY_SIMPLEX
_REJECTED = (225, 225, 225)
BANDS = ("yellow", "violet", *OBSTACLE_COLOURS)


def camera_view(image: np.ndarray, detections: Detections | None) -> np.ndarray:
    """The frame with a box round each detection, and its floor position when placed."""
    view = np.ascontiguousarray(image).copy()
    if detections is None:
        return view
    for kind, items in (("pillar", detections.pillars), ("obstacle", detections.obstacles)):
        for item in items:
            u0, v0, u1, v1 = item.blob.box
            colour = BGR.get(item.colour, (0, 0, 0)) if kind == "obstacle" else (255, 255, 255)
            cv2.rectangle(view, (u0, v0), (u1, v1), colour, 2)
            text = f"{item.x:.2f},{item.y:+.2f} m" if item.placed else "not placed"
            cv2.putText(view, text, (u0, max(12, v0 - 5)), _FONT, 0.45, colour, 1, cv2.LINE_AA)
    if detections.yellow_u is not None:
        u = int(detections.yellow_u)
        cv2.line(view, (u, 0), (u, 20), BGR["yellow"], 3)
    return view


def overlay(image: np.ndarray, perception: Perception, detections: Detections) -> np.ndarray:
    """Two panels: the detections and the rejected blobs (thin dark boxes, each with its
    colour and rule) on the frame; and every band's mask painted in its colour on the
    frame dimmed, with each band's share of the frame under it."""
    left = camera_view(image, detections)
    for rejected in detections.rejected:
        u0, v0, u1, v1 = rejected.blob.box
        cv2.rectangle(left, (u0, v0), (u1, v1), _REJECTED, 1)
        _text(left, f"rejected {rejected.colour}: {rejected.rule}", u0, v1 + 14, _REJECTED)
    seen = "garage seen" if detections.garage_seen else "no garage"
    cv2.putText(left, f"{seen}, {len(detections.pillars)} pillars, "
                f"{len(detections.obstacles)} obstacles, {len(detections.rejected)} rejected",
                (8, 18), _FONT, 0.5, (255, 255, 255), 2, cv2.LINE_AA)
    bits = perception.colour_bands(image)
    right = (np.asarray(image, dtype=np.float32) * 0.35).astype(np.uint8)
    shares = []
    for band in BANDS:
        mask = perception.mask(bits, band) > 0
        right[mask] = BGR[band]
        shares.append(f"{band} {mask.mean():.1%}")
    cv2.putText(right, "  ".join(shares), (8, 18), _FONT, 0.45, (255, 255, 255), 1,
                cv2.LINE_AA)
    return np.hstack([left, np.full((left.shape[0], 6, 3), 255, np.uint8), right])


def _text(image: np.ndarray, text: str, u: int, v: int, colour) -> None:
    """A label kept inside the image, outlined in black so it reads on any background."""
    (width, height), _ = cv2.getTextSize(text, _FONT, 0.4, 1)
    u = max(2, min(u, image.shape[1] - width - 2))
    v = max(height + 2, min(v, image.shape[0] - 4))
    cv2.putText(image, text, (u, v), _FONT, 0.4, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.putText(image, text, (u, v), _FONT, 0.4, colour, 1, cv2.LINE_AA)
