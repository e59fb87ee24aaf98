# three obstacles in a row across the axis, 0.53-0.6 m out; the robot starts behind the garage
version: 1
name: row-of-three-behind
robot:
  pose: [2.218, -1.668, 114.0]
garage:
  pose: [1.7, -0.0, 94.0]
obstacles:
- position: [1.6416, 0.8345]
  colour: red
- position: [1.3097, 0.8513]
  colour: green
- position: [1.9729, 0.8276]
  colour: blue
room:
  size: [2.908, 4.519]
  centre: [1.764, -0.408]
seed: 722
