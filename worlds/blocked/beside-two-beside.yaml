# two obstacles beside the axis, 0.5 and 0.68 m out; the robot starts beside the garage
version: 1
name: beside-two-beside
robot:
  pose: [0.191, -1.09, 41.0]
garage:
  pose: [1.7, -0.3, 121.0]
obstacles:
- position: [1.4302, 0.6538]
  colour: red
- position: [1.1972, 0.3038]
  colour: green
room:
  size: [3.888, 3.744]
  centre: [1.135, -0.218]
seed: 713
