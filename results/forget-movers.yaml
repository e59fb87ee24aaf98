# Rule 5 of franklin_bt/skills/obstacle_layer.py on: movers' depth-layer cells forgotten
# by time and kept farther from, a path blocked by a mover waited for, no landmark on one.
# The people suite's second column in results/README.md runs with it.
obstacle_layer:
  forget_movers: true
