"""The simulated TurtleBot: world files and their generator, physics, contacts, the
rendered camera, sensor streams, faults, and a robolab fed by it."""
