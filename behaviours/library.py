"""Importing this registers every franklin behaviour by name."""

from franklin_bt.behaviours import (  # noqa: F401
    bumper_guard,
    conditions,
    emergency_stop,
    entrance,
    motion,
    navigation,
    search,
    sensing,
)
