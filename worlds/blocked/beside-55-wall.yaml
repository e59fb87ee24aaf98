# one obstacle 0.55 m out, 18 cm beside the axis; the robot starts 0.2 m from a room wall
version: 1
name: beside-55-wall
robot:
  pose: [3.747, -0.519, 117.0]
garage:
  pose: [1.9, -0.3, 47.0]
obstacles:
- position: [2.332, 0.4272]
  colour: red
room:
  size: [3.609, 3.11]
  centre: [2.32, -0.128]
seed: 711
