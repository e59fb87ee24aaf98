# a fence of cylinders 0.5 m apart across the way
version: 1
name: fence-3
robot:
  pose: [0, 0, 0]
garage:
  pose: [2.6, 0.1, 195]
obstacles:
- position: [1.1, -0.8]
  colour: red
- position: [1.1, -0.3]
  colour: green
- position: [1.1, 0.2]
  colour: blue
- position: [1.1, 0.7]
  colour: red
- position: [1.1, 1.2]
  colour: green
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 103
