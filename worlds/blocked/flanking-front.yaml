# two obstacles flanking the axis 0.52 m out, too close to pass between; the robot starts in front of the garage
version: 1
name: flanking-front
robot:
  pose: [0.705, -1.761, 62.0]
garage:
  pose: [1.7, -0.0, 232.0]
obstacles:
- position: [1.3436, -0.7323]
  colour: red
- position: [1.0757, -0.523]
  colour: green
room:
  size: [3.379, 4.138]
  centre: [1.395, -0.692]
seed: 716
