# two obstacles flanking the axis 0.52 m out, too close to pass between; the robot starts behind the garage
version: 1
name: flanking-behind
robot:
  pose: [0.177, 1.14, 326.0]
garage:
  pose: [1.5, -0.0, 306.0]
obstacles:
- position: [2.1057, -0.5445]
  colour: red
- position: [1.8306, -0.7443]
  colour: green
room:
  size: [3.929, 3.885]
  centre: [1.141, 0.198]
seed: 718
