# Variant 1: the entrance is in view from the start, 1.4 m ahead and turned a little.
version: 1
name: visible-entrance
robot:
  pose: [0.0, 0.0, 0.0]
garage:
  pose: [1.65, 0.15, 165.0]     # centre of the outer footprint; yaw: where the entrance faces
room:
  size: [5.0, 4.0]
  centre: [0.8, 0.0]
seed: 1
