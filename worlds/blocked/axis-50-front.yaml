# one obstacle on the axis at the 0.5 m limit; the robot starts in front of the garage
version: 1
name: axis-50-front
robot:
  pose: [3.5, 0.3, 190.0]
garage:
  pose: [1.5, -0.0, 0.0]
obstacles:
- position: [2.2765, 0.0]
  colour: red
room:
  size: [4.25, 2.593]
  centre: [2.375, 0.004]
seed: 700
