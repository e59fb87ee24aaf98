version: 1
name: see_the_gate
description: >
  Phase 2. Until both pillars have been seen: with one pillar in view, wiggle to find the
  second; otherwise centre on the garage, drive up to it and around it.
parameters:
  look: true         # look at unviewed ground beside each path before driving over it
root:
  Selector:
    name: See the gate
    memory: true
    children:
      - GateKnown
      - Sequence:
          name: Second pillar nearby
          children:
            - PillarsSeen: {count: 1}
            - LookForSecondPillar
      - Sequence:
          name: Go round to the entrance
          children:
            - TurnToMostYellow
            - Selector:
                name: Near the garage
                memory: true
                children:
                  - CloseToGarage
                  - Sequence:
                      name: Approach the garage
                      children:
                        - SetApproachGoal
                        - GoToGoal: {look: $look}
            - Selector:
                name: Gate in view
                memory: true
                children:
                  - GateKnown
                  - DriveAroundGarage: {look: $look}
