"""The robots a tree can drive: the interface, the simulated TurtleBot, the lab adapter."""
