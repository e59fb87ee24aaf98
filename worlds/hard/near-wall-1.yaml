# a side of the garage 0.3 m from a room wall
version: 1
name: near-wall-1
robot:
  pose: [0, -0.8, 70]
garage:
  pose: [1.6, 1.2, -110]
obstacles:
- position: [0.9, 0.2]
  colour: red
room:
  size: [5.0, 3.58]
  centre: [1.0, 0.0]
seed: 201
