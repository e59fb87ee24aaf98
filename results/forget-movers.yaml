# Rule 5 of franklin_bt/skills/obstacle_layer.py on: movers' depth-layer cells forgotten
# by time and kept farther from, a path blocked by a mover waited for, no landmark on one.
# The people suite's rule-5 column in results/README.md runs with it, and with rule 6
# off, as it was measured.
obstacle_layer:
  forget_movers: true
  cell_memory: 0.0
