# one obstacle 0.55 m out, 18 cm beside the axis; the robot starts in front of the garage
version: 1
name: beside-55-front
robot:
  pose: [3.046, -1.666, 126.0]
garage:
  pose: [1.9, -0.0, 296.0]
obstacles:
- position: [2.4241, -0.6639]
  colour: red
room:
  size: [3.519, 4.019]
  centre: [2.287, -0.657]
seed: 708
