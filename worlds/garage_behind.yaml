# Variant 2: the garage stands behind the robot and shows it its back wall.
version: 1
name: garage-behind
robot:
  pose: [0.0, 0.0, 90.0]
garage:
  pose: [0.3, -1.8, -80.0]
room:
  size: [6.0, 6.0]
  centre: [0.0, -0.8]
seed: 2
