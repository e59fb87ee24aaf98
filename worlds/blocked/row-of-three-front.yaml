# three obstacles in a row across the axis, 0.53-0.6 m out; the robot starts in front of the garage
version: 1
name: row-of-three-front
robot:
  pose: [3.677, 0.966, 210.0]
garage:
  pose: [1.9, -0.0, 20.0]
obstacles:
- position: [2.6861, 0.2861]
  colour: red
- position: [2.6108, 0.6099]
  colour: green
- position: [2.7707, -0.0343]
  colour: blue
room:
  size: [4.112, 3.326]
  centre: [2.621, 0.303]
seed: 720
