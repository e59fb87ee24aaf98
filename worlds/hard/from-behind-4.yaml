# the back wall 0.7 m in front of the robot
version: 1
name: from-behind-4
robot:
  pose: [0, 0, -30]
garage:
  pose: [0.979, -0.565, -30]
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 504
