# one obstacle on the axis at the 0.5 m limit; the robot starts behind the garage
version: 1
name: axis-50-behind
robot:
  pose: [1.816, -1.744, 94.0]
garage:
  pose: [1.9, -0.0, 74.0]
obstacles:
- position: [2.114, 0.7464]
  colour: red
room:
  size: [2.7, 4.491]
  centre: [1.9, -0.499]
seed: 702
