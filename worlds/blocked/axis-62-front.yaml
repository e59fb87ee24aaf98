# one obstacle on the axis, 0.62 m out; the robot starts in front of the garage
version: 1
name: axis-62-front
robot:
  pose: [-0.155, 0.805, 338.0]
garage:
  pose: [1.7, -0.0, 148.0]
obstacles:
- position: [0.9291, 0.4581]
  colour: red
room:
  size: [4.222, 3.186]
  centre: [0.956, 0.212]
seed: 704
