"""franklin_bt: behaviour-tree missions that park a TurtleBot 2 in a cardboard garage."""

__version__ = "0.1.0"
