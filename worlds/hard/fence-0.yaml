# a fence of cylinders 0.35 m apart across the way
version: 1
name: fence-0
robot:
  pose: [0, 0, 0]
garage:
  pose: [2.6, -0.1, 165]
obstacles:
- position: [1.1, -0.9]
  colour: red
- position: [1.1, -0.55]
  colour: green
- position: [1.1, -0.2]
  colour: blue
- position: [1.1, 0.15]
  colour: red
- position: [1.1, 0.5]
  colour: green
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 100
