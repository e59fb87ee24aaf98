# two obstacles flanking the axis 0.52 m out, too close to pass between; the robot starts beside the garage
version: 1
name: flanking-beside
robot:
  pose: [3.598, -0.43, 189.0]
garage:
  pose: [1.9, -0.3, 269.0]
obstacles:
- position: [2.0561, -1.0993]
  colour: red
- position: [1.7161, -1.0934]
  colour: green
room:
  size: [3.995, 3.054]
  centre: [2.601, -0.572]
seed: 717
