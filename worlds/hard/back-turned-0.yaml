# the garage 1.4 m behind the robot
version: 1
name: back-turned-0
robot:
  pose: [0, 0, 0]
garage:
  pose: [-1.4, -0.6, -60]
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 300
