# one obstacle 0.55 m out, 18 cm beside the axis; the robot starts behind the garage
version: 1
name: beside-55-behind
robot:
  pose: [0.095, -0.689, 30.0]
garage:
  pose: [1.7, -0.0, 10.0]
obstacles:
- position: [2.4827, 0.3208]
  colour: red
room:
  size: [4.387, 3.021]
  centre: [1.289, -0.179]
seed: 710
