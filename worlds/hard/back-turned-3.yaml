# the garage 2.6 m behind the robot
version: 1
name: back-turned-3
robot:
  pose: [0, 0, 0]
garage:
  pose: [-2.6, 0.3, 30]
obstacles:
- position: [-0.9, 0.45]
  colour: red
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 303
