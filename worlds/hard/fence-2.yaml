# a fence of cylinders 0.45 m apart across the way
version: 1
name: fence-2
robot:
  pose: [0, 0, 0]
garage:
  pose: [2.6, -0.1, 165]
obstacles:
- position: [1.1, -1.1]
  colour: red
- position: [1.1, -0.65]
  colour: green
- position: [1.1, -0.2]
  colour: blue
- position: [1.1, 0.25]
  colour: red
- position: [1.1, 0.7]
  colour: green
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 102
