# a side of the garage 0.4 m from a room wall
version: 1
name: near-wall-3
robot:
  pose: [0, -0.8, 90]
garage:
  pose: [1.6, 1.2, -70]
obstacles:
- position: [0.9, 0.2]
  colour: red
room:
  size: [5.0, 3.7800000000000002]
  centre: [1.0, 0.0]
seed: 203
