# three obstacles in a row across the axis, 0.53-0.6 m out; the robot starts 0.2 m from a room wall
version: 1
name: row-of-three-wall
robot:
  pose: [2.31, 1.514, 201.0]
garage:
  pose: [1.9, -0.3, 131.0]
obstacles:
- position: [1.3512, 0.3313]
  colour: red
- position: [1.0759, 0.145]
  colour: green
- position: [1.6199, 0.5252]
  colour: blue
room:
  size: [2.611, 4.195]
  centre: [1.382, 0.417]
seed: 723
