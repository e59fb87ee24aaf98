# two obstacles beside the axis, 0.5 and 0.68 m out; the robot starts in front of the garage
version: 1
name: beside-two-front
robot:
  pose: [1.411, 2.02, 274.0]
garage:
  pose: [1.5, -0.0, 84.0]
obstacles:
- position: [1.8586, 0.9241]
  colour: red
- position: [1.4618, 0.7848]
  colour: green
room:
  size: [2.676, 4.3]
  centre: [1.521, 0.871]
seed: 712
