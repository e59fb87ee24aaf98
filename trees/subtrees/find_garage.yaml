version: 1
name: find_garage
description: >
  Phase 1. If the garage is not in view, turn in steps until it is (task.md: "no garage
  -> turn 20 deg and look again"), within the phase's time limit.
parameters:
  step: 20.0          # deg between looks
root:
  Timeout:
    name: Find the garage in time
    duration: config:behaviours.find_time_limit
    child:
      Selector:
        name: Find the garage
        memory: true
        children:
          - GarageSeen
          - SearchRotate: {step: $step}
