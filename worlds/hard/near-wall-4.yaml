# a side of the garage 0.45 m from a room wall
version: 1
name: near-wall-4
robot:
  pose: [0, -0.8, 100]
garage:
  pose: [1.6, 1.2, -50]
room:
  size: [5.0, 3.88]
  centre: [1.0, 0.0]
seed: 204
