# the entrance 3.5 m away, in view
version: 1
name: far-2
robot:
  pose: [0, 0, 0]
garage:
  pose: [3.704, -0.564, 162]
obstacles:
- position: [1.8, -0.35]
  colour: red
room:
  size: [9.0, 6.0]
  centre: [1.5, 0.0]
seed: 602
