# one obstacle on the axis at the 0.5 m limit; the robot starts 0.2 m from a room wall
version: 1
name: axis-50-wall
robot:
  pose: [2.506, 1.264, 181.0]
garage:
  pose: [1.5, -0.3, 111.0]
obstacles:
- position: [1.2217, 0.4249]
  colour: red
room:
  size: [2.746, 3.903]
  centre: [1.51, 0.313]
seed: 703
