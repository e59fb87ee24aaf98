# two obstacles beside the axis, 0.5 and 0.68 m out; the robot starts behind the garage
version: 1
name: beside-two-behind
robot:
  pose: [3.626, -0.266, 178.0]
garage:
  pose: [1.9, -0.0, 158.0]
obstacles:
- position: [1.1105, 0.5994]
  colour: red
- position: [1.1351, 0.1796]
  colour: green
room:
  size: [4.516, 2.964]
  centre: [2.368, 0.117]
seed: 714
