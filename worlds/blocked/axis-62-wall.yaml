# one obstacle on the axis, 0.62 m out; the robot starts 0.2 m from a room wall
version: 1
name: axis-62-wall
robot:
  pose: [0.018, -1.094, 329.0]
garage:
  pose: [1.7, -0.3, 259.0]
obstacles:
- position: [1.5486, -1.1838]
  colour: red
room:
  size: [3.394, 3.185]
  centre: [1.338, -0.591]
seed: 707
