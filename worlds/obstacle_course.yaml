# Variant 3: four cylinders between the robot and a garage off to the side.
version: 1
name: obstacle-course
robot:
  pose: [0.0, 0.0, 0.0]
garage:
  pose: [2.6, 1.2, 200.0]
obstacles:
  - {position: [0.9, 0.2], colour: red}
  - {position: [1.2, 0.8], colour: blue}
  - {position: [1.6, -0.1], colour: green}
  - {position: [0.6, 0.9], colour: red}
room:
  size: [5.5, 4.5]
  centre: [1.2, 0.5]
sensors:
  brightness: 0.9
seed: 3
