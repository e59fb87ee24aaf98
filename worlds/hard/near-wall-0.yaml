# a side of the garage 0.25 m from a room wall
version: 1
name: near-wall-0
robot:
  pose: [0, -0.8, 60]
garage:
  pose: [1.6, 1.2, -130]
room:
  size: [5.0, 3.48]
  centre: [1.0, 0.0]
seed: 200
