# one obstacle on the axis, 0.62 m out; the robot starts behind the garage
version: 1
name: axis-62-behind
robot:
  pose: [2.496, 1.435, 242.0]
garage:
  pose: [1.5, -0.0, 222.0]
obstacles:
- position: [0.8472, -0.6147]
  colour: red
room:
  size: [3.649, 4.05]
  centre: [1.671, 0.41]
seed: 706
