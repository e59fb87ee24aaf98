# the garage 3.0 m behind the robot
version: 1
name: back-turned-4
robot:
  pose: [0, 0, 0]
garage:
  pose: [-3.0, 0.6, 60]
obstacles:
- position: [-0.9, 0.45]
  colour: red
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 304
