# three obstacles in a row across the axis, 0.53-0.6 m out; the robot starts beside the garage
version: 1
name: row-of-three-beside
robot:
  pose: [0.129, 0.71, 337.0]
garage:
  pose: [1.5, -0.3, 57.0]
obstacles:
- position: [1.9556, 0.4015]
  colour: red
- position: [1.7006, 0.6148]
  colour: green
- position: [2.216, 0.1967]
  colour: blue
room:
  size: [4.087, 3.379]
  centre: [1.172, 0.02]
seed: 721
