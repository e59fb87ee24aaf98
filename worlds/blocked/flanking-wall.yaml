# two obstacles flanking the axis 0.52 m out, too close to pass between; the robot starts 0.2 m from a room wall
version: 1
name: flanking-wall
robot:
  pose: [2.313, -2.056, 53.0]
garage:
  pose: [1.7, -0.3, 343.0]
obstacles:
- position: [2.5114, -0.3703]
  colour: red
- position: [2.412, -0.6954]
  colour: green
room:
  size: [3.136, 3.486]
  centre: [1.943, -0.69]
seed: 719
