# one obstacle on the axis at the 0.5 m limit; the robot starts beside the garage
version: 1
name: axis-50-beside
robot:
  pose: [0.757, 1.118, 317.0]
garage:
  pose: [1.7, -0.3, 37.0]
obstacles:
- position: [2.3201, 0.1673]
  colour: red
room:
  size: [3.563, 3.802]
  centre: [1.538, 0.217]
seed: 701
