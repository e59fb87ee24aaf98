"""A garage two metres ahead and to the right: what the scripted camera sees of it."""


from __future__ import annotations

import math

from franklin_bt.core.geometry import Pose2D
from franklin_bt.testing import pillars_in_view, seen

GARAGE_AT = (2.0, -1.0)  # world point the garage is at
PILLARS = [(1.8, -0.75), (1.8, -1.25)]


def garage_view(pose: Pose2D):
    lx, ly = pose.inverse_transform(*GARAGE_AT)
    bearing = math.atan2(ly, lx)
    visible = lx > 0 and abs(bearing) < math.radians(27)
    u = 320 - 615 * math.tan(bearing) if visible else None
    return seen(garage=visible, yellow_u=u, pillars=tuple(pillars_in_view(pose, PILLARS)))


