# the back wall 0.7 m in front of the robot
version: 1
name: from-behind-2
robot:
  pose: [0, 0, -15]
garage:
  pose: [1.091, -0.292, -15]
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 502
