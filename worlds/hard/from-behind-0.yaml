# the back wall 0.7 m in front of the robot
version: 1
name: from-behind-0
robot:
  pose: [0, 0, 0]
garage:
  pose: [1.13, 0.0, 0]
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 500
