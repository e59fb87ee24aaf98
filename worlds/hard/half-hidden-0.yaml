# an obstacle 0.6 m in front of one pillar
version: 1
name: half-hidden-0
robot:
  pose: [0, -0.2, 0]
garage:
  pose: [2.2, 0.0, 180.0]
obstacles:
- position: [1.35, 0.303]
  colour: red
room:
  size: [7.0, 7.0]
  centre: [0.0, 0.0]
seed: 400
