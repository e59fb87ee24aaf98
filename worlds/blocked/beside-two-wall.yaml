# two obstacles beside the axis, 0.5 and 0.68 m out; the robot starts 0.2 m from a room wall
version: 1
name: beside-two-wall
robot:
  pose: [0.049, 0.864, 265.0]
garage:
  pose: [1.5, -0.3, 195.0]
obstacles:
- position: [0.5088, -0.2964]
  colour: red
- position: [0.781, -0.6169]
  colour: green
room:
  size: [3.145, 3.511]
  centre: [1.245, 0.108]
seed: 715
