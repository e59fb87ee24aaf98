# Rule 6 of franklin_bt/skills/obstacle_layer.py on: a depth-layer cell not hit for 10 s,
# farther than obstacle_layer.memory_keep_near from the robot, is forgotten.
# The people and lab-day suites' rule-6 columns in results/README.md run with it.
obstacle_layer:
  cell_memory: 10.0
