# the garage 1.8 m behind the robot
version: 1
name: back-turned-1
robot:
  pose: [0, 0, 0]
garage:
  pose: [-1.8, -0.3, -30]
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 301
