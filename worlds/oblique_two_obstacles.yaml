# The world-format page's example: an oblique entrance with two cylinders on the way.
version: 1
name: oblique-entrance-two-obstacles
robot:
  pose: [0.0, 0.0, 90.0]
garage:
  pose: [0.4, 2.2, -60.0]
obstacles:
  - {position: [0.2, 1.1], colour: red}
  - {position: [-0.3, 1.6], colour: green, radius: 0.0265, height: 0.35}
room:
  size: [6.0, 6.0]
  centre: [0.0, 1.0]
seed: 7
