# one obstacle on the axis, 0.62 m out; the robot starts beside the garage
version: 1
name: axis-62-beside
robot:
  pose: [1.949, -2.002, 105.0]
garage:
  pose: [1.9, -0.3, 185.0]
obstacles:
- position: [1.0087, -0.3981]
  colour: red
room:
  size: [3.166, 4.015]
  centre: [1.592, -0.995]
seed: 705
