# a side of the garage 0.35 m from a room wall
version: 1
name: near-wall-2
robot:
  pose: [0, -0.8, 80]
garage:
  pose: [1.6, 1.2, -90]
room:
  size: [5.0, 3.6799999999999997]
  centre: [1.0, 0.0]
seed: 202
