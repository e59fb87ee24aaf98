"""Pictures: the arena from above and the robot's own map."""
