# one obstacle 0.55 m out, 18 cm beside the axis; the robot starts beside the garage
version: 1
name: beside-55-beside
robot:
  pose: [2.361, 1.169, 253.0]
garage:
  pose: [1.5, -0.3, 333.0]
obstacles:
- position: [2.3181, -0.5148]
  colour: red
room:
  size: [3.216, 3.843]
  centre: [1.753, 0.248]
seed: 709
