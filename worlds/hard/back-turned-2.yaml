# the garage 2.2 m behind the robot
version: 1
name: back-turned-2
robot:
  pose: [0, 0, 0]
garage:
  pose: [-2.2, 0.0, 0]
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 302
