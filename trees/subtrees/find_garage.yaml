version: 1
name: find_garage
description: >
  Phase 1. If the garage is not in view, turn in steps until it is (task.md: "no garage
  -> turn 20 deg and look again").
parameters:
  step: 20.0          # deg between looks
root:
  Selector:
    name: Find the garage
    memory: true
    children:
      - GarageSeen
      - SearchRotate: {step: $step}
