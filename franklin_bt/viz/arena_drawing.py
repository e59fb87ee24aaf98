"""The OpenCV pictures' colours (the map panel of a replay), and pictures side by side."""

from __future__ import annotations

import cv2
import numpy as np

BGR = {"red": (40, 40, 220), "green": (60, 170, 60), "blue": (200, 90, 30),
       "yellow": (40, 200, 230), "violet": (150, 50, 110), "robot": (90, 90, 90),
       "room": (120, 120, 120), "trajectory": (200, 120, 0), "path": (0, 140, 255),
       "fov": (180, 180, 180), "grid": (235, 235, 235), "unviewed": (242, 228, 218),
       "clutter": (175, 190, 200), "clutter_above": (120, 140, 150),
       "layer": (77, 77, 77)}
# Clutter whose bottom is higher than this is drawn as an outline (a seat, a table top):
# the floor under it is free.
RAISED = 0.1  # m


def side_by_side(left: np.ndarray, right: np.ndarray, height: int = 480) -> np.ndarray:
    """Two images scaled to one height, next to each other."""
    def fit(img: np.ndarray) -> np.ndarray:
        scale = height / img.shape[0]
        return cv2.resize(img, (max(1, int(img.shape[1] * scale)), height),
                          interpolation=cv2.INTER_AREA)
    gap = np.full((height, 8, 3), 255, dtype=np.uint8)
    return np.hstack([fit(left), gap, fit(right)])
